// The one uPlot wrapper: columnar data prepared outside React, setData once per frame tick.
import { useEffect, useRef } from 'react';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export interface TimeChartProps {
  title: string;
  /** Series labels and colours, in the order data() returns the columns. */
  series: { label: string; stroke: string }[];
  /** [time seconds, ...columns]; called once per frame. */
  data: () => uPlot.AlignedData;
  /** Frame subscription: call the callback once per frame. */
  onFrame: (draw: () => void) => () => void;
  height?: number;
  yRange?: [number, number];
  /** Mode bands and markers drawn behind the lines. */
  bands?: () => { from: number; to: number; color: string }[];
  markers?: () => number[];
  /** Horizontal reference lines (e.g. the 6.8 V brownout threshold). */
  levels?: { value: number; color: string }[];
  sync?: string;
  /** Changes when the data does; an unchanged chart is not redrawn (a paused or replayed log costs nothing). */
  version?: () => number;
}

/** Charts redraw at most this often: 20 Hz reads as live and leaves the main thread mostly idle. */
const REDRAW_MS = 50;

/** A design token of the page's theme (styles.css), read when the chart draws. */
const token = (name: string, fallback: string) => () =>
  getComputedStyle(document.body).getPropertyValue(name).trim() || fallback;
/** Axis text, ticks and grid in the theme's colours (black on black in the dark theme before). */
const themedAxis = (extra: uPlot.Axis = {}): uPlot.Axis => ({
  stroke: token('--axis', '#4a4f57'),
  grid: { stroke: token('--grid', 'rgba(0,0,0,0.12)'), width: 1 },
  ticks: { stroke: token('--grid', 'rgba(0,0,0,0.12)'), width: 1 },
  ...extra,
});

/**
 * The y range of the finite values: series are typed arrays, where a gap (no robot, an unmeasured
 * trip time) is NaN, and uPlot's own autoscale takes NaN into its min and max (a blank chart).
 */
function finiteRange(u: uPlot): uPlot.Range.MinMax {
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
  if (lo > hi) return [0, 1];
  return uPlot.rangeNum(lo, hi, 0.1, true);
}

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
    const bandsPlugin: uPlot.Plugin = {
      hooks: {
        drawClear: (u) => {
          const ctx = u.ctx;
          for (const b of latest.current.bands?.() ?? []) {
            const x0 = u.valToPos(b.from, 'x', true);
            const x1 = u.valToPos(b.to, 'x', true);
            ctx.fillStyle = b.color;
            ctx.fillRect(x0, u.bbox.top, Math.max(1, x1 - x0), u.bbox.height);
          }
          for (const t of latest.current.markers?.() ?? []) {
            const x = u.valToPos(t, 'x', true);
            // Only inside the plot: a marker never covers the axis labels.
            if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
            ctx.fillStyle = 'rgba(220, 40, 40, 0.8)';
            ctx.fillRect(x, u.bbox.top, 2, u.bbox.height);
          }
          for (const l of latest.current.levels ?? []) {
            const y = u.valToPos(l.value, 'y', true);
            ctx.fillStyle = l.color;
            ctx.fillRect(u.bbox.left, y, u.bbox.width, 1);
          }
        },
      },
    };
    const plot = new uPlot(
      {
        title: props.title,
        width: el.clientWidth || 600,
        height: props.height ?? 160,
        cursor: props.sync ? { sync: { key: props.sync } } : {},
        scales: { x: { time: true }, y: { range: props.yRange ?? finiteRange } },
        series: [
          {},
          ...props.series.map((s) => ({
            label: s.label,
            stroke: s.stroke,
            width: 1.5,
            spanGaps: false,
          })),
        ],
        axes: [themedAxis(), themedAxis({ size: 50 })],
        plugins: [bandsPlugin],
        legend: { live: true },
      },
      props.data(),
      el,
    );
    const resize = new ResizeObserver(() =>
      plot.setSize({ width: el.clientWidth || 600, height: props.height ?? 160 }),
    );
    resize.observe(el);
    // The theme is a class on <body>: redraw in its colours when it changes.
    const theme = new MutationObserver(() => plot.redraw(false));
    theme.observe(document.body, { attributes: true, attributeFilter: ['class'] });
    let drawnAt = 0;
    let drawnVersion = Number.NaN;
    const stop = props.onFrame(() => {
      const now = performance.now();
      const version = latest.current.version?.() ?? now;
      if (now - drawnAt < REDRAW_MS || version === drawnVersion) return;
      drawnAt = now;
      drawnVersion = version;
      plot.setData(latest.current.data());
    });
    return () => {
      stop();
      resize.disconnect();
      theme.disconnect();
      plot.destroy();
    };
  }, []);
  return <div className="chart" ref={host} />;
}
