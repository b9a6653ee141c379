// Battery, round trip, lost packets, CPU and CAN, cursor-synced, with mode bands behind them;
// 12 s / 1 min / 5 min / all windows and a follow-live lock.
import { useEffect, useState } from 'react';
import { TimeChart } from '../../charts/TimeChart.js';
import { onFrame, useStore, useStoreObject } from '../../react/use-store.js';
import type { Series } from '../../store/series.js';
import { nextEvent, type TimelineKind, timelineEvents } from '../../store/timeline.js';

export const windows = {
  '12 s': 12,
  '1 min': 60,
  '5 min': 300,
  all: Number.POSITIVE_INFINITY,
} as const;
const bandColors: Record<string, string> = {
  autonomous: 'rgba(255, 170, 0, 0.12)',
  teleop: 'rgba(0, 150, 255, 0.10)',
  test: 'rgba(150, 0, 255, 0.10)',
  disabled: 'rgba(0, 0, 0, 0)',
};
const charts = [
  // Around a real battery, with the roboRIO's brownout line at 6.8 V drawn (issue 12).
  {
    title: 'Battery (V)',
    unit: 'V',
    digits: 2,
    column: 1,
    stroke: '#2a9d3a',
    yRange: [6, 13] as [number, number],
    levels: [{ value: 6.8, color: 'rgba(209, 36, 47, 0.7)' }],
  },
  { title: 'Round trip (ms)', unit: 'ms', digits: 1, column: 2, stroke: '#1f6feb' },
  {
    title: 'Lost packets (%)',
    unit: '%',
    digits: 0,
    column: 3,
    stroke: '#d1242f',
    yRange: [0, 100] as [number, number],
  },
  {
    title: 'CPU (%)',
    unit: '%',
    digits: 0,
    column: 4,
    stroke: '#8250df',
    yRange: [0, 100] as [number, number],
  },
  {
    title: 'CAN (%)',
    unit: '%',
    digits: 0,
    column: 5,
    stroke: '#bf8700',
    yRange: [0, 100] as [number, number],
  },
];

/** How far back (s) a window of `span` seconds may end: panning stops at the oldest data. */
function panLimit(series: Series, span: number): number {
  const held = (series.lastTime - series.firstTime) / 1000;
  return Number.isFinite(held) ? Math.max(0, held - span) : 0;
}

/** A live value with its unit, or -- when there is none (never NaN on the page). */
const shown = (v: number | null | undefined, unit: string, digits: number) =>
  v === null || v === undefined || !Number.isFinite(v) ? '--' : `${v.toFixed(digits)} ${unit}`;

