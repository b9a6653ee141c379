// A .wpilog a hostile writer made (issue 23): repeated Start records for one id cost one topic,
// not one each; a file's topics and its kept problems are bounded (the rest counted); the async
// reader gives exactly what the whole-file reader gives, in slices.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { concatBytes } from '../wire/bytes.js';
import { MAX_PROBLEMS_KEPT, ProblemList } from './problems.js';
import {
  readWpilog,
  readWpilogAsync,
  WPILOG_MAX_STARTS_PER_ENTRY,
  WPILOG_MAX_TOPICS,
  WpilogWriter,
} from './wpilog.js';
import { encodeWpilogControl, encodeWpilogHeader, encodeWpilogRecord } from './wpilog-records.js';

const start = (entry: number, name: string, type = 'double') =>
  encodeWpilogRecord(
    0,
    0,
    encodeWpilogControl({ control: 'start', entry, name, type, metadata: '' }),
  );

describe('.wpilog bounds', () => {
  it('100,000 Start records for one id: one topic while it has no values, and a bounded few after', () => {
    const same = start(7, '/a');
    const log = readWpilog(concatBytes([encodeWpilogHeader(), ...Array(100_000).fill(same)]));
    expect(log.topics).toHaveLength(1);
    expect(log.problemCount).toBe(99_999); // each restart is said, once counted
    expect(log.problems).toHaveLength(MAX_PROBLEMS_KEPT);
    // Restarts with a value between each: new topics, up to the per-entry bound.
    const value = encodeWpilogRecord(7, 1, new Uint8Array(8));
    const restarts = Array.from({ length: 1000 }, (_, i) => [start(7, `/a${i}`), value]).flat();
    const many = readWpilog(concatBytes([encodeWpilogHeader(), ...restarts]));
    expect(many.topics).toHaveLength(WPILOG_MAX_STARTS_PER_ENTRY);
    expect(many.topics.every((t) => t.count === 1)).toBe(true);
  });

  it('topics past the file bound are problems, not topics', () => {
    const starts = Array.from({ length: WPILOG_MAX_TOPICS + 10 }, (_, i) => start(i + 1, `/t${i}`));
    const log = readWpilog(concatBytes([encodeWpilogHeader(), ...starts]));
    expect(log.topics).toHaveLength(WPILOG_MAX_TOPICS);
    expect(log.problemCount).toBe(10);
    expect(log.problems[0].reason).toMatch(/more than 65536 topics/);
  });

  it('a problem list keeps the first ones and counts the rest', () => {
    const list = new ProblemList(3);
    for (let i = 0; i < 10; i++) list.add(i, `p${i}`);
    expect(list.kept.map((p) => p.reason)).toEqual(['p0', 'p1', 'p2']);
    expect([list.count, list.more]).toEqual([10, 7]);
  });

  it('the async reader gives what the whole-file reader gives, for any file, damage and slice', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.array(fc.tuple(fc.integer({ min: 0, max: 3 }), fc.double({ noNaN: true })), {
          maxLength: 500,
        }),
        fc.nat(),
        async (values, cut) => {
          const w = new WpilogWriter();
          const ids = [w.start('/a', 'double'), w.start('/b', 'double'), w.start('/c', 'int64')];
          values.forEach(([k, v], i) => {
            if (k < 2) w.append(ids[k], v, i);
            else w.appendPayload(ids[2], new Uint8Array(k === 2 ? 8 : 3), i); // 3 bytes: damage
          });
          const bytes = w.take();
          const cutBytes = bytes.subarray(0, Math.max(12, bytes.length - (cut % 40)));
          const whole = readWpilog(cutBytes);
          const sliced = await readWpilogAsync(cutBytes, MAX_PROBLEMS_KEPT, 1 + (cut % 997));
          expect(sliced.problems).toEqual(whole.problems);
          expect(sliced.records).toBe(whole.records);
          expect(sliced.topics.map((t) => [t.name, [...t.timestamps]])).toEqual(
            whole.topics.map((t) => [t.name, [...t.timestamps]]),
          );
        },
      ),
      { numRuns: 50 },
    );
  });
});
