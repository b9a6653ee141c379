// A chart's y range (issue 22): the usual range, widened to hold every finite value shown, so a
// battery sag to 4.7 V is drawn down to 4 V, never flat on a 6 V floor; gaps (NaN) are no values.
import type uPlot from 'uplot';
import { describe, expect, it } from 'vitest';
import { atLeast } from './TimeChart.js';

const shown = (...columns: number[][]) =>
  ({ data: [[], ...columns.map((c) => Float64Array.from(c))] }) as unknown as uPlot;

describe('y ranges', () => {
  it('the usual battery range, widened to the lowest and highest value shown', () => {
    const battery = atLeast([6, 13]);
    expect(battery(shown([12.4, 11.9, 12.1]))).toEqual([6, 13]);
    expect(battery(shown([12.4, 4.7, Number.NaN, 12.1]))).toEqual([4, 13]);
    expect(battery(shown([13.6]))).toEqual([6, 14]);
    expect(battery(shown([Number.NaN]))).toEqual([6, 13]); // nothing shown: the usual range
  });
});

describe('time labels', () => {
  it('to the second, or finer when ticks are closer (a 6 s log never shows a second twice)', async () => {
    const { timeLabels } = await import('./TimeChart.js');
    const t = new Date(2026, 0, 1, 12, 0, 5).getTime() / 1000;
    expect(timeLabels([t, t + 5, t + 10])).toEqual(['12:00:05', '12:00:10', '12:00:15']);
    expect(timeLabels([t, t + 0.5, t + 1])).toEqual(['12:00:05.0', '12:00:05.5', '12:00:06.0']);
    const fine = timeLabels([t, t + 0.02, t + 0.04]);
    expect(new Set(fine).size).toBe(3);
  });
});

describe('gaps', () => {
  it('every NaN goes to uPlot as null (it breaks a line only there), times untouched', async () => {
    const { withGaps } = await import('./TimeChart.js');
    const time = Float64Array.from([1, 2, 3]);
    const drawn = withGaps([time, Float64Array.from([12, Number.NaN, 11])]);
    expect(drawn[0]).toBe(time);
    expect(drawn[1]).toEqual([12, null, 11]);
  });
});
