// Every PDP/PDH channel (16 or 24, from the data) as a live bar, the total, a history chart, and
// channel names kept in localStorage.
import { useState } from 'react';
import { TimeChart } from '../../charts/TimeChart.js';
import { onFrame, useStore, useStoreObject } from '../../react/use-store.js';
import { breakerTripTimes, loadChannelNames, saveChannelNames } from './channels.js';

/** A channel's current, or a dash when it is missing (a NaN the robot sent, no data). */
const amps = (a: number | null | undefined) =>
  a === null || a === undefined ? '-- A' : `${a.toFixed(2)} A`;

/** A trip is a channel above this falling to about zero (a 40 A breaker, the common size). */
const BREAKER_AMPS = 40;

export function Power() {
  const store = useStoreObject();
  const { pdp, channels } = useStore((s) => ({ pdp: s.pdp, channels: s.channels }));
  const [names, setNames] = useState(loadChannelNames);
  const currents = pdp?.currents ?? [];
  const count = channels || 16;
  // A channel whose value is missing (null: not a finite number) counts as 0 in the total.
  const total = currents.reduce<number>((a, b) => a + (b ?? 0), 0);
  const rename = (i: number, name: string) => {
    const next = [...names];
    next[i] = name;
    setNames(next);
    saveChannelNames(next);
  };
  const totalData = () => {
    const [t, ...cols] = store.currents.window(60, 1000);
    const sum = new Float64Array(t.length);
    for (let c = 0; c < count; c++)
      for (let i = 0; i < t.length; i++) sum[i] += Number.isNaN(cols[c][i]) ? 0 : cols[c][i];
    return [t, sum] as [Float64Array, Float64Array];
  };
  return (
    <section className="power">
      <h2>
        Power distribution: {count} channels,{' '}
        <span data-testid="total-current">{total.toFixed(1)} A</span> total
      </h2>
      <div className="channels">
        {Array.from({ length: count }, (_, i) => (
          // biome-ignore lint/suspicious/noArrayIndexKey: the index is the channel number, its identity
          <div className="channel" key={`ch${i}`}>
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
          </div>
        ))}
      </div>
      <TimeChart
        key={`channels-${count}`}
        title="Channel currents (A), last minute"
        series={Array.from({ length: count }, (_, i) => ({
          label: names[i] || `ch ${i}`,
          stroke: `hsl(${(i * 360) / count}, 70%, 45%)`,
        }))}
        data={() =>
          store.currents.window(60, 1000).slice(0, count + 1) as [Float64Array, ...Float64Array[]]
        }
        onFrame={onFrame}
        version={() => store.currents.lastTime}
        height={220}
        markers={() => {
          // Breaker trips: a channel above its rating falling to about zero.
          const [t, ...cols] = store.currents.window(60);
          return cols.slice(0, count).flatMap((c) => breakerTripTimes(t, c, BREAKER_AMPS));
        }}
      />
      <TimeChart
        title="Total current (A), last minute"
        series={[{ label: 'total', stroke: '#d1242f' }]}
        data={totalData}
        onFrame={onFrame}
        version={() => store.currents.lastTime}
        markers={() => store.state.brownouts.map((t) => t / 1000)}
      />
    </section>
  );
}
