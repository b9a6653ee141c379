// The FPGA register file: every register of frcture 2.1, read and written by name or offset.
// The HAL side ('hal') writes controls, the simulated FPGA ('fpga') writes indicators.
import { pack, unpack } from './packing.js';
import { registerTable } from './register-table.js';
import type { RegisterDef, RegisterValue } from './types.js';

export type Side = 'hal' | 'fpga';

/** Writing a register from the wrong side, or naming one that does not exist. */
export class RegisterAccessError extends Error {
  override readonly name = 'RegisterAccessError';
}

type Listener = (value: bigint, register: RegisterDef) => void;

export class RegisterFile {
  readonly registers: readonly RegisterDef[] = registerTable;
  private readonly byName = new Map<string, RegisterDef>();
  private readonly byOffset = new Map<number, RegisterDef>();
  private readonly raw: bigint[];
  private readonly listeners = new Map<number, Listener[]>();

  constructor() {
    for (const r of this.registers) {
      this.byName.set(r.name, r);
      this.byOffset.set(r.offset, r);
    }
    this.raw = this.registers.map(() => 0n);
  }

  /** The definition of a register, by name ('PWM.Hdr0') or byte offset (0x180f2). */
  def(register: string | number): RegisterDef {
    const def =
      typeof register === 'number' ? this.byOffset.get(register) : this.byName.get(register);
    if (def === undefined) {
      const what =
        typeof register === 'number' ? `offset 0x${register.toString(16)}` : `'${register}'`;
      throw new RegisterAccessError(`no register at ${what}`);
    }
    return def;
  }

  /** The register's value, unpacked (clusters as objects, arrays as arrays). */
  read(register: string | number): RegisterValue {
    const def = this.def(register);
    return unpack(def.type, this.raw[def.index]);
  }

  /** The register's raw bits (right-aligned, declared width). */
  readRaw(register: string | number): bigint {
    return this.raw[this.def(register).index];
  }

  /** One 32-bit word of the raw value: word 0 is the least significant (what a U32 read gives). */
  readWord(register: string | number, word = 0): number {
    return Number((this.readRaw(register) >> BigInt(32 * word)) & 0xffffffffn);
  }

  write(register: string | number, value: RegisterValue, side: Side): void {
    const def = this.def(register);
    this.store(def, pack(def.type, value, def.name), side);
  }

  /** Writes raw bits; bits past the declared width are a RangeError. */
  writeRaw(register: string | number, raw: bigint | number, side: Side): void {
    const def = this.def(register);
    const bits = BigInt(raw);
    if (bits < 0n || bits >> BigInt(def.type.bits) !== 0n)
      throw new RangeError(`${def.name}: ${raw} is wider than ${def.type.bits} bits`);
    this.store(def, bits, side);
  }

  /** Calls fn after every write of a register (the FPGA side reacting to a command). */
  onWrite(register: string, fn: Listener): void {
    const def = this.def(register);
    const list = this.listeners.get(def.index) ?? [];
    list.push(fn);
    this.listeners.set(def.index, list);
  }

  private store(def: RegisterDef, bits: bigint, side: Side): void {
    const owner: Side = def.direction === 'control' ? 'hal' : 'fpga';
    if (side !== owner) {
      throw new RegisterAccessError(
        `${def.name} is ${def.direction === 'control' ? 'a control: only the HAL side writes it' : 'an indicator: only the FPGA side writes it'}`,
      );
    }
    this.raw[def.index] = bits;
    for (const fn of this.listeners.get(def.index) ?? []) fn(bits, def);
  }
}
