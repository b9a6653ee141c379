// Growable big-endian writer; an out-of-range value is a RangeError naming the field.
import { fromHex } from './hex.js';
import { encodeTextInto } from './text.js';

function checkInt(value: number, min: number, max: number, field: string, kind: string): void {
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new RangeError(`${field}: ${value} is not a ${kind}`);
  }
}

export class ByteWriter {
  length = 0;
  private buf: Uint8Array;
  private view: DataView;

  constructor(capacity = 256) {
    this.buf = new Uint8Array(capacity);
    this.view = new DataView(this.buf.buffer);
  }

  private ensure(n: number): void {
    if (this.length + n <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.length + n) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.length));
    this.buf = next;
    this.view = new DataView(next.buffer);
  }

  /** A copy of the bytes written so far. */
  finish(): Uint8Array {
    return this.buf.slice(0, this.length);
  }
  reset(): void {
    this.length = 0;
  }

  u8(v: number, field = 'u8'): void {
    checkInt(v, 0, 0xff, field, 'u8');
    this.ensure(1);
    this.buf[this.length++] = v;
  }
  i8(v: number, field = 'i8'): void {
    checkInt(v, -0x80, 0x7f, field, 'i8');
    this.ensure(1);
    this.view.setInt8(this.length++, v);
  }
  u16(v: number, field = 'u16'): void {
    checkInt(v, 0, 0xffff, field, 'u16');
    this.ensure(2);
    this.view.setUint16(this.length, v);
    this.length += 2;
  }
  i16(v: number, field = 'i16'): void {
    checkInt(v, -0x8000, 0x7fff, field, 'i16');
    this.ensure(2);
    this.view.setInt16(this.length, v);
    this.length += 2;
  }
  u32(v: number, field = 'u32'): void {
    checkInt(v, 0, 0xffffffff, field, 'u32');
    this.ensure(4);
    this.view.setUint32(this.length, v);
    this.length += 4;
  }
  i32(v: number, field = 'i32'): void {
    checkInt(v, -0x80000000, 0x7fffffff, field, 'i32');
    this.ensure(4);
    this.view.setInt32(this.length, v);
    this.length += 4;
  }
  f32(v: number, field = 'f32'): void {
    if (typeof v !== 'number') throw new RangeError(`${field}: ${v} is not a number`);
    this.ensure(4);
    this.view.setFloat32(this.length, v);
    this.length += 4;
  }
  u64(v: bigint, field = 'u64'): void {
    if (typeof v !== 'bigint' || v < 0n || v > 0xffffffffffffffffn) {
      throw new RangeError(`${field}: ${v} is not a u64`);
    }
    this.ensure(8);
    this.view.setBigUint64(this.length, v);
    this.length += 8;
  }
  i64(v: number, field = 'i64'): void {
    checkInt(v, Number.MIN_SAFE_INTEGER, Number.MAX_SAFE_INTEGER, field, 'i64');
    this.ensure(8);
    this.view.setBigInt64(this.length, BigInt(v));
    this.length += 8;
  }
  bool(v: boolean, field = 'bool'): void {
    if (typeof v !== 'boolean') throw new RangeError(`${field}: ${v} is not a boolean`);
    this.u8(v ? 1 : 0);
  }

  bytes(data: Uint8Array): void {
    this.ensure(data.length);
    this.buf.set(data, this.length);
    this.length += data.length;
  }
  hex(data: string, field = 'hex'): void {
    let bytes: Uint8Array;
    try {
      bytes = fromHex(data);
    } catch {
      throw new RangeError(`${field}: not a hex string`);
    }
    this.bytes(bytes);
  }
  /** n reserved bytes: the decoded `reserved` hex if present, else zeros. */
  reserved(hex: string | undefined, n: number): void {
    if (hex === undefined) {
      this.ensure(n);
      this.buf.fill(0, this.length, this.length + n);
      this.length += n;
      return;
    }
    if (hex.length !== n * 2) throw new RangeError(`reserved: expected ${n} bytes`);
    this.hex(hex, 'reserved');
  }
  /** UTF-8 text; returns the byte count. */
  text(v: string, field = 'text'): number {
    if (typeof v !== 'string') throw new RangeError(`${field}: not a string`);
    this.ensure(v.length * 3);
    const n = encodeTextInto(v, this.buf, this.length);
    this.length += n;
    return n;
  }
  /** Text with a u8 length prefix. */
  text8(v: string, field = 'text'): void {
    const at = this.length;
    this.u8(0);
    const n = this.text(v, field);
    if (n > 0xff) throw new RangeError(`${field}: ${n} bytes do not fit a u8 length`);
    this.buf[at] = n;
  }
  /** Text with a u16 length prefix. */
  text16(v: string, field = 'text'): void {
    const at = this.length;
    this.u16(0);
    const n = this.text(v, field);
    if (n > 0xffff) throw new RangeError(`${field}: ${n} bytes do not fit a u16 length`);
    this.view.setUint16(at, n);
  }
  /** Overwrites a byte already written (tag sizes). */
  patchU8(at: number, v: number, field: string): void {
    checkInt(v, 0, 0xff, field, 'u8');
    this.buf[at] = v;
  }
  patchU16(at: number, v: number, field: string): void {
    checkInt(v, 0, 0xffff, field, 'u16');
    this.view.setUint16(at, v);
  }
  patchU32(at: number, v: number, field: string): void {
    checkInt(v, 0, 0xffffffff, field, 'u32');
    this.view.setUint32(at, v);
  }
}

/** Runs encode with a reusable writer (or a fresh one if called re-entrantly) and copies out. */
const shared = new ByteWriter(1024);
let sharedBusy = false;
export function withWriter(encode: (w: ByteWriter) => void): Uint8Array {
  if (sharedBusy) {
    const w = new ByteWriter();
    encode(w);
    return w.finish();
  }
  sharedBusy = true;
  try {
    shared.reset();
    encode(shared);
    return shared.finish();
  } finally {
    sharedBusy = false;
  }
}