export function Overview() {
  const store = useStoreObject();
  const [win, setWin] = useState<keyof typeof windows>('1 min');
  const [follow, setFollow] = useState(true);
  // Panning: how far back the window ends (only while not following live).
  const [offset, setOffset] = useState(0);
  const seconds = windows[win];
  const step = Number.isFinite(seconds) ? seconds / 2 : 0;
  // A jump (an alarm or an event clicked): stop following and centre the window on that time.
  const cursor = useStore((s) => s.cursor);
  // The latest value beside each chart (the legends show one only under the pointer).
  const live = useStore((s) => [
    s.sample?.comms ? s.sample.battery : null,
    s.sample?.comms ? s.sample.tripMs : null,
    s.sample?.comms ? s.sample.lostPercent : null,
    s.cpuPercent,
    s.canUtilization,
  ]);
  useEffect(() => {
    if (cursor === null) return;
    const span = Number.isFinite(seconds) ? seconds : 60;
    if (!Number.isFinite(seconds)) setWin('1 min');
    setFollow(false);
    const back = (store.link.lastTime - cursor) / 1000 - span / 2;
    setOffset(Math.min(panLimit(store.link, span), Math.max(0, back)));
  }, [cursor, seconds, store]);
  /** The time the window is centred on now (Unix ms). */
  const centre = () =>
    store.link.lastTime -
    (follow ? 0 : offset) * 1000 -
    (Number.isFinite(seconds) ? seconds : 0) * 500;
  const jump = (kind: TimelineKind, direction: 1 | -1) => {
    const events = timelineEvents(store.state, store.console);
    // Past the last one (or before the first), it goes round: "next" from the live edge of a
    // replay is the log's first.
    const e =
      nextEvent(events, kind, centre(), direction) ??
      nextEvent(
        events,
        kind,
        direction === 1 ? Number.NEGATIVE_INFINITY : Number.POSITIVE_INFINITY,
        direction,
      );
    if (e) store.jumpTo(e.t);
  };
  store.view = { seconds, endOffsetSeconds: follow ? 0 : offset };
  // Long windows are decimated to min/max per pixel-ish bucket (1,000 points).
  const data = (column: number) => () => {
    const all = store.link.window(seconds, 1000, follow ? 0 : offset);
    return [all[0], all[column]] as [Float64Array, Float64Array];
  };
  const bands = () => {
    const b = store.state.modeBands;
    const end = store.link.lastTime / 1000;
    return b.map(([t, mode], i) => ({
      from: t / 1000,
      to: (b[i + 1]?.[0] ?? end * 1000) / 1000,
      color: bandColors[mode] ?? 'transparent',
    }));
  };
  // Brownouts, and in a replay the DS's error and warning events, as markers.
  const markers = () => [
    ...store.state.brownouts.map((t) => t / 1000),
    ...(store.replaying
      ? store.console
          .filter((c) => c.level === 'error' || c.level === 'warning')
          .map((c) => c.t / 1000)
      : []),
  ];
  return (
    <section className="overview">
      <div className="toolbar">
        {Object.keys(windows).map((w) => (
          <button
            key={w}
            type="button"
            className={w === win ? 'active' : ''}
            onClick={() => setWin(w as keyof typeof windows)}
          >
            {w}
          </button>
        ))}
        <button
          type="button"
          aria-label="pan back"
          disabled={!step}
          onClick={() => {
            setFollow(false);
            setOffset(
              Math.min(panLimit(store.link, Number.isFinite(seconds) ? seconds : 0), offset + step),
            );
          }}
        >
          ◀
        </button>
        <button
          type="button"
          aria-label="pan forward"
          disabled={!step || follow}
          onClick={() => setOffset(Math.max(0, offset - step))}
        >
          ▶
        </button>
        <label>
          <input
            type="checkbox"
            checked={follow}
            onChange={(e) => {
              setFollow(e.target.checked);
              setOffset(0);
            }}
          />{' '}
          follow live
        </label>
        <span className="hint">drag on a chart to zoom, double-click to reset</span>
      </div>
      <div className="toolbar jumps">
        {(['match', 'brownout', 'error'] as const).map((kind) => (
          <span key={kind}>
            <button type="button" aria-label={`previous ${kind}`} onClick={() => jump(kind, -1)}>
              ◀
            </button>
            {kind}
            <button type="button" aria-label={`next ${kind}`} onClick={() => jump(kind, 1)}>
              ▶
            </button>
          </span>
        ))}
      </div>
      {charts.map((c) => (
        <div key={`${c.title}-${win}`} className="chart-with-value">
          <p className="live-value" data-testid={`live-${c.column}`}>
            {shown(live[c.column - 1], c.unit, c.digits)}
          </p>
          <TimeChart
            title={c.title}
            series={[{ label: c.title, stroke: c.stroke }]}
            data={data(c.column)}
            onFrame={onFrame}
            yRange={c.yRange}
            levels={'levels' in c ? c.levels : undefined}
            bands={bands}
            markers={markers}
            sync="overview"
            version={() => store.link.lastTime + offset + (follow ? 0 : 0.5)}
            height={140}
          />
        </div>
      ))}
    </section>
  );
}
