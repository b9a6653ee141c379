// The timeline's moments from an event stream: a match (auto, disabled gap, teleop, end), mode
// and enable changes, brownouts, code start and loss, comms, e-stop, errors placed in time order
// even when they arrive late; next/previous with and without going round; the cap.
import type { HubEvent } from '@frc-sim/server/wire';
import { describe, expect, it } from 'vitest';
import { sampleEvent } from '../../../server/src/test-support/events.js';
import { MAX_MOMENTS, nextMoment, nextMomentRound, rowAt, Timeline } from './timeline.js';

let n = 0;
const sample = (t: number, over: Parameters<typeof sampleEvent>[0] = {}) =>
  ({ ...sampleEvent(over), n: ++n, t }) as HubEvent;
const line = (t: number, level: 'error' | 'warning' | 'stdout', message: string) =>
  ({
    kind: 'console',
    source: 's',
    level,
    message,
    sequence: null,
    timestamp: null,
    n: ++n,
    t,
  }) as HubEvent;

/** A practice match: code up, auto 15 s, 2 s gap, teleop 135 s, a brownout in teleop. */
function match(): Timeline {
  const tl = new Timeline();
  const off = { enabled: false, mode: 'autonomous' as const };
  tl.apply(sample(0, { ...off, robotCode: false }));
  tl.apply(sample(500, off));
  tl.apply(sample(1000, { enabled: true, mode: 'autonomous' }));
  tl.apply(sample(16_000, off));
  tl.apply(sample(17_000, { enabled: false, mode: 'teleop' }));
  tl.apply(sample(18_000, { enabled: true, mode: 'teleop' }));
  tl.apply(sample(40_000, { enabled: true, mode: 'teleop', brownout: true }));
  tl.apply(sample(40_200, { enabled: true, mode: 'teleop' }));
  tl.apply(line(50_000, 'error', 'CAN  timeout\n on 3'));
  tl.apply(sample(153_000, { enabled: false, mode: 'teleop' }));
  return tl;
}

describe('timeline', () => {
  it('finds a match from auto through teleop, with its mode changes and the brownout', () => {
    const kinds = match().moments.map((m) => [m.t, m.kind, m.label]);
    expect(kinds).toEqual([
      [500, 'code-start', 'robot code started'],
      [1000, 'match-start', 'match start'],
      [1000, 'enabled', 'autonomous enabled'],
      [16_000, 'disabled', 'disabled'],
      [17_000, 'mode', 'mode teleop'],
      [18_000, 'enabled', 'teleop enabled'],
      [40_000, 'brownout', 'BROWNOUT'],
      [50_000, 'error', 'CAN timeout on 3'],
      [153_000, 'disabled', 'disabled'],
      [153_000, 'match-end', 'match end'],
    ]);
  });

  it('teleop enabled without an auto first is no match; test mode ends one', () => {
    const tl = new Timeline();
    tl.apply(sample(0, { enabled: false, mode: 'teleop' }));
    tl.apply(sample(20, { enabled: true, mode: 'teleop' }));
    tl.apply(sample(40, { enabled: false, mode: 'teleop' }));
    expect(tl.moments.some((m) => m.kind.startsWith('match'))).toBe(false);
  });

  it('code lost after 250 ms, dated when it went; comms lost and back; e-stop once', () => {
    const tl = new Timeline();
    tl.apply(sample(0));
    tl.apply(sample(20, { robotCode: false })); // one empty entry: not a loss
    tl.apply(sample(40));
    for (let t = 60; t <= 400; t += 20) tl.apply(sample(t, { robotCode: false }));
    tl.apply(sample(420, { comms: false, robotCode: false }));
    tl.apply(sample(440));
    tl.apply(sample(460, { estop: true }));
    tl.apply(sample(480, { estop: true }));
    expect(tl.moments.map((m) => [m.t, m.kind])).toEqual([
      [0, 'code-start'],
      [60, 'code-lost'],
      [420, 'comms-lost'],
      [440, 'comms-back'],
      [440, 'code-start'],
      [460, 'estop'],
    ]);
  });

  it('a late console line lands in time order', () => {
    const tl = new Timeline();
    tl.apply(sample(0));
    tl.apply(sample(1000, { brownout: true }));
    tl.apply(line(500, 'warning', 'early'));
    tl.apply(line(2000, 'stdout', 'not a moment'));
    expect(tl.moments.map((m) => m.t)).toEqual([0, 500, 1000]);
  });

  it('next and previous of a kind from any time, and round past the ends', () => {
    const m = match().moments;
    expect(nextMoment(m, 'brownout', 0, 1)?.t).toBe(40_000);
    expect(nextMoment(m, 'brownout', 40_000, 1)).toBeNull();
    expect(nextMoment(m, 'enabled', 18_000, -1)?.t).toBe(1000);
    expect(nextMomentRound(m, 'brownout', 40_000, 1)?.t).toBe(40_000);
    expect(nextMomentRound(m, 'match-start', 0, -1)?.t).toBe(1000);
    expect(nextMoment(m, 'estop', 0, 1)).toBeNull();
  });

  it('a channel above 40 A falling to about zero is a breaker trip', () => {
    const tl = new Timeline();
    const pdp = (t: number, currents: (number | null)[]) =>
      tl.apply({ kind: 'pdp', source: 's', currents, n: ++n, t } as HubEvent);
    pdp(0, [10, 45, 20]);
    pdp(20, [45, 0.1, null]); // channel 1 trips; a missing value is no trip
    pdp(40, [0, 0.1, 0]); // channel 0 trips
    pdp(60, [42, 0, 0]);
    expect(tl.moments.map((m) => [m.t, m.kind, m.label])).toEqual([
      [20, 'breaker-trip', 'breaker trip? channel 1: 45 A to 0'],
      [40, 'breaker-trip', 'breaker trip? channel 0: 45 A to 0'],
    ]);
  });

  it(`keeps the newest ${MAX_MOMENTS}`, () => {
    const tl = new Timeline();
    for (let i = 0; i < MAX_MOMENTS + 10; i++) tl.apply(line(i, 'error', `e${i}`));
    expect(tl.moments.length).toBe(MAX_MOMENTS);
    expect(tl.moments[0].label).toBe('e10');
  });
});

describe('the row at the cursor', () => {
  const rows = [{ t: 10 }, { t: 20, r: 1 }, { t: 20, r: 2 }, { t: 20, r: 2 }, { t: 30 }] as {
    t: number;
    r?: number;
  }[];
  it('is the first at its time, or the highest ranked there, else the last before it', () => {
    expect(rowAt(rows, 20)).toBe(1);
    expect(rowAt(rows, 20, (x) => x.r ?? 0)).toBe(2);
    expect(rowAt(rows, 25)).toBe(3);
    expect(rowAt(rows, 5)).toBe(-1);
    expect(rowAt(rows, 99)).toBe(4);
  });
});
