// Protobuf payloads decoded with the schemas their publisher sends (NT4 and .wpilog both carry
// them as `/.schema/proto:<file>` of type `proto:FileDescriptorProto`), so a FIRST DS that adds or
// renumbers fields still decodes. Fields come out keyed by their name folded to lower case
// without underscores: the DS names them `ControlWord` while its docs say `control_word`, and
// both are `controlword` here. 64-bit integers are bigints. Runs in the browser too.
import {
  create,
  createFileRegistry,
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

export class ProtoSchemas {
  private readonly files = new Map<string, { file: FileDescriptorProto; bytes: number }>();
  private bytes = 0;
  private registry: FileRegistry | null = null;

  /** True when `name` (a topic) is a protobuf schema. */
  static isSchemaTopic(name: string, type: string): boolean {
    return name.startsWith(`${SCHEMA_PREFIX}${PROTO}`) && type === 'proto:FileDescriptorProto';
  }

  /** Adds a FileDescriptorProto; false when the bytes are not one (or its imports are missing). */
  add(bytes: Uint8Array): boolean {
    let file: FileDescriptorProto;
    try {
      file = fromBinary(FileDescriptorProtoSchema, bytes);
    } catch {
      return false;
    }
    const replaced = this.files.get(file.name)?.bytes ?? 0;
    const isNew = replaced === 0 && !this.files.has(file.name);
    if (
      (isNew && this.files.size >= MAX_SCHEMA_FILES) ||
      this.bytes - replaced + bytes.length > MAX_SCHEMA_BYTES
    )
      return false;
    this.files.set(file.name, { file, bytes: bytes.length });
    this.bytes += bytes.length - replaced;
    try {
      this.registry = createFileRegistry(
        create(FileDescriptorSetSchema, { file: [...this.files.values()].map((f) => f.file) }),
      );
      return true;
    } catch {
      return false; // an import not published yet: decoding waits for it
    }
  }

  /** Whether a value of this NT/log type can be decoded now. */
  knows(type: string): boolean {
    return this.message(type) !== undefined;
  }

  /** The fields of a `proto:<message>` value; undefined when its schema is unknown; null when bad. */
  decode(type: string, payload: Uint8Array): ProtoFields | null | undefined {
    const desc = this.message(type);
    if (!desc) return undefined;
    try {
      return plain(desc, fromBinary(desc, payload) as unknown as Record<string, unknown>);
    } catch {
      return null;
    }
  }

  private message(type: string): DescMessage | undefined {
    if (!type.startsWith(PROTO) || !this.registry) return undefined;
    return this.registry.getMessage(type.slice(PROTO.length));
  }
}

function plain(desc: DescMessage, message: Record<string, unknown>): ProtoFields {
  const out: ProtoFields = {};
  for (const field of desc.fields) {
    // A field in a oneof lives in the oneof's { case, value }.
    const oneof = field.oneof
      ? (message[field.oneof.localName] as { case?: string; value?: unknown })
      : null;
    if (oneof && oneof.case !== field.localName) continue;
    const v = oneof ? oneof.value : message[field.localName];
    const nested = field.message;
    if (nested && field.fieldKind === 'list')
      out[foldName(field.name)] = (v as Record<string, unknown>[]).map((m) => plain(nested, m));
    else if (nested && field.fieldKind === 'message')
      out[foldName(field.name)] =
        v === undefined ? null : plain(nested, v as Record<string, unknown>);
    else out[foldName(field.name)] = v;
  }
  return out;
}
