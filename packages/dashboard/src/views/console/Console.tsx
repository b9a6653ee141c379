// stdout, warnings and errors in one virtualized list in arrival (sequence) order: severity
// colours, include / !exclude filters, search with highlights, pause, jump to latest, details,
// copy and export. Only the visible rows are rendered, so 100,000 lines stay smooth.
import { useMemo, useRef, useState } from 'react';
import { downloadText } from '../../download.js';
import { useStore, useStoreObject } from '../../react/use-store.js';
import { highlight, matchesFilter, parseFilter } from '../../store/console-filter.js';
import type { ConsoleEntry } from '../../store/store.js';

export const ROW_PX = 20;
const VIEW_ROWS = 30;

export function visibleRows(total: number, scrollTop: number, rows = VIEW_ROWS): [number, number] {
  const first = Math.max(0, Math.min(total - 1, Math.floor(scrollTop / ROW_PX)));
  return [first, Math.min(total, first + rows + 2)];
}

export function formatLine(e: ConsoleEntry): string {
  const time = e.timestamp === null ? '' : `${e.timestamp.toFixed(3)} `;
  const code = e.code !== undefined && e.level !== 'stdout' ? `[${e.code}] ` : '';
  return `${time}${e.level.toUpperCase().padEnd(7)} ${code}${e.message.replace(/\n$/, '')}${e.location ? ` (${e.location})` : ''}`;
}

export function Console() {
  const store = useStoreObject();
  const count = useStore((s) => s.consoleCount);
  const [filterText, setFilterText] = useState('');
  const [search, setSearch] = useState('');
  const [levels, setLevels] = useState({ stdout: true, warning: true, error: true, message: true });
  const [paused, setPaused] = useState<number | null>(null);
  const [scrollTop, setScrollTop] = useState(0);
  const [stick, setStick] = useState(true);
  const [open, setOpen] = useState<ConsoleEntry | null>(null);
  const list = useRef<HTMLDivElement>(null);
  const filter = useMemo(() => parseFilter(filterText), [filterText]);
  const lines = useMemo(() => {
    const upTo = paused ?? count;
    return store.console
      .slice(0, upTo)
      .filter((e) => levels[e.level] && matchesFilter(`${e.message} ${e.location ?? ''}`, filter));
  }, [store, count, paused, filter, levels]);
  const top = stick ? Math.max(0, lines.length * ROW_PX - VIEW_ROWS * ROW_PX) : scrollTop;
  const [first, last] = visibleRows(lines.length, top);
  if (stick && list.current && list.current.scrollTop !== top) list.current.scrollTop = top;
  const exportText = () =>
    downloadText(lines.map(formatLine).join('\n'), 'robot-console.txt', 'text/plain');
  return (
    <section className="console">
      <div className="toolbar">
        <input
          aria-label="filter"
          placeholder="filter: words, !exclude"
          value={filterText}
          onChange={(e) => setFilterText(e.target.value)}
        />
        <input
          aria-label="search"
          placeholder="search"
          value={search}
          onChange={(e) => setSearch(e.target.value)}
        />
        {(Object.keys(levels) as (keyof typeof levels)[]).map((l) => (
          <label key={l} className={`level ${l}`}>
            <input
              type="checkbox"
              checked={levels[l]}
              onChange={(e) => setLevels({ ...levels, [l]: e.target.checked })}
            />{' '}
            {l}
          </label>
        ))}
        <button
          type="button"
          onClick={() => setPaused(paused === null ? store.console.length : null)}
        >
          {paused === null ? 'pause' : 'resume'}
        </button>
        <button type="button" onClick={() => setStick(true)}>
          jump to latest
        </button>
        <button
          type="button"
          onClick={() =>
            navigator.clipboard?.writeText(lines.slice(first, last).map(formatLine).join('\n'))
          }
        >
          copy
        </button>
        <button type="button" onClick={exportText}>
          export .txt
        </button>
        <span className="count" data-testid="console-count">
          {lines.length} lines
        </span>
      </div>
      <div
        className="lines"
        ref={list}
        style={{ height: VIEW_ROWS * ROW_PX, overflowY: 'auto', position: 'relative' }}
        onScroll={(e) => {
          const el = e.currentTarget;
          setScrollTop(el.scrollTop);
          setStick(el.scrollTop + el.clientHeight >= el.scrollHeight - ROW_PX);
        }}
      >
        <div style={{ height: lines.length * ROW_PX }}>
          {lines.slice(first, last).map((e, i) => (
            <button
              type="button"
              key={e.n}
              className={`line ${e.level}`}
              style={{ position: 'absolute', top: (first + i) * ROW_PX, height: ROW_PX }}
              onClick={() => setOpen(e)}
            >
              <Highlighted text={formatLine(e)} term={search} />
            </button>
          ))}
        </div>
      </div>
      {open && (
        <div className="details" data-testid="details">
          <button type="button" onClick={() => setOpen(null)}>
            close
          </button>
          <pre>
            {[open.message, open.location && `at ${open.location}`, open.callStack]
              .filter(Boolean)
              .join('\n')}
          </pre>
        </div>
      )}
    </section>
  );
}

/** Search matches marked; keys are the pieces' offsets in the text. */
function Highlighted({ text, term }: { text: string; term: string }) {
  let at = 0;
  return (
    <>
      {highlight(text, term).map(([piece, hit]) => {
        const key = at;
        at += piece.length;
        return hit ? <mark key={key}>{piece}</mark> : <span key={key}>{piece}</span>;
      })}
    </>
  );
}
