// A table-driven flag parser for the CLIs: each flag once, with its env var, default and help line.
// Node only: exported as @frc-sim/proto/node, never from the browser-safe entry.

export interface FlagSpec {
  /** Long name without dashes: 'udp-port'. */
  name: string;
  env?: string;
  kind: 'string' | 'integer' | 'duration' | 'boolean';
  default?: string | number | boolean;
  help: string;
  /** Allowed values for a string flag. */
  choices?: readonly string[];
}

export type FlagValues = Record<string, string | number | boolean | undefined>;

export class FlagError extends Error {}

/** Milliseconds of '5s', '250ms', '2m' or a bare number of seconds. */
export function parseDuration(text: string, flag: string): number {
  const m = /^(\d+(?:\.\d+)?)(ms|s|m)?$/.exec(text);
  if (!m) throw new FlagError(`--${flag}: '${text}' is not a duration like 30s or 250ms`);
  return Number(m[1]) * (m[2] === 'ms' ? 1 : m[2] === 'm' ? 60_000 : 1000);
}

function convert(spec: FlagSpec, raw: string): string | number | boolean {
  if (spec.kind === 'boolean') return raw !== 'false' && raw !== '0';
  if (spec.kind === 'integer') {
    const n = Number(raw);
    if (!Number.isInteger(n) || n < 0)
      throw new FlagError(`--${spec.name}: '${raw}' is not a whole number`);
    return n;
  }
  if (spec.kind === 'duration') return parseDuration(raw, spec.name);
  if (spec.choices && !spec.choices.includes(raw))
    throw new FlagError(`--${spec.name}: '${raw}' is not one of ${spec.choices.join(', ')}`);
  return raw;
}

/**
 * Gives every flag an env var (DESIGN: every port is a flag and an env var): `PREFIX_FLAG_NAME`,
 * e.g. withEnv('FRC_SIM', ...) makes --udp-port read FRC_SIM_UDP_PORT. An explicit env wins.
 */
export function withEnv(prefix: string, specs: readonly FlagSpec[]): FlagSpec[] {
  return specs.map((s) => ({
    ...s,
    env: s.env ?? `${prefix}_${s.name.toUpperCase().replace(/-/g, '_')}`,
  }));
}

/** Flags from argv, then env, then defaults. Unknown flags are a FlagError. */
export function parseFlags(
  specs: readonly FlagSpec[],
  argv: readonly string[],
  env: NodeJS.ProcessEnv = process.env,
): FlagValues & { help: boolean } {
  const out: FlagValues & { help: boolean } = { help: false };
  for (const spec of specs) {
    const fromEnv = spec.env ? env[spec.env] : undefined;
    out[spec.name] = fromEnv !== undefined ? convert(spec, fromEnv) : spec.default;
  }
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--help' || arg === '-h') {
      out.help = true;
      continue;
    }
    if (!arg.startsWith('--')) throw new FlagError(`unexpected argument '${arg}'`);
    const [name, inline] = arg.slice(2).split('=', 2);
    const spec = specs.find((s) => s.name === name);
    if (!spec) throw new FlagError(`unknown flag --${name}`);
    if (spec.kind === 'boolean' && inline === undefined) {
      out[name] = true;
      continue;
    }
    const raw = inline ?? argv[++i];
    if (raw === undefined) throw new FlagError(`--${name} needs a value`);
    out[name] = convert(spec, raw);
  }
  return out;
}

/** Help lines for the flags table. */
export function flagHelp(specs: readonly FlagSpec[]): string {
  return specs
    .map((s) => {
      const arg =
        s.kind === 'boolean'
          ? ''
          : ` <${s.kind === 'duration' ? 'time' : s.choices ? s.choices.join('|') : s.kind === 'integer' ? 'n' : 'value'}>`;
      const extra = [
        s.default !== undefined && s.kind !== 'boolean' ? `default ${s.default}` : '',
        s.env ? `env ${s.env}` : '',
      ]
        .filter(Boolean)
        .join(', ');
      return `  --${s.name}${arg}`.padEnd(34) + s.help + (extra ? ` (${extra})` : '');
    })
    .join('\n');
}
