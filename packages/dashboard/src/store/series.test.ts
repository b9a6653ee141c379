// Series: a fixed ring, windows by time, panning back, min/max decimation that keeps spikes.
import { describe, expect, it } from 'vitest';
import { Series } from './series.js';

describe('Series', () => {
  const s = new Series(1000, ['v']);
  for (let i = 0; i < 1500; i++) s.push(1_000_000 + i * 20, [i === 1400 ? 99 : i % 10]);

  it('keeps the newest capacity rows', () => {
    expect(s.length).toBe(1000);
    const [t] = s.window(Number.POSITIVE_INFINITY);
    expect(t[0]).toBeCloseTo((1_000_000 + 500 * 20) / 1000);
  });

  it('returns a time window, and a panned one ending earlier', () => {
    const [t] = s.window(1);
    expect(t.length).toBe(51);
    const [back] = s.window(1, Number.POSITIVE_INFINITY, 5);
    expect(back.at(-1)).toBeCloseTo((1_000_000 + 1249 * 20) / 1000);
  });

  it('decimates to min/max pairs and keeps a one-sample spike', () => {
    const [t, v] = s.window(Number.POSITIVE_INFINITY, 100);
    expect(t.length).toBe(100);
    expect(Math.max(...v)).toBe(99);
    expect(Math.min(...v)).toBe(0);
  });
});
