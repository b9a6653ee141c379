// Per-source counters for GET /api/metrics, and the failure kinds (one list, one key each),
// logged at most once a second per source and kind (STYLE "Errors").
import { LogLimiter } from '@frc-sim/proto/node';

export const failureKinds = [
  'decode-error',
  'port-in-use',
  'peer-gone',
  'client-dropped',
  'disk-error',
] as const;
export type FailureKind = (typeof failureKinds)[number];

export interface SourceCounters {
  packets: number;
  bytes: number;
  decodeErrors: number;
  drops: number;
  /** Packets a peer accepts though they bend the format (a zero-size tag, an empty joystick
   * slot): decoded and kept, counted here rather than as decode errors. */
  anomalies: number;
  clients: number;
  failures: Record<FailureKind, number>;
}

export class Metrics {
  readonly sources = new Map<string, SourceCounters>();
  /** What each peer limit turned away (by its flag name), for /api/metrics `limits`. */
  readonly limitDrops: Record<string, number> = {};
  private readonly limiter: LogLimiter;

  constructor(log?: (line: string) => void) {
    this.limiter = new LogLimiter(log);
  }

  source(name: string): SourceCounters {
    let c = this.sources.get(name);
    if (!c) {
      c = {
        packets: 0,
        bytes: 0,
        decodeErrors: 0,
        drops: 0,
        anomalies: 0,
        clients: 0,
        failures: Object.fromEntries(failureKinds.map((k) => [k, 0])) as Record<
          FailureKind,
          number
        >,
      };
      this.sources.set(name, c);
    }
    return c;
  }

  packet(source: string, bytes: number): void {
    const c = this.source(source);
    c.packets++;
    c.bytes += bytes;
  }

  /** Counts a failure and logs one line about it, at most once a second per source and kind. */
  failure(source: string, kind: FailureKind, detail: string): void {
    const c = this.source(source);
    c.failures[kind]++;
    if (kind === 'decode-error') c.decodeErrors++;
    if (kind === 'client-dropped') c.drops++;
    this.limiter.line(`${source} ${kind}`, `frc-dashboard: ${source}: ${kind}: ${detail}`);
  }

  /** Counts something a limit (by its flag) turned away, logged at most once a second. */
  dropped(source: string, limit: string, detail: string, count = 1): void {
    this.limitDrops[limit] = (this.limitDrops[limit] ?? 0) + count;
    this.limiter.line(`${source} ${limit}`, `frc-dashboard: ${source}: over --${limit}: ${detail}`);
  }

  toJSON(): Record<string, SourceCounters> {
    return Object.fromEntries(this.sources);
  }
}
