// Series: a fixed ring, windows and ranges by time, min/max decimation that keeps spikes.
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

  it('returns a time window, and any range by time (both ends included)', () => {
    const [t] = s.window(1);
    expect(t.length).toBe(51);
    const [back] = s.between(1_000_000 + 1200 * 20, 1_000_000 + 1249 * 20);
    expect(back.length).toBe(50);
    expect(back.at(-1)).toBeCloseTo((1_000_000 + 1249 * 20) / 1000);
    expect(s.between(0, 1_000_000 + 499 * 20)[0].length).toBe(0); // before the oldest kept
    expect(new Series(10, ['v']).between(0, 1e15)[0].length).toBe(0);
  });

  it('decimates to min/max pairs and keeps a one-sample spike', () => {
    const [t, v] = s.window(Number.POSITIVE_INFINITY, 100);
    expect(t.length).toBe(100);
    expect(Math.max(...v)).toBe(99);
    expect(Math.min(...v)).toBe(0);
  });
});
