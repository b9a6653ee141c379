// Register table types (frcture 2.1): every register's name, offset, direction and type.

export type Direction = 'control' | 'indicator';

/** A register's (or field's) type with its width in bits, as the spec's Type/Size column. */
export type RegisterType =
  | { kind: 'bool'; bits: 1 }
  | { kind: 'uint'; bits: number }
  | { kind: 'int'; bits: number }
  | { kind: 'enum'; bits: 16; values: string[] }
  | { kind: 'cluster'; bits: number; fields: RegisterField[] }
  | { kind: 'array'; bits: number; count: number; element: RegisterType; elementName?: string };

export interface RegisterField {
  /** The spec's index, e.g. '6.2' or '204.0.0'. */
  index: string;
  name: string;
  type: RegisterType;
}

export interface RegisterDef {
  index: number;
  name: string;
  /** Byte offset in the FPGA's register space (the spec's hex Offset column). */
  offset: number;
  direction: Direction;
  type: RegisterType;
  /** Where the spec itself is inconsistent about this register; kept as the spec says. */
  note?: string;
}

/** A register's decoded value: booleans, numbers (bigint past 32 bits), enum names, objects, arrays. */
export type RegisterValue =
  | boolean
  | number
  | bigint
  | string
  | RegisterValue[]
  | { [field: string]: RegisterValue };
