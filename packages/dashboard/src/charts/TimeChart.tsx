// The one uPlot wrapper: columnar data prepared outside React, setData once per frame tick.
import { useEffect, useRef } from 'react';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { clockMs } from '../store/format.js';

export interface TimeChartProps {
  /** Said to screen readers; the visible title is the view's, beside the live value. */
  title: string;
  /** Series labels and colours, in the order data() returns the columns. */
  series: { label: string; stroke: string }[];
  /** [time seconds, ...columns]; called once per frame. */
  data: () => uPlot.AlignedData;
  /** Frame subscription: call the callback once per frame. */
  onFrame: (draw: () => void) => () => void;
  /** Fixed height in px; without it the chart fills its box (a flex item). */
  height?: number;
  /** false: no time labels under this chart (one under a stack of charts is enough). */
  timeLabels?: boolean;
  /** The usual y range; widened to hold every value shown (never a value on the floor). */
  yRange?: [number, number];
  /** The x range (Unix s) the shared window shows; without it, the data's own. */
  xRange?: () => [number, number];
  /** Mode bands drawn behind the lines (Unix s). */
  bands?: () => { from: number; to: number; color: string }[];
  /** Moments as coloured lines (Unix s). */
  /** Moments: a thin line through the plot, or (`strip`, a kind that comes in hundreds) a tick in
   * a strip along its top, so many of them read as density, never as a wall. */
  markers?: () => { t: number; color: string; strip?: boolean }[];
  /** The shared cursor (Unix s), a dashed line; null: none. */
  cursor?: () => number | null;
  /** Horizontal reference lines (e.g. 7 V on the battery chart). */
  levels?: { value: number; color: string }[];
  /** A range dragged on the chart (Unix ms). */
  onZoom?: (fromMs: number, toMs: number) => void;
  /** A click on the chart at a time (Unix ms). */
  onPick?: (tMs: number) => void;
  /** The pointer over the plot at a time (Unix ms), or off it (null). */
  onHover?: (tMs: number | null) => void;
  /** A double-click: back to the default window. */
  onReset?: () => void;
  /** Show uPlot's legend (a chart of many series, where colour alone does not say which). */
  legend?: boolean;
  sync?: string;
  /** Changes when what it shows does; an unchanged chart is not redrawn (a panned window or a replay costs nothing). */
  version?: () => number | string;
}

/**
 * Charts redraw at most this often (20 Hz), and a moving window only once it has moved
 * PIXELS_PER_REDRAW (a minute over 1,000 px: every 120 ms; 12 s: 20 Hz). Painting is most of
 * what the charts cost, and a strip chart stepping 2 px reads as smooth.
 */
const REDRAW_MS = 50;
const PIXELS_PER_REDRAW = 2;

/**
 * A design token of the page's theme (styles.css), read once per theme: reading computed style on
 * every draw made the browser recompute styles 100 times a second.
 */
const tokens = new Map<string, string>();
const token = (name: string, fallback: string) => () => {
  const key = `${document.body.className}${name}`;
  let v = tokens.get(key);
  if (v === undefined) {
    v = getComputedStyle(document.body).getPropertyValue(name).trim() || fallback;
    tokens.set(key, v);
  }
  return v;
};
/** The height of the strip along a plot's top where dense moments (warnings) are ticked. */
const STRIP_PX = 6;

/** Axis text, ticks and grid in the theme's colours (black on black in the dark theme before). */
const themedAxis = (extra: uPlot.Axis = {}): uPlot.Axis => ({
  stroke: token('--axis', '#4a4f57'),
  grid: { stroke: token('--grid', 'rgba(0,0,0,0.12)'), width: 1 },
  ticks: { stroke: token('--grid', 'rgba(0,0,0,0.12)'), width: 1, size: 4 },
  font: '11px system-ui, sans-serif',
  ...extra,
});
/**
 * Local time at the ticks, to the second, or finer when the ticks are closer than a second (a
 * 6 s log must not show one second twice).
 */
