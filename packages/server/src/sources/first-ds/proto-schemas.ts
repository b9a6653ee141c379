// Protobuf payloads decoded with the schemas their publisher sends (NT4 and .wpilog both carry
// them as `/.schema/proto:<file>` of type `proto:FileDescriptorProto`), so a FIRST DS that adds or
// renumbers fields still decodes. Fields come out keyed by their name folded to lower case
// without underscores: the DS names them `ControlWord` while its docs say `control_word`, and
// both are `controlword` here. 64-bit integers are bigints. Runs in the browser too.
import {
  create,
  createFileRegistry,
  type DescField,
  type DescMessage,
  type FileRegistry,
  fromBinary,
} from '@bufbuild/protobuf';
import {
  type FileDescriptorProto,
  FileDescriptorProtoSchema,
  FileDescriptorSetSchema,
} from '@bufbuild/protobuf/wkt';

export const SCHEMA_PREFIX = '/.schema/';
const PROTO = 'proto:';

/** A decoded message: folded field names -> scalars, bigints, bytes, lists and messages. */
export type ProtoFields = { [field: string]: unknown };

export const foldName = (name: string): string => name.replaceAll('_', '').toLowerCase();

/** Schema files kept, and their bytes: a peer cannot make the registry grow without bound. */
export const MAX_SCHEMA_FILES = 64;
export const MAX_SCHEMA_BYTES = 4 << 20;
/**
 * What decoding one value of a message may cost: its fields with every nested message's fields
 * counted where they nest (fields x depth), at most this many, nested at most MAX_SCHEMA_DEPTH
 * deep, never recursive. The FIRST DS's largest message has a few dozen; a peer's 5,000-field
 * schema would cost milliseconds per empty value, at a rate the peer chooses.
 */
export const MAX_SCHEMA_COST = 512;
export const MAX_SCHEMA_DEPTH = 16;

/** The message a field holds (singular, list or map value), if any. */
const nestedOf = (field: DescField): DescMessage | undefined =>
  field.fieldKind === 'message' || field.fieldKind === 'list' || field.fieldKind === 'map'
    ? (field.message ?? undefined)
    : undefined;

/** A message's cost (fields, nested ones counted where they nest); Infinity past the bounds. */
function costOf(desc: DescMessage, max: number, depth = 0, path = new Set<string>()): number {
  if (depth > MAX_SCHEMA_DEPTH || path.has(desc.typeName)) return Number.POSITIVE_INFINITY;
  path.add(desc.typeName);
  let cost = desc.fields.length;
  for (const field of desc.fields) {
    if (cost > max) break;
    const nested = nestedOf(field);
    if (nested) cost += costOf(nested, max, depth + 1, path);
  }
  path.delete(desc.typeName);
  return cost;
}

