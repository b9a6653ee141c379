// Every PDP/PDH channel (16 or 24, from the data) as a live bar (under the pointer, else at the
// cursor, else the latest), the total, history charts in the shared window, and channel names
// kept in localStorage. The channel rows are the chart's legend: a swatch, the name, and a
// checkbox that shows or hides the channel's line, or "solo" for it alone (issue 22).
import { useState } from 'react';
import { TimeChart } from '../../charts/TimeChart.js';
import { onFrame, useStore, useStoreObject } from '../../react/use-store.js';
import { clockMs, withUnit } from '../../store/format.js';
import { chartMarkers } from '../overview/marks.js';
import { WindowBar } from '../overview/WindowBar.js';
import { loadChannelNames, saveChannelNames } from './channels.js';

/** A channel's current, or a dash when it is missing (a NaN the robot sent, no data). */
const amps = (a: number | null | undefined) =>
  a === null || a === undefined ? '-- A' : `${a.toFixed(2)} A`;

/** A channel's line colour, also its swatch beside the bar (the rows are the chart's legend). */
const channelColor = (i: number, count: number) => `hsl(${(i * 360) / count}, 70%, 45%)`;

export function Power() {
  const store = useStoreObject();
  const { pdp, channels, firstDs, at } = useStore((s) => ({
    pdp: s.pdp,
    channels: s.channels,
    firstDs: s.dsStatus?.driverStation === 'first',
    at: store.readoutTime(),
  }));
  const [names, setNames] = useState(loadChannelNames);
  // Channels whose line is hidden on the chart (their bars stay).
  const [hidden, setHidden] = useState<ReadonlySet<number>>(new Set());
  const row = at === null ? null : store.currents.rowAt(at);
  const currents: (number | null)[] = row
    ? [...row.values].map((a) => (Number.isFinite(a) ? a : null))
    : (pdp?.currents ?? []);
  const count = channels || 16;
  // A channel whose value is missing (null: not a finite number) counts as 0 in the total.
  const total = currents.reduce<number>((a, b) => a + (b ?? 0), 0);
  const toggle = (i: number) => {
    const next = new Set(hidden);
    if (!next.delete(i)) next.add(i);
    setHidden(next);
  };
  // Solo: that channel alone; solo again on it: every channel.
  const solo = (i: number) => {
    const alone = hidden.size === count - 1 && !hidden.has(i);
    setHidden(
      alone
        ? new Set()
        : new Set(Array.from({ length: count }, (_, c) => c).filter((c) => c !== i)),
    );
  };
  const channelData = () => {
    const [t, ...cols] = inWindow(1000);
    const none = new Float64Array(t.length).fill(Number.NaN);
    return [t, ...cols.slice(0, count).map((c, i) => (hidden.has(i) ? none : c))] as [
      Float64Array,
      ...Float64Array[],
    ];
  };
  const rename = (i: number, name: string) => {
    const next = [...names];
    next[i] = name;
    setNames(next);
    saveChannelNames(next);
  };
  const inWindow = (maxPoints?: number) => store.currents.between(...store.range(), maxPoints);
  // The shared window, cursor, zoom and reset: the same as the Overview's.
  const timeline = {
    onFrame,
    xRange: () => store.range().map((t) => t / 1000) as [number, number],
    cursor: () => (store.state.cursor === null ? null : store.state.cursor / 1000),
    onZoom: (from: number, to: number) => store.zoom(from, to),
    onPick: (t: number) => store.setCursor(t),
    onHover: (t: number | null) => store.setHover(t),
    onReset: () => store.resetWindow(),
    sync: 'timeline',
    version: () => `${store.drawKey()}|${[...hidden].join(',')}`,
  };
  const totalData = () => {
    const [t, ...cols] = inWindow(1000);
    // A row with no channel at all (a gap in the data) stays a gap, not a drop to 0 A.
    const sum = new Float64Array(t.length).fill(Number.NaN);
    for (let c = 0; c < count; c++)
      for (let i = 0; i < t.length; i++)
        if (!Number.isNaN(cols[c][i])) sum[i] = (Number.isNaN(sum[i]) ? 0 : sum[i]) + cols[c][i];
    return [t, sum] as [Float64Array, Float64Array];
  };
  return (
    <section className="power">
      <WindowBar />
      <h2>
        Power distribution: {count} channels,{' '}
        <span data-testid="total-current">{total.toFixed(1)} A</span> total
        {pdp === null && (
          <span className="empty">
            {' '}
            {firstDs
              ? '(the FIRST DS sends no PDP or PDH currents: they are in none of its topics or logs; frc-dashboard --robot ADDRESS reads them from the robot)'
              : '(no PDP or PDH data yet: the robot reports it once it runs)'}
          </span>
        )}
      </h2>
      <div className="channels">
        {Array.from({ length: count }, (_, i) => (
          // biome-ignore lint/suspicious/noArrayIndexKey: the index is the channel number, its identity
          <div className="channel" key={`ch${i}`}>
            <input
              type="checkbox"
              className="show-channel"
              aria-label={`show channel ${i} on the chart`}
              checked={!hidden.has(i)}
              onChange={() => toggle(i)}
              style={{ accentColor: channelColor(i, count) }}
            />
            <span className="swatch" style={{ background: channelColor(i, count) }} />
            <input
              aria-label={`channel ${i} name`}
              value={names[i] ?? ''}
              placeholder={`ch ${i}`}
              onChange={(e) => rename(i, e.target.value)}
            />
            <div
              className="bar"
              style={{ width: `${Math.min(100, ((currents[i] ?? 0) / 40) * 100)}%` }}
            />
            <span className="amps">{amps(currents[i])}</span>
            <button
              type="button"
              className="solo"
              aria-pressed={hidden.size === count - 1 && !hidden.has(i)}
              title={`channel ${i} alone on the chart (again: all)`}
              onClick={() => solo(i)}
            >
              solo
            </button>
          </div>
        ))}
      </div>
      <div className="chart-box">
        <div className="chart-head">
          <span className="chart-title">Channel currents (A)</span>
          <span
            className="live-value"
            data-at={at === null ? 'latest' : store.state.hover !== null ? 'pointer' : 'cursor'}
          >
            {at === null ? 'the latest' : `at ${clockMs(at)}`}
          </span>
        </div>
        <TimeChart
          key={`channels-${count}`}
          title="Channel currents (A)"
          series={Array.from({ length: count }, (_, i) => ({
            label: names[i] || `ch ${i}`,
            stroke: channelColor(i, count),
          }))}
          data={channelData}
          markers={() => chartMarkers(store, ['power'])}
          {...timeline}
        />
      </div>
      <div className="chart-box">
        <div className="chart-head">
          <span className="chart-title">Total current (A)</span>
          <span className="live-value" data-testid="live-total">
            {withUnit(pdp ? total : null, 'A', 1)}
          </span>
        </div>
        <TimeChart
          title="Total current (A)"
          series={[{ label: 'total', stroke: '#d1242f' }]}
          data={totalData}
          markers={() => chartMarkers(store)}
          {...timeline}
        />
      </div>
    </section>
  );
}
