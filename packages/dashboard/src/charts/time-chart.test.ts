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
