// Cluster and array packing: first field in the most significant bits (see packing.ts).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { pack, unpack } from './packing.js';
import { RegisterFile } from './register-file.js';
import { registerTable } from './register-table.js';
import type { RegisterType, RegisterValue } from './types.js';

describe('register packing', () => {
  const regs = new RegisterFile();
  it('puts the first cluster field in the top bits: LEDs {Comm 1, Mode 2, RSL on} = 0x205', () => {
    regs.write('LEDs', { Comm: 1, Mode: 2, RSL: true }, 'hal');
    expect(regs.readRaw('LEDs')).toBe(0x205n);
    expect(regs.read(0x18010)).toEqual({ Comm: 1, Mode: 2, RSL: true });
  });

  it('puts array element 0 in the top bits and sign-extends int fields', () => {
    regs.write('DIO.FilterSelectHdr', [3, ...new Array(15).fill(0)], 'hal');
    expect(regs.readWord('DIO.FilterSelectHdr')).toBe(0xc0000000);
    regs.write(
      'AnalogTrigger0.SourceSelect',
      { Channel: 5, Averaged: true, Filter: false, FloatingRollover: true, RolloverLimit: -2 },
      'hal',
    );
    expect(regs.readRaw('AnalogTrigger0.SourceSelect')).toBe(
      (5n << 11n) | (1n << 10n) | (1n << 8n) | 0xfen,
    );
    expect(
      (regs.read('AnalogTrigger0.SourceSelect') as { RolloverLimit: number }).RolloverLimit,
    ).toBe(-2);
  });

  it('keeps 64- and 96-bit values exact as bigints', () => {
    const out = registerTable.find((r) => r.name === 'Accumulator0.Output')!;
    const raw = pack(out.type, { Value: -5n, Count: 7 }, 'Accumulator0.Output');
    expect(raw).toBe(((2n ** 64n - 5n) << 32n) | 7n);
    expect(unpack(out.type, raw)).toEqual({ Value: -5n, Count: 7 });
  });

  it('round-trips random values of every register type (property)', () => {
    const value = (t: RegisterType): fc.Arbitrary<RegisterValue> => {
      switch (t.kind) {
        case 'bool':
          return fc.boolean();
        case 'uint':
          return t.bits <= 32
            ? fc.integer({ min: 0, max: 2 ** t.bits - 1 })
            : fc.bigInt({ min: 0n, max: 2n ** BigInt(t.bits) - 1n });
        case 'int':
          return t.bits <= 32
            ? fc.integer({ min: -(2 ** (t.bits - 1)), max: 2 ** (t.bits - 1) - 1 })
            : fc.bigInt({ min: -(2n ** BigInt(t.bits - 1)), max: 2n ** BigInt(t.bits - 1) - 1n });
        case 'enum':
          return fc.constantFrom(...t.values);
        case 'cluster':
          return fc.record(Object.fromEntries(t.fields.map((f) => [f.name, value(f.type)])));
        case 'array':
          return fc.array(value(t.element), { minLength: t.count, maxLength: t.count });
      }
    };
    for (const r of registerTable) {
      fc.assert(
        fc.property(value(r.type), (v) => {
          expect(unpack(r.type, pack(r.type, v, r.name))).toEqual(v);
        }),
        { numRuns: 20 },
      );
    }
  });

  it('a value that does not fit is a RangeError naming the field', () => {
    expect(() => regs.write('LEDs', { Comm: 256, Mode: 0, RSL: false }, 'hal')).toThrow(
      /LEDs.Comm/,
    );
    expect(() => regs.write('LEDs', { Comm: 1, Mode: 0 }, 'hal')).toThrow(/LEDs.RSL: missing/);
    expect(() => regs.read('NoSuch.Register')).toThrow(/no register/);
  });
});
