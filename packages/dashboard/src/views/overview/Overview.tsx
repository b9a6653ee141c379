// Battery, round trip, lost packets, CPU and CAN in the shared window, cursor-synced, with mode
// bands behind them, moment markers and each chart's live value; the event list beside them.
// The charts fill the height they are given, so the view fits a DS laptop's screen (issue 12).
import { TimeChart } from '../../charts/TimeChart.js';
import { onFrame, useStore, useStoreObject } from '../../react/use-store.js';
import { withUnit } from '../../store/format.js';
import type { StoreState } from '../../store/store.js';
import { EventList } from './EventList.js';
import { chartBands, chartMarkers } from './marks.js';
import { WindowBar } from './WindowBar.js';

const charts = [
  // Around a real battery, with a line at 7 V, where the header's battery turns red (issue 12).
  {
    title: 'Battery',
    unit: 'V',
    digits: 2,
    column: 1,
    stroke: '#2a9d3a',
    yRange: [6, 13] as [number, number],
    levels: [{ value: 7, color: 'rgba(209, 36, 47, 0.7)' }],
  },
  { title: 'Round trip', unit: 'ms', digits: 1, column: 2, stroke: '#1f6feb' },
  {
    title: 'Lost packets',
    unit: '%',
    digits: 0,
    column: 3,
    stroke: '#d1242f',
    yRange: [0, 100] as [number, number],
  },
  {
    title: 'CPU',
    unit: '%',
    digits: 0,
    column: 4,
    stroke: '#8250df',
    yRange: [0, 100] as [number, number],
  },
  {
    title: 'CAN',
    unit: '%',
    digits: 0,
    column: 5,
    // Brown: no moment group's colour (warnings are amber).
    stroke: '#8c564b',
    yRange: [0, 100] as [number, number],
  },
];

/** The latest value of a column (at the cursor in a replay). */
const latest: Record<number, (s: StoreState) => number | null> = {
  1: (s) => (s.sample?.comms ? s.sample.battery : null),
  2: (s) => (s.sample?.comms ? s.sample.tripMs : null),
  3: (s) => (s.sample?.comms ? s.sample.lostPercent : null),
  4: (s) => s.cpuPercent,
  5: (s) => s.canUtilization,
};

/**
 * A chart's value, its own component (only it re-renders as values arrive): under the pointer,
 * else at the cursor, else the latest (a replay's state is at the cursor already).
 */
function LiveValue({ column, unit, digits }: { column: number; unit: string; digits: number }) {
  const store = useStoreObject();
  const { v, at } = useStore((s) => {
    const t = store.readoutTime();
    if (t === null) return { v: latest[column](s), at: null };
    const row = store.link.rowAt(t);
    const value = row ? row.values[column - 1] : Number.NaN;
    return {
      v: Number.isFinite(value) ? value : null,
      at: s.hover !== null ? 'pointer' : 'cursor',
    };
  });
  // Not live (no server or no data): the number is dimmed, never shown as current.
  const live = useStore((s) => s.link === 'live');
  return (
    <span
      className={`live-value ${live ? '' : 'stale'} ${at ? 'at-cursor-value' : ''}`}
      data-testid={`live-${column}`}
      data-at={at ?? 'latest'}
      title={at ? `at the ${at}` : 'the latest'}
    >
      {withUnit(v, unit, digits)}
    </span>
  );
}

export function Overview() {
  const store = useStoreObject();
  // Long windows are decimated to min/max per pixel-ish bucket (1,000 points).
  const data = (column: number) => () => {
    const [from, to] = store.range();
    const all = store.link.between(from, to, 1000);
    return [all[0], all[column]] as [Float64Array, Float64Array];
  };
  return (
    <section className="overview">
      <WindowBar />
      <div className="overview-body">
        <div className="charts">
          {charts.map((c) => (
            <div key={c.title} className="chart-box">
              <div className="chart-head">
                <span className="chart-title">
                  {c.title} ({c.unit})
                </span>
                <LiveValue column={c.column} unit={c.unit} digits={c.digits} />
              </div>
              <TimeChart
                title={`${c.title} (${c.unit})`}
                series={[{ label: c.title, stroke: c.stroke }]}
                data={data(c.column)}
                onFrame={onFrame}
                yRange={c.yRange}
                timeLabels={c === charts[charts.length - 1]}
                levels={'levels' in c ? c.levels : undefined}
                xRange={() => {
                  const [from, to] = store.range();
                  return [from / 1000, to / 1000];
                }}
                bands={() => chartBands(store)}
                markers={() => chartMarkers(store)}
                cursor={() => (store.state.cursor === null ? null : store.state.cursor / 1000)}
                onZoom={(from, to) => store.zoom(from, to)}
                onPick={(t) => store.setCursor(t)}
                onHover={(t) => store.setHover(t)}
                onReset={() => store.resetWindow()}
                sync="timeline"
                version={() => store.drawKey()}
              />
            </div>
          ))}
        </div>
        <EventList />
      </div>
    </section>
  );
}
