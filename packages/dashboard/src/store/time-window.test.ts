// The shared window: ranges, clamped panning, jumps that centre (and stop following), spans about
// the same centre, drag-zoom.
import { describe, expect, it } from 'vitest';
import { centredOn, clampEnd, panned, respanned, windowRange, zoomed } from './time-window.js';

const first = 1_000_000;
const last = first + 600_000; // ten minutes held

describe('the shared window', () => {
  it('ends at the newest data when following, else where it was put', () => {
    expect(windowRange({ seconds: 60, end: null }, first, last)).toEqual([last - 60_000, last]);
    expect(windowRange({ seconds: 60, end: first + 90_000 }, first, last)).toEqual([
      first + 30_000,
      first + 90_000,
    ]);
    expect(windowRange({ seconds: Number.POSITIVE_INFINITY, end: null }, first, last)).toEqual([
      first,
      last,
    ]);
  });

  it('pans by half a span and stops at the oldest and newest data', () => {
    let w = { seconds: 60, end: null as number | null };
    for (let i = 0; i < 100; i++) w = panned(w, -1, first, last);
    expect(w.end).toBe(first + 60_000);
    for (let i = 0; i < 100; i++) w = panned(w, 1, first, last);
    expect(w.end).toBeNull(); // at the newest: following again
    expect(clampEnd(first - 5, 60, first, last)).toBe(first + 60_000);
    expect(clampEnd(last + 5, 60, Number.NaN, Number.NaN)).toBeNull();
  });

  it('a jump centres the moment, narrows "all" to a minute, and stops following', () => {
    expect(centredOn({ seconds: 60, end: null }, first + 300_000, first, last)).toEqual({
      seconds: 60,
      end: first + 330_000,
    });
    expect(
      centredOn({ seconds: Number.POSITIVE_INFINITY, end: null }, first + 300_000, first, last),
    ).toEqual({ seconds: 60, end: first + 330_000 });
    // A recent moment: the window ends at the newest data, pinned there.
    expect(centredOn({ seconds: 60, end: null }, last - 1000, first, last)).toEqual({
      seconds: 60,
      end: last,
    });
  });

  it('another span keeps the centre; a drag zooms to what it selected', () => {
    expect(respanned({ seconds: 60, end: first + 330_000 }, 12, first, last)).toEqual({
      seconds: 12,
      end: first + 306_000,
    });
    expect(respanned({ seconds: 60, end: null }, 300, first, last)).toEqual({
      seconds: 300,
      end: null,
    });
    expect(zoomed(first + 10_000, first + 20_000, first, last)).toEqual({
      seconds: 10,
      end: first + 20_000,
    });
    expect(zoomed(first + 10_000, first + 10_100, first, last).seconds).toBe(1);
  });
});
