// Rotated FIRST DS files joined into sessions by their clocks (issue 24): the same systemTime
// zero and one after the other in one folder is one session; another zero, another folder, a
// file placed by its file time, or one that overlaps, is not.
import { describe, expect, it } from 'vitest';
import { type SessionPart, wpilogSessions } from './wpilog-sessions.js';

const part = (name: string, over: Partial<SessionPart> = {}): SessionPart => ({
  name,
  folder: '',
  clock: 'systemTime',
  zeroUnixMs: 1_000_000,
  startUnixMs: 0,
  endUnixMs: 0,
  ...over,
});
const names = (sessions: SessionPart[][]) => sessions.map((s) => s.map((p) => p.name));

describe('wpilogSessions', () => {
  it('joins files of one DS clock that follow each other, in time order', () => {
    const a = part('a', { startUnixMs: 1_000_000, endUnixMs: 1_060_000 });
    const b = part('b', { startUnixMs: 1_060_000, endUnixMs: 1_120_000, zeroUnixMs: 1_000_400 });
    const c = part('c', { startUnixMs: 1_300_000, endUnixMs: 1_360_000 });
    expect(names(wpilogSessions([c, b, a]))).toEqual([['a', 'b', 'c']]);
  });

  it('keeps apart another clock, another folder, a file time, an overlap', () => {
    const a = part('a', { startUnixMs: 1_000_000, endUnixMs: 1_060_000 });
    const otherZero = part('z', {
      startUnixMs: 1_070_000,
      endUnixMs: 1_080_000,
      zeroUnixMs: 1_005_000,
    });
    const otherFolder = part('f', { folder: 'x/', startUnixMs: 1_070_000, endUnixMs: 1_080_000 });
    const given = part('g', { clock: 'given', startUnixMs: 1_090_000, endUnixMs: 1_095_000 });
    const overlap = part('o', { startUnixMs: 1_030_000, endUnixMs: 1_040_000 });
    const sessions = names(wpilogSessions([a, otherZero, otherFolder, given, overlap]));
    expect(sessions).toEqual([['a'], ['o'], ['z'], ['f'], ['g']]);
  });
});
