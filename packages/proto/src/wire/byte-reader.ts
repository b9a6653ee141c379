// Bounds-checked big-endian reads; every overrun is a DecodeError naming channel and offset.
import { DecodeError } from '../decode-error.js';
import { toHex } from './hex.js';
import { decodeText } from './text.js';

export class ByteReader {
  readonly bytes: Uint8Array;
  readonly channel: string;
  /** Absolute position in `bytes`. */
  offset: number;
  /** One past the last readable byte; the tag loop narrows it to the current tag. */
  end: number;
  /**
   * Set when a value cannot be re-encoded exactly from the value or from its JSON (text that is
   * not UTF-8, a float that is NaN, +-Infinity or -0); the tag loop then keeps the raw bytes.
   */
  lossy = false;
  /** Hex of bytes a decoder read as reserved (not a named field); the tag loop stores it. */
  reservedHex: string | undefined = undefined;
  private readonly view: DataView;
  private readonly base: number;

  constructor(bytes: Uint8Array, channel: string, start = 0, end = bytes.length) {
    this.bytes = bytes;
    this.channel = channel;
    this.offset = start;
    this.end = end;
    this.base = start;
    // A view over exactly this array's bytes: Node's pooled Buffers share one ArrayBuffer.
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }

  get remaining(): number {
    return this.end - this.offset;
  }

  /** Throws unless n more bytes can be read. */
  need(n: number): void {
    const left = this.end - this.offset;
    if (n > left) this.fail(`need ${n} bytes, ${left} left`);
  }

  /** Throws a DecodeError at the current offset (relative to the message start). */
  fail(reason: string, at = this.offset): never {
    throw new DecodeError(this.channel, at - this.base, reason);
  }

  /** Offset relative to the message start, for error messages. */
  get position(): number {
    return this.offset - this.base;
  }

  u8(): number {
    this.need(1);
    return this.bytes[this.offset++];
  }
  i8(): number {
    this.need(1);
    return this.view.getInt8(this.offset++);
  }
  u16(): number {
    this.need(2);
    const v = this.view.getUint16(this.offset);
    this.offset += 2;
    return v;
  }
  i16(): number {
    this.need(2);
    const v = this.view.getInt16(this.offset);
    this.offset += 2;
    return v;
  }
  u32(): number {
    this.need(4);
    const v = this.view.getUint32(this.offset);
    this.offset += 4;
    return v;
  }
  i32(): number {
    this.need(4);
    const v = this.view.getInt32(this.offset);
    this.offset += 4;
    return v;
  }
  f32(): number {
    this.need(4);
    const v = this.view.getFloat32(this.offset);
    // Values JSON cannot carry (NaN, +-Infinity, -0: JSON.stringify makes them null or 0), and
    // NaN bit patterns JS cannot keep, make the tag keep its raw bytes too, so re-encoding from
    // the value or from its JSON is exact. The value itself keeps the JS number.
    if (!Number.isFinite(v) || Object.is(v, -0)) this.lossy = true;
    this.offset += 4;
    return v;
  }
  /** u64 as a bigint (LabVIEW fractions). */
  u64(): bigint {
    this.need(8);
    const v = this.view.getBigUint64(this.offset);
    this.offset += 8;
    return v;
  }
  /** i64 as a number; throws past 2^53 rather than silently rounding. */
  i64(): number {
    this.need(8);
    const v = Number(this.view.getBigInt64(this.offset));
    if (!Number.isSafeInteger(v)) this.fail('i64 beyond 2^53');
    this.offset += 8;
    return v;
  }

  /** n bytes as a view (no copy). */
  bytesView(n: number): Uint8Array {
    this.need(n);
    const v = this.bytes.subarray(this.offset, this.offset + n);
    this.offset += n;
    return v;
  }
  /** n bytes as lowercase hex. */
  hex(n: number): string {
    this.need(n);
    const v = toHex(this.bytes, this.offset, this.offset + n);
    this.offset += n;
    return v;
  }
  /** Reads n bytes that carry no named field; kept by the tag loop as `reserved` unless zero. */
  reserved(n: number): void {
    this.need(n);
    for (let i = this.offset; i < this.offset + n; i++) {
      if (this.bytes[i] !== 0) {
        this.reservedHex = toHex(this.bytes, this.offset, this.offset + n);
        break;
      }
    }
    this.offset += n;
  }
  /** n bytes as text (UTF-8, never failing; see wire/text.ts). */
  text(n: number): string {
    this.need(n);
    const [s, lossy] = decodeText(this.bytes, this.offset, this.offset + n);
    if (lossy) this.lossy = true;
    this.offset += n;
    return s;
  }
  /** Text to the end of the readable range. */
  textRest(): string {
    return this.text(this.end - this.offset);
  }
  /** A string with a u8 length prefix. */
  text8(): string {
    return this.text(this.u8());
  }
  /** A string with a u16 length prefix. */
  text16(): string {
    return this.text(this.u16());
  }
  /** A boolean byte: 0 or 1, anything else is an error (so re-encoding is exact). */
  bool(): boolean {
    const at = this.offset;
    const v = this.u8();
    if (v > 1) this.fail(`boolean byte is ${v}`, at);
    return v === 1;
  }
}