/** Same bytes: a republished schema is recognised without being parsed again. */
function sameBytes(a: Uint8Array, b: Uint8Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

export interface SchemaLimits {
  maxFiles: number;
  maxBytes: number;
  maxCost: number;
}

export const defaultSchemaLimits: SchemaLimits = {
  maxFiles: MAX_SCHEMA_FILES,
  maxBytes: MAX_SCHEMA_BYTES,
  maxCost: MAX_SCHEMA_COST,
};

export class ProtoSchemas {
  private readonly limits: SchemaLimits;
  private readonly files = new Map<string, { file: FileDescriptorProto; bytes: Uint8Array }>();
  private bytes = 0;
  /** Built from `files` when a value needs it, once per change (never per publication). */
  private registry: FileRegistry | null = null;
  private stale = false;
  /** Message type -> its descriptor, or why it is refused; cleared with the registry. */
  private readonly messages = new Map<string, DescMessage | string>();

  constructor(limits: Partial<SchemaLimits> = {}) {
    this.limits = { ...defaultSchemaLimits, ...limits };
  }

  /** True when `name` (a topic) is a protobuf schema. */
  static isSchemaTopic(name: string, type: string): boolean {
    return name.startsWith(`${SCHEMA_PREFIX}${PROTO}`) && type === 'proto:FileDescriptorProto';
  }

  /**
   * Adds a FileDescriptorProto; false when the bytes are not one or past the bounds. The same
   * bytes again cost a comparison; new bytes are compiled when a value next needs them.
   */
  add(bytes: Uint8Array): boolean {
    if (this.has(bytes)) return true;
    let file: FileDescriptorProto;
    try {
      file = fromBinary(FileDescriptorProtoSchema, bytes);
    } catch {
      return false;
    }
    const old = this.files.get(file.name);
    const replaced = old?.bytes.length ?? 0;
    if (
      (!old && this.files.size >= this.limits.maxFiles) ||
      this.bytes - replaced + bytes.length > this.limits.maxBytes
    )
      return false;
    this.files.set(file.name, { file, bytes: bytes.slice() });
    this.bytes += bytes.length - replaced;
    this.stale = true;
    return true;
  }

  /** Whether these exact bytes are a schema already kept. */
  has(bytes: Uint8Array): boolean {
    for (const f of this.files.values()) if (sameBytes(f.bytes, bytes)) return true;
    return false;
  }

  /** Whether a value of this NT/log type can be decoded now. */
  knows(type: string): boolean {
    return typeof this.message(type) === 'object';
  }

  /** Why values of this type are not decoded (no schema yet, or a schema past the bounds). */
  whyNot(type: string): string | null {
    const m = this.message(type);
    return typeof m === 'string' ? m : m === undefined ? `no schema for ${type} yet` : null;
  }

  /** The fields of a `proto:<message>` value; undefined when its schema is unknown (or refused);
   * null when the payload is not one. */
  decode(type: string, payload: Uint8Array): ProtoFields | null | undefined {
    const desc = this.message(type);
    if (typeof desc !== 'object') return undefined;
    try {
      return plain(desc, fromBinary(desc, payload) as unknown as Record<string, unknown>);
    } catch {
      return null;
    }
  }

  private message(type: string): DescMessage | string | undefined {
    if (!type.startsWith(PROTO)) return undefined;
    if (this.stale) this.compile();
    const cached = this.messages.get(type);
    if (cached !== undefined || !this.registry) return cached;
    const desc = this.registry.getMessage(type.slice(PROTO.length));
    if (!desc) return undefined; // not published (yet): asked again next time
    const max = this.limits.maxCost;
    const cost = costOf(desc, max);
    const result =
      cost <= max
        ? desc
        : `${type} is refused: its schema costs ${Number.isFinite(cost) ? `over ${max}` : 'unbounded'} fields per value (at most ${max}, nested ${MAX_SCHEMA_DEPTH} deep, never recursive)`;
    this.messages.set(type, result);
    return result;
  }

  private compile(): void {
    this.stale = false;
    this.messages.clear();
    try {
      this.registry = createFileRegistry(
        create(FileDescriptorSetSchema, { file: [...this.files.values()].map((f) => f.file) }),
      );
    } catch {
      // An import not published yet: the last registry that compiled serves until it comes.
    }
  }
}

/** Folded field names per message, computed once (not per field per value). */
const foldedNames = new WeakMap<DescMessage, string[]>();
const folded = (desc: DescMessage): string[] => {
  let names = foldedNames.get(desc);
  if (!names) {
    names = desc.fields.map((f) => foldName(f.name));
    foldedNames.set(desc, names);
  }
  return names;
};

function plain(desc: DescMessage, message: Record<string, unknown>): ProtoFields {
  const out: ProtoFields = {};
  const names = folded(desc);
  for (let k = 0; k < desc.fields.length; k++) {
    const field = desc.fields[k];
    // A field in a oneof lives in the oneof's { case, value }.
    const oneof = field.oneof
      ? (message[field.oneof.localName] as { case?: string; value?: unknown })
      : null;
    if (oneof && oneof.case !== field.localName) continue;
    const v = oneof ? oneof.value : message[field.localName];
    const nested = field.message;
    if (nested && field.fieldKind === 'list')
      out[names[k]] = (v as Record<string, unknown>[]).map((m) => plain(nested, m));
    else if (nested && field.fieldKind === 'message')
      out[names[k]] = v === undefined ? null : plain(nested, v as Record<string, unknown>);
    else out[names[k]] = v;
  }
  return out;
}