export const timeLabels = (splits: number[]): string[] => {
  const step = splits.length > 1 ? splits[1] - splits[0] : 1;
  const chars = step >= 1 ? 8 : step >= 0.1 ? 10 : step >= 0.01 ? 11 : 12;
  return splits.map((s) => clockMs(s * 1000).slice(0, chars));
};
/** One line of local time under a chart (uPlot's default is two, date and time). */
const timeAxis = themedAxis({ size: 22, space: 70, values: (_u, splits) => timeLabels(splits) });
/** A chart above others in a stack: the time grid, the labels once under the stack (issue 22). */
const timeGrid = themedAxis({
  size: 4,
  space: 70,
  ticks: { show: false },
  values: (_u, splits) => splits.map(() => ''),
});
/** Values on the left in a fixed width, so the charts' x axes line up. */
const valueAxis = themedAxis({ size: 50, space: 18 });

/**
 * The y range of the finite values: series are typed arrays, where a gap (no robot, an unmeasured
 * trip time) is NaN, and uPlot's own autoscale takes NaN into its min and max (a blank chart).
 */
function finiteRange(u: uPlot): uPlot.Range.MinMax {
  const [lo, hi] = finiteExtent(u);
  if (lo > hi) return [0, 1];
  return uPlot.rangeNum(lo, hi, 0.1, true);
}

