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

  it('a gap in time is a gap in the line, decimated or not (a 6 s outage is never a diagonal)', () => {
    const g = new Series(10_000, ['v']);
    for (let i = 0; i < 500; i++) g.push(2_000_000 + i * 20, [12]);
    for (let i = 0; i < 500; i++) g.push(2_000_000 + 16_000 + i * 20, [11]); // 6 s with no rows
    const [t, v] = g.window(Number.POSITIVE_INFINITY);
    expect(t.length).toBe(1001); // the rows and one NaN between them
    const hole = v.findIndex(Number.isNaN);
    expect([t[hole - 1], t[hole + 1]]).toEqual([2_009_980 / 1000, 2_016_000 / 1000]);
    // Decimated to 100 points at 1366 px: the buckets inside the outage are NaN.
    const [dt, dv] = g.window(Number.POSITIVE_INFINITY, 100);
    const inside = [...dt].map((x, i) => [x, dv[i]]).filter(([x]) => x > 2_010.2 && x < 2_015.8);
    expect(inside.length).toBeGreaterThan(0);
    expect(inside.every(([, y]) => Number.isNaN(y))).toBe(true);
    // Rows 20 ms apart are never split.
    expect([...g.between(2_000_000, 2_009_980)[1]].some(Number.isNaN)).toBe(false);
  });
});

describe('times and lengths as the page says them', () => {
  it('local date and time in any zone (never UTC ISO beside local axes); m:ss lengths', async () => {
    const { duration, localDateTime } = await import('./format.js');
    const t = Date.UTC(2026, 2, 14, 23, 30, 5); // 2026-03-14 23:30:05 UTC
    const zone = process.env.TZ;
    try {
      process.env.TZ = 'America/Chicago';
      expect(localDateTime(t)).toBe('2026-03-14 18:30:05');
      process.env.TZ = 'Europe/Berlin';
      expect(localDateTime(t)).toBe('2026-03-15 00:30:05'); // another day, the same moment
    } finally {
      process.env.TZ = zone;
    }
    expect([duration(150.4), duration(9), duration(3723), duration(null)]).toEqual([
      '2:30',
      '0:09',
      '1:02:03',
      '--',
    ]);
  });
});
