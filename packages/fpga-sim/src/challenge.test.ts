// Deobfuscation on hand-computed values, and the FPGA's check against the HAL's answer.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  deobfuscateChallenge,
  isCorrectResponse,
  watchdogResponse,
  watchdogResponses,
} from './challenge.js';

/** An independent reading of step 3: reverse each byte's bits by string, XOR the four bytes' parts. */
function byHand(o: number): number {
  const rev = (b: number) =>
    Number.parseInt(b.toString(2).padStart(8, '0').split('').reverse().join(''), 2);
  const bytes = [o >>> 24, (o >>> 16) & 0xff, (o >>> 8) & 0xff, o & 0xff];
  return rev(bytes[0]) ^ bytes[1] ^ bytes[2] ^ rev(bytes[3]);
}

describe('watchdog challenge', () => {
  it('deobfuscates hand-computed values', () => {
    expect(deobfuscateChallenge(0x00000000)).toBe(0x00);
    expect(deobfuscateChallenge(0x000000ff)).toBe(0xff); // low byte reversed: ff
    expect(deobfuscateChallenge(0x01000000)).toBe(0x80); // top byte 01 reversed: 80
    expect(deobfuscateChallenge(0x00010000)).toBe(0x01); // inner byte as is
    expect(deobfuscateChallenge(0x00000100)).toBe(0x01);
    // 12 34 56 78: rev(12)=48, 34, 56, rev(78)=1e -> 48 ^ 34 ^ 56 ^ 1e = 0x3e
    expect(deobfuscateChallenge(0x12345678)).toBe(0x48 ^ 0x34 ^ 0x56 ^ 0x1e);
  });

  it('agrees with an independent reading of the algorithm for any 32-bit value', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0xffffffff }), (o) => {
        expect(deobfuscateChallenge(o)).toBe(byHand(o));
      }),
      { numRuns: 10_000 },
    );
  });

  it('the table is a permutation of 0-255', () => {
    expect([...watchdogResponses].sort((a, b) => a - b)).toEqual(
      Array.from({ length: 256 }, (_, i) => i),
    );
    expect(watchdogResponses[79]).toBe(0); // the answer that made the 2019 fault possible
  });

  it('the FPGA accepts exactly the response the HAL computes, and rejects every other low-16-bit word', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 0xffffffff }),
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 0xffff }),
        (o, mask, other) => {
          const good = watchdogResponse(o, mask);
          expect(isCorrectResponse(o, good)).toBe(true);
          const answer = watchdogResponses[deobfuscateChallenge(o)];
          expect(isCorrectResponse(o, other)).toBe(((other & 0xff) ^ (other >> 8)) === answer);
        },
      ),
      { numRuns: 20_000 },
    );
  });

  it('every one of the 65,536 low words is accepted for exactly one answer', () => {
    const o = 0xdeadbeef;
    let accepted = 0;
    for (let w = 0; w <= 0xffff; w++) if (isCorrectResponse(o, w)) accepted++;
    expect(accepted).toBe(256); // one per mask byte
  });
});
