// Register values <-> raw bits. Bit order: a cluster's (or array's) first field takes the most
// significant bits of the register's declared width, the last field the least; the whole value is
// right-aligned in its 32-bit word(s). This is LabVIEW's flatten order (first element first,
// big-endian), which the NI FPGA interface keeps for packed clusters, and it makes the spec's
// listing order read left to right as the bits do.
import type { RegisterType, RegisterValue } from './types.js';

const mask = (bits: number): bigint => (1n << BigInt(bits)) - 1n;

export function unpack(type: RegisterType, raw: bigint): RegisterValue {
  switch (type.kind) {
    case 'bool':
      return raw !== 0n;
    case 'uint':
      return type.bits <= 32 ? Number(raw) : raw;
    case 'int': {
      const signed = BigInt.asIntN(type.bits, raw);
      return type.bits <= 32 ? Number(signed) : signed;
    }
    case 'enum':
      return type.values[Number(raw)] ?? Number(raw);
    case 'cluster': {
      const out: { [field: string]: RegisterValue } = {};
      let shift = type.bits;
      for (const f of type.fields) {
        shift -= f.type.bits;
        out[f.name] = unpack(f.type, (raw >> BigInt(shift)) & mask(f.type.bits));
      }
      return out;
    }
    case 'array': {
      const out: RegisterValue[] = [];
      let shift = type.bits;
      for (let i = 0; i < type.count; i++) {
        shift -= type.element.bits;
        out.push(unpack(type.element, (raw >> BigInt(shift)) & mask(type.element.bits)));
      }
      return out;
    }
  }
}

/** Raw bits of a value; a value that does not fit is a RangeError naming its path. */
export function pack(type: RegisterType, value: RegisterValue, path: string): bigint {
  switch (type.kind) {
    case 'bool':
      if (typeof value !== 'boolean')
        throw new RangeError(`${path}: ${String(value)} is not a boolean`);
      return value ? 1n : 0n;
    case 'uint':
    case 'int': {
      if (typeof value !== 'number' && typeof value !== 'bigint')
        throw new RangeError(`${path}: ${String(value)} is not a number`);
      if (typeof value === 'number' && !Number.isInteger(value))
        throw new RangeError(`${path}: ${value} is not an integer`);
      const v = BigInt(value);
      const [min, max] =
        type.kind === 'uint'
          ? [0n, mask(type.bits)]
          : [-(1n << BigInt(type.bits - 1)), mask(type.bits - 1)];
      if (v < min || v > max)
        throw new RangeError(`${path}: ${value} does not fit ${type.kind} (${type.bits})`);
      return v & mask(type.bits);
    }
    case 'enum': {
      const n = typeof value === 'string' ? type.values.indexOf(value) : Number(value);
      if (!Number.isInteger(n) || n < 0 || n > 0xffff)
        throw new RangeError(`${path}: '${String(value)}' is not one of ${type.values.join(', ')}`);
      return BigInt(n);
    }
    case 'cluster': {
      if (typeof value !== 'object' || value === null || Array.isArray(value))
        throw new RangeError(`${path}: expected an object`);
      const fields = value as { [field: string]: RegisterValue };
      let raw = 0n;
      for (const f of type.fields) {
        if (!(f.name in fields)) throw new RangeError(`${path}.${f.name}: missing`);
        raw = (raw << BigInt(f.type.bits)) | pack(f.type, fields[f.name], `${path}.${f.name}`);
      }
      return raw;
    }
    case 'array': {
      if (!Array.isArray(value) || value.length !== type.count)
        throw new RangeError(`${path}: expected ${type.count} elements`);
      let raw = 0n;
      value.forEach((v, i) => {
        raw = (raw << BigInt(type.element.bits)) | pack(type.element, v, `${path}[${i}]`);
      });
      return raw;
    }
  }
}
