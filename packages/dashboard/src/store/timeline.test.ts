// The timeline: matches where auto follows a disabled stretch, brownouts, errors; next/previous.
import { describe, expect, it } from 'vitest';
import { nextEvent, timelineEvents } from './timeline.js';

describe('timeline', () => {
  const state = {
    modeBands: [
      [0, 'disabled'],
      [1000, 'autonomous'],
      [16_000, 'disabled'],
      [19_000, 'teleop'],
      [154_000, 'disabled'],
      [600_000, 'autonomous'],
    ] as [number, string][],
    brownouts: [20_000, 700_000],
  };
  const console = [
    { n: 1, t: 30_000, level: 'error' as const, message: 'boom', sequence: 1, timestamp: 1 },
    { n: 2, t: 31_000, level: 'stdout' as const, message: 'hi', sequence: 2, timestamp: 2 },
  ];
  const events = timelineEvents(state, console);

  it('finds two matches, two brownouts and the error, in time order', () => {
    expect(events.filter((e) => e.kind === 'match').map((e) => e.t)).toEqual([1000, 600_000]);
    expect(events.filter((e) => e.kind === 'brownout').map((e) => e.t)).toEqual([20_000, 700_000]);
    expect(events.filter((e) => e.kind === 'error').map((e) => e.label)).toEqual(['boom']);
    expect(events.every((e, i) => i === 0 || e.t >= events[i - 1].t)).toBe(true);
  });

  it('next and previous of a kind from any time', () => {
    expect(nextEvent(events, 'match', 1000, 1)?.t).toBe(600_000);
    expect(nextEvent(events, 'brownout', 0, 1)?.t).toBe(20_000);
    expect(nextEvent(events, 'brownout', 700_000, -1)?.t).toBe(20_000);
    expect(nextEvent(events, 'match', 600_000, 1)).toBeNull();
  });
});