/** The lowest and highest finite value shown (lo > hi when there is none). */
function finiteExtent(u: uPlot): [number, number] {
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (let s = 1; s < u.data.length; s++) {
    const column = u.data[s] as ArrayLike<number | null>;
    for (let i = 0; i < column.length; i++) {
      const v = column[i];
      if (v === null || !Number.isFinite(v)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return [lo, hi];
}

/**
 * The data with every NaN (a gap: no robot, an outage, an empty bucket) as null: uPlot breaks a
 * line only at null, and draws straight across a NaN (issue 22: a 6 s outage was a diagonal).
 */
export function withGaps(data: uPlot.AlignedData): uPlot.AlignedData {
  return data.map((column, i) => {
    if (i === 0) return column;
    const out: (number | null)[] = new Array(column.length);
    for (let k = 0; k < column.length; k++) {
      const v = column[k];
      out[k] = v === null || v === undefined || Number.isNaN(v) ? null : v;
    }
    return out;
  }) as uPlot.AlignedData;
}

/**
 * A usual range that always holds what is shown (issue 22): a battery chart of 6-13 V still shows
 * a sag to 4.7 V, down to the whole volt below it.
 */
export const atLeast =
  ([min, max]: [number, number]) =>
  (u: uPlot): uPlot.Range.MinMax => {
    const [lo, hi] = finiteExtent(u);
    return lo > hi ? [min, max] : [Math.min(min, Math.floor(lo)), Math.max(max, Math.ceil(hi))];
  };

export function TimeChart(props: TimeChartProps) {
  const host = useRef<HTMLDivElement>(null);
  // The chart is built once; it reads the latest props (data, bands) through this ref each frame.
  const latest = useRef(props);
  latest.current = props;
  useEffect(() => {
    const props = latest.current;
    const el = host.current;
    // No 2D canvas (a DOM without one, as in component tests): no chart, nothing to update.
    if (!el || !document.createElement('canvas').getContext('2d')) return;
    const height = () => props.height ?? Math.max(60, el.clientHeight);
    const overlay: uPlot.Plugin = {
      hooks: {
        drawClear: (u) => {
          const ctx = u.ctx;
          const { left, top, width, height } = u.bbox;
          // Everything here stays inside the plot: nothing covers the axis labels.
          ctx.save();
          ctx.beginPath();
          ctx.rect(left, top, width, height);
          ctx.clip();
          for (const b of latest.current.bands?.() ?? []) {
            const x0 = u.valToPos(b.from, 'x', true);
            const x1 = u.valToPos(b.to, 'x', true);
            ctx.fillStyle = b.color;
            ctx.fillRect(x0, top, Math.max(1, x1 - x0), height);
          }
          for (const m of latest.current.markers?.() ?? []) {
            ctx.fillStyle = m.color;
            const x = Math.round(u.valToPos(m.t, 'x', true));
            if (m.strip) ctx.fillRect(x, top, 1, STRIP_PX);
            else ctx.fillRect(x, top, 1, height);
          }
          for (const l of latest.current.levels ?? []) {
            ctx.fillStyle = l.color;
            ctx.fillRect(left, Math.round(u.valToPos(l.value, 'y', true)), width, 1);
          }
          ctx.restore();
        },
        draw: (u) => {
          // What was drawn, for tests and outside checks: the scales (x in Unix s) and the plot's
          // box in CSS px within the canvas.
          const r = devicePixelRatio;
          const b = u.bbox;
          Object.assign(u.root.dataset, {
            xMin: String(u.scales.x.min),
            xMax: String(u.scales.x.max),
            yMin: String(u.scales.y.min),
            yMax: String(u.scales.y.max),
            plot: [b.left / r, b.top / r, b.width / r, b.height / r].join(' '),
          });
          const t = latest.current.cursor?.();
          if (t === null || t === undefined) return;
          const x = u.valToPos(t, 'x', true);
          if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) return;
          const ctx = u.ctx;
          ctx.save();
          ctx.strokeStyle = token('--fg', '#1f2328')();
          ctx.setLineDash([4, 3]);
          ctx.lineWidth = 1.5;
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
          ctx.restore();
        },
        // The pointer's time, for the values beside the charts (issue 22: a readout on hover).
        setCursor: (u) => {
          const left = u.cursor.left ?? -1;
          latest.current.onHover?.(left < 0 ? null : u.posToVal(left, 'x') * 1000);
        },
        // A drag selects a range: the shared window zooms to it (every view), not this chart alone.
        setSelect: (u) => {
          if (u.select.width < 3) return;
          const from = u.posToVal(u.select.left, 'x') * 1000;
          const to = u.posToVal(u.select.left + u.select.width, 'x') * 1000;
          u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
          latest.current.onZoom?.(from, to);
        },
      },
    };
    const plot = new uPlot(
      {
        width: el.clientWidth || 600,
        height: height(),
        // Room for the top tick label only: uPlot's own padding left 17 px empty above each plot.
        padding: [8, 12, 0, 0],
        cursor: {
          ...(props.sync ? { sync: { key: props.sync } } : {}),
          drag: { x: true, y: false, setScale: false },
        },
        scales: {
          x: {
            time: true,
            range: (_u, min, max) => {
              const r = latest.current.xRange?.();
              return r && Number.isFinite(r[0]) && Number.isFinite(r[1]) && r[1] > r[0]
                ? r
                : [min, max];
            },
          },
          y: { range: props.yRange ? atLeast(props.yRange) : finiteRange },
        },
        series: [
          {},
          ...props.series.map((s) => ({
            label: s.label,
            stroke: s.stroke,
            width: 1.5,
            spanGaps: false,
          })),
        ],
        axes: [props.timeLabels === false ? timeGrid : timeAxis, valueAxis],
        plugins: [overlay],
        legend: { show: props.legend ?? false, live: true },
      },
      withGaps(props.data()),
      el,
    );
    plot.root.setAttribute('aria-label', props.title);
    // A click (not the end of a drag) puts the shared cursor there.
    let downX = 0;
    const down = (e: MouseEvent) => {
      downX = e.clientX;
    };
    const click = (e: MouseEvent) => {
      if (Math.abs(e.clientX - downX) > 3) return;
      latest.current.onPick?.(plot.posToVal(e.offsetX, 'x') * 1000);
    };
    const reset = () => latest.current.onReset?.();
    plot.over.addEventListener('mousedown', down);
    plot.over.addEventListener('click', click);
    plot.over.addEventListener('dblclick', reset);
    const resize = new ResizeObserver(() =>
      plot.setSize({ width: el.clientWidth || 600, height: height() }),
    );
    resize.observe(el);
    // The theme is a class on <body>: redraw in its colours when it changes.
    const theme = new MutationObserver(() => plot.redraw(false));
    theme.observe(document.body, { attributes: true, attributeFilter: ['class'] });
    let drawnAt = 0;
    let drawnVersion: number | string = Number.NaN;
    const stop = props.onFrame(() => {
      const now = performance.now();
      const version = latest.current.version?.() ?? now;
      const range = latest.current.xRange?.();
      const msPerPixel = range
        ? ((range[1] - range[0]) * 1000) / Math.max(1, plot.bbox.width / devicePixelRatio)
        : 0;
      const wait = Number.isFinite(msPerPixel)
        ? Math.max(REDRAW_MS, msPerPixel * PIXELS_PER_REDRAW)
        : REDRAW_MS;
      if (now - drawnAt < wait || version === drawnVersion) return;
      drawnAt = now;
      drawnVersion = version;
      plot.setData(withGaps(latest.current.data()));
    });
    return () => {
      stop();
      resize.disconnect();
      theme.disconnect();
      plot.destroy();
    };
  }, []);
  return <div className={props.height ? 'chart' : 'chart fill'} ref={host} />;
}
