// A type in the spec's own notation ('Cluster (17)', 'uint (2) x 16 (32)'), for the CLI and tests.
import type { RegisterType } from './types.js';

const scalarNames: Record<string, string> = {
  'uint 8': 'U8',
  'uint 16': 'U16',
  'uint 32': 'U32',
  'int 32': 'I32',
  'int 64': 'I64',
};

export function typeText(type: RegisterType, scalarsAsWords = true): string {
  switch (type.kind) {
    case 'bool':
      return 'Boolean';
    case 'uint':
    case 'int':
      return (
        (scalarsAsWords && scalarNames[`${type.kind} ${type.bits}`]) ||
        `${type.kind} (${type.bits})`
      );
    case 'enum':
      return `EnumU16 ${type.values.join(', ')}`;
    case 'cluster':
      return `Cluster (${type.bits})`;
    case 'array':
      return `${typeText(type.element)} x ${type.count} (${type.bits})`;
  }
}
