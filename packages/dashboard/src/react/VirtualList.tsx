// A list that renders only the rows in view, filling the height its box is given (a flex item),
// so 100,000 console lines or a 2-hour log's moments stay smooth. It can stick to the newest row
// (live) or bring one row into view (the shared cursor moved).
import { type ReactNode, useEffect, useLayoutEffect, useRef, useState } from 'react';

/** Every list's row height (console, moments): one line of 12 px monospace with its padding. */
export const ROW_PX = 20;

export interface VirtualListProps<T> {
  items: readonly T[];
  /** Row height; ROW_PX unless given. */
  rowPx?: number;
  row: (item: T, index: number) => ReactNode;
  /** Stay at the newest row as rows arrive. */
  stick?: boolean;
  /** Bring this row into view when it changes (null: leave the scroll alone). */
  reveal?: number | null;
  /** The user scrolled: whether the list now ends at its newest row. */
  onScrolled?: (atEnd: boolean) => void;
  className?: string;
  testId?: string;
}

/** Rows [first, last) to render for a scroll offset and a height, with one spare either side. */
function visibleRows(
  total: number,
  scrollTop: number,
  rowPx: number,
  heightPx: number,
): [number, number] {
  const first = Math.max(0, Math.min(total - 1, Math.floor(scrollTop / rowPx) - 1));
  return [first, Math.min(total, first + Math.ceil(heightPx / rowPx) + 2)];
}

/** Before the box is measured (and in a DOM without layout), this many rows' height. */
const UNMEASURED_ROWS = 30;

export function VirtualList<T>(props: VirtualListProps<T>) {
  const { items, rowPx = ROW_PX, stick = false, reveal = null } = props;
  const box = useRef<HTMLDivElement>(null);
  const [height, setHeight] = useState(UNMEASURED_ROWS * rowPx);
  const [scrollTop, setScrollTop] = useState(0);
  useEffect(() => {
    const el = box.current;
    if (!el || typeof ResizeObserver === 'undefined') return;
    const observer = new ResizeObserver(() =>
      setHeight(el.clientHeight || UNMEASURED_ROWS * rowPx),
    );
    observer.observe(el);
    return () => observer.disconnect();
  }, [rowPx]);
  // Sticking: the end is where the list is. A new row to reveal: scroll there once, centred.
  const end = Math.max(0, items.length * rowPx - height);
  const top = stick ? end : scrollTop;
  const revealed = useRef<number | null>(null);
  useLayoutEffect(() => {
    const el = box.current;
    if (!el) return;
    if (stick) {
      if (Math.abs(el.scrollTop - end) >= 1) el.scrollTop = end;
    } else if (reveal !== null && reveal !== revealed.current) {
      const at = Math.max(0, reveal * rowPx - height / 2);
      el.scrollTop = at;
      setScrollTop(at);
    }
    revealed.current = reveal;
  }, [stick, end, reveal, rowPx, height]);
  const [first, last] = visibleRows(items.length, top, rowPx, height);
  return (
    <div
      ref={box}
      className={`virtual-list ${props.className ?? ''}`}
      data-testid={props.testId}
      onScroll={(e) => {
        const el = e.currentTarget;
        setScrollTop(el.scrollTop);
        props.onScrolled?.(el.scrollTop + el.clientHeight >= el.scrollHeight - rowPx);
      }}
    >
      <div style={{ height: items.length * rowPx, position: 'relative' }}>
        {items.slice(first, last).map((item, i) => (
          <div
            // Rows are positioned by their index: the index is their place in the list.
            // biome-ignore lint/suspicious/noArrayIndexKey: see above
            key={first + i}
            className="virtual-row"
            style={{ top: (first + i) * rowPx, height: rowPx }}
          >
            {props.row(item, first + i)}
          </div>
        ))}
      </div>
    </div>
  );
}
