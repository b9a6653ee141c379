// Parses the register table of frcture 2.1 (generated from roboRIO_FPGA_2019_19.0.2.lvbitx) into
// data. Used by scripts/generate-registers.ts to write register-table.ts, and by its test to check
// the committed table against the spec. Pure: text in, definitions out.
import type { RegisterDef, RegisterField, RegisterType } from './types.js';

const TOP = /^(\d+) (\S+) ([0-9a-f]+) (Control|Indicator) (.+)$/;
const FIELD = /^(\d+(?:\.\d+)*) ((?:> )+)(\S+) (.+)$/;
const SCALARS: Record<string, RegisterType> = {
  Boolean: { kind: 'bool', bits: 1 },
  U8: { kind: 'uint', bits: 8 },
  U16: { kind: 'uint', bits: 16 },
  U32: { kind: 'uint', bits: 32 },
  I32: { kind: 'int', bits: 32 },
  I64: { kind: 'int', bits: 64 },
};

/** The spec's Type/Size text as a type; a cluster's fields are filled in by the lines after it. */
export function parseType(text: string): RegisterType {
  const enumMatch = /^EnumU16 (.+)$/.exec(text);
  if (enumMatch) return { kind: 'enum', bits: 16, values: enumMatch[1].split(', ') };
  const m =
    /^(Boolean|U8|U16|U32|I32|I64|uint \((\d+)\)|int \((\d+)\)|Cluster \((\d+)\))(?: x (\d+) \((\d+)\))?$/.exec(
      text,
    );
  if (!m) throw new Error(`unknown register type '${text}'`);
  let base: RegisterType;
  if (m[2] !== undefined) base = { kind: 'uint', bits: Number(m[2]) };
  else if (m[3] !== undefined) base = { kind: 'int', bits: Number(m[3]) };
  else if (m[4] !== undefined) base = { kind: 'cluster', bits: Number(m[4]), fields: [] };
  else base = { ...SCALARS[m[1]] } as RegisterType;
  if (m[5] === undefined) return base;
  return { kind: 'array', bits: Number(m[6]), count: Number(m[5]), element: base };
}

/** Width in bits a type's parts add up to (for checking the spec's declared widths). */
export function partsWidth(type: RegisterType): number {
  if (type.kind === 'cluster') return type.fields.reduce((n, f) => n + f.type.bits, 0);
  if (type.kind === 'array') return type.count * type.element.bits;
  return type.bits;
}

/** Lines of the table: from its heading to section 2.2, without page furniture. */
function tableLines(spec: string): string[] {
  const start = spec.indexOf('Register Offset Dir Type/Size Comments');
  const end = spec.indexOf('2.2 Watchdog');
  if (start < 0 || end < 0) throw new Error('register table not found in the spec text');
  return spec
    .slice(start, end)
    .split('\n')
    .map((l) => l.trim())
    .filter(
      (l) =>
        l !== '' &&
        l !== 'Continued on next page' &&
        l !== 'Register Offset Dir Type/Size Comments',
    );
}

/** Known inconsistencies of the spec's table, noted on the registers they touch. */
const SPEC_NOTES: Record<string, string> = {
  'AnalogTrigger6.UpperLimit':
    'frcture lists AnalogTrigger6.UpperLimit/LowerLimit (45, 46) between AnalogTrigger5.SourceSelect and AnalogTrigger6.SourceSelect, and AnalogTrigger5 limits (48, 49) after them: the 5/6 limits look swapped; names kept as the spec gives them',
  'AnalogTrigger6.LowerLimit': 'see AnalogTrigger6.UpperLimit: listed out of order in frcture',
  'AnalogTrigger5.UpperLimit': 'see AnalogTrigger6.UpperLimit: listed out of order in frcture',
  'AnalogTrigger5.LowerLimit': 'see AnalogTrigger6.UpperLimit: listed out of order in frcture',
};

export function parseRegisterTable(spec: string): RegisterDef[] {
  const registers: RegisterDef[] = [];
  // Open clusters by depth: depth 0 is the register itself.
  let stack: RegisterType[] = [];
  for (const line of tableLines(spec)) {
    const top = TOP.exec(line);
    if (top) {
      const type = parseType(top[5]);
      const def: RegisterDef = {
        index: Number(top[1]),
        name: top[2],
        offset: Number.parseInt(top[3], 16),
        direction: top[4] === 'Control' ? 'control' : 'indicator',
        type,
      };
      registers.push(def);
      stack = [type];
      continue;
    }
    const field = FIELD.exec(line);
    if (!field) throw new Error(`cannot read register table line '${line}'`);
    const depth = field[2].length / 2;
    const parent = stack[depth - 1];
    if (parent === undefined) throw new Error(`field without a parent: '${line}'`);
    const type = parseType(field[4]);
    if (
      parent.kind === 'array' &&
      parent.element.kind === 'cluster' &&
      parent.elementName === undefined
    ) {
      // `28 > AnalogTrigger.Output Cluster (4)`: the element of an array of clusters.
      parent.elementName = field[3];
      parent.element = type;
    } else if (parent.kind === 'cluster') {
      parent.fields.push({ index: field[1], name: field[3], type } satisfies RegisterField);
    } else {
      throw new Error(`field of a ${parent.kind}: '${line}'`);
    }
    stack = [...stack.slice(0, depth), type];
  }
  for (const r of registers) {
    const notes: string[] = [];
    if (SPEC_NOTES[r.name]) notes.push(SPEC_NOTES[r.name]);
    for (const problem of widthProblems(r.type, r.name)) notes.push(problem);
    if (notes.length > 0) r.note = notes.join('; ');
  }
  return registers;
}

/** Declared widths that do not add up, anywhere inside a type. */
export function widthProblems(type: RegisterType, path: string): string[] {
  const out: string[] = [];
  if (type.kind === 'cluster' || type.kind === 'array') {
    const sum = partsWidth(type);
    if (sum !== type.bits)
      out.push(`${path}: declared ${type.bits} bits, its parts add up to ${sum}`);
  }
  if (type.kind === 'cluster')
    for (const f of type.fields) out.push(...widthProblems(f.type, `${path}.${f.name}`));
  if (type.kind === 'array') out.push(...widthProblems(type.element, `${path}[]`));
  return out;
}
