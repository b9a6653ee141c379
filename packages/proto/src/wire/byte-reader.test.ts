// The bounded reader: reads stay inside the view, even over a shared ArrayBuffer.
import { describe, expect, it } from 'vitest';
import { DecodeError } from '../decode-error.js';
import { ByteReader } from './byte-reader.js';
import { ByteWriter } from './byte-writer.js';

describe('ByteReader', () => {
  it('reads a view at a non-zero byteOffset without touching its neighbours', () => {
    const host = Uint8Array.of(0xaa, 0xbb, 0x01, 0x02, 0xcc);
    const r = new ByteReader(host.subarray(2, 4), 'test');
    expect(r.u16()).toBe(0x0102);
    expect(() => r.u8()).toThrow(DecodeError);
  });

  it('names the channel and the offset relative to the message', () => {
    const r = new ByteReader(Uint8Array.of(1, 2, 3), 'rio-to-ds');
    r.u16();
    try {
      r.u32();
      expect.unreachable();
    } catch (e) {
      expect(e).toMatchObject({
        name: 'DecodeError',
        channel: 'rio-to-ds',
        offset: 2,
        reason: 'need 4 bytes, 1 left',
      });
    }
  });

  it('writes and reads every width big-endian', () => {
    const w = new ByteWriter(1);
    w.u8(0xfe);
    w.i8(-2);
    w.u16(0xbeef);
    w.i16(-300);
    w.u32(0xdeadbeef);
    w.i32(-5);
    w.f32(1.5);
    w.text8('é');
    const r = new ByteReader(w.finish(), 't');
    expect([r.u8(), r.i8(), r.u16(), r.i16(), r.u32(), r.i32(), r.f32(), r.text8()]).toEqual([
      0xfe,
      -2,
      0xbeef,
      -300,
      0xdeadbeef,
      -5,
      1.5,
      'é',
    ]);
    expect(r.remaining).toBe(0);
  });

  it('refuses out-of-range values with a RangeError naming the field', () => {
    const w = new ByteWriter();
    expect(() => w.u8(256, 'rxErrors')).toThrow(/rxErrors: 256 is not a u8/);
    expect(() => w.u16(1.5, 'sequence')).toThrow(RangeError);
    expect(() => w.text8('x'.repeat(300), 'name')).toThrow(/name/);
  });
});
