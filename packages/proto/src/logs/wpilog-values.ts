// .wpilog value types: one table, type string -> { decode, encode } (allwpilib
// wpiutil/doc/datalog.adoc "Data Types"; little endian; array lengths come from the payload size,
// except string[]). Any other type string (raw, `proto:...`, `struct:...`, `json`, `msgpack`) is
// kept as its bytes.
import { decodeText } from '../wire/text.js';

/** A decoded value; int64 is a bigint (exact), raw and typed-raw types are bytes. */
export type WpilogValue =
  | boolean
  | bigint
  | number
  | string
  | Uint8Array
  | boolean[]
  | bigint[]
  | number[]
  | string[];

interface ValueCodec {
  /** null when the payload cannot be this type (wrong size); the caller counts it as damage. */
  decode(payload: Uint8Array): WpilogValue | null;
  encode(value: WpilogValue): Uint8Array;
}

const view = (b: Uint8Array) => new DataView(b.buffer, b.byteOffset, b.byteLength);
const utf8 = new TextEncoder();
const text = (b: Uint8Array) => decodeText(b, 0, b.length)[0];

/** A fixed-size element read and written with DataView: the scalar and its array share it. */
function fixed<T extends number | bigint | boolean>(
  size: number,
  read: (v: DataView, at: number) => T,
  write: (v: DataView, at: number, x: T) => void,
): [ValueCodec, ValueCodec] {
  const scalar: ValueCodec = {
    decode: (p) => (p.length === size ? read(view(p), 0) : null),
    encode: (x) => {
      const out = new Uint8Array(size);
      write(view(out), 0, x as T);
      return out;
    },
  };
  const array: ValueCodec = {
    decode: (p) => {
      if (p.length % size !== 0) return null;
      const v = view(p);
      const out: T[] = new Array(p.length / size);
      for (let i = 0; i < out.length; i++) out[i] = read(v, i * size);
      return out as WpilogValue;
    },
    encode: (xs) => {
      const list = xs as T[];
      const out = new Uint8Array(list.length * size);
      const v = view(out);
      for (let i = 0; i < list.length; i++) write(v, i * size, list[i]);
      return out;
    },
  };
  return [scalar, array];
}

const [booleanCodec, booleanArrayCodec] = fixed<boolean>(
  1,
  (v, at) => v.getUint8(at) !== 0,
  (v, at, x) => v.setUint8(at, x ? 1 : 0),
);
const [int64Codec, int64ArrayCodec] = fixed<bigint>(
  8,
  (v, at) => v.getBigInt64(at, true),
  (v, at, x) => v.setBigInt64(at, BigInt.asIntN(64, x), true),
);
const [floatCodec, floatArrayCodec] = fixed<number>(
  4,
  (v, at) => v.getFloat32(at, true),
  (v, at, x) => v.setFloat32(at, x, true),
);
const [doubleCodec, doubleArrayCodec] = fixed<number>(
  8,
  (v, at) => v.getFloat64(at, true),
  (v, at, x) => v.setFloat64(at, x, true),
);

const stringCodec: ValueCodec = {
  decode: (p) => text(p),
  encode: (x) => utf8.encode(x as string),
};

/** u32 count, then u32 length + UTF-8 per string; a count the payload cannot hold is damage. */
const stringArrayCodec: ValueCodec = {
  decode: (p) => {
    if (p.length < 4) return null;
    const v = view(p);
    const count = v.getUint32(0, true);
    if (count > (p.length - 4) / 4) return null;
    const out: string[] = [];
    let at = 4;
    for (let i = 0; i < count; i++) {
      if (at + 4 > p.length) return null;
      const len = v.getUint32(at, true);
      at += 4;
      if (len > p.length - at) return null;
      out.push(text(p.subarray(at, at + len)));
      at += len;
    }
    return at === p.length ? out : null;
  },
  encode: (xs) => {
    const parts = (xs as string[]).map((s) => utf8.encode(s));
    const out = new Uint8Array(4 + parts.reduce((n, p) => n + 4 + p.length, 0));
    const v = view(out);
    v.setUint32(0, parts.length, true);
    let at = 4;
    for (const p of parts) {
      v.setUint32(at, p.length, true);
      out.set(p, at + 4);
      at += 4 + p.length;
    }
    return out;
  },
};

const rawCodec: ValueCodec = {
  decode: (p) => p.slice(),
  encode: (x) => x as Uint8Array,
};

/** The standard types of the spec; `json` is UTF-8 text as NT logs it. */
export const wpilogValueTypes: Record<string, ValueCodec> = {
  boolean: booleanCodec,
  int64: int64Codec,
  float: floatCodec,
  double: doubleCodec,
  string: stringCodec,
  json: stringCodec,
  'boolean[]': booleanArrayCodec,
  'int64[]': int64ArrayCodec,
  'float[]': floatArrayCodec,
  'double[]': doubleArrayCodec,
  'string[]': stringArrayCodec,
};

/** The codec of a type string: a standard one, else bytes (`raw`, `proto:X`, `struct:X`, ...). */
export function wpilogValueCodec(type: string): ValueCodec {
  return wpilogValueTypes[type] ?? rawCodec;
}

/** The value of a payload, or null when it has the wrong size for its type. */
export function decodeWpilogValue(type: string, payload: Uint8Array): WpilogValue | null {
  return wpilogValueCodec(type).decode(payload);
}

/** The payload bytes of a value of this type. */
export function encodeWpilogValue(type: string, value: WpilogValue): Uint8Array {
  return wpilogValueCodec(type).encode(value);
}
