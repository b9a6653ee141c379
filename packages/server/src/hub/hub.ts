// The hub: the current state, a bounded history and every event numbered. Sources publish into
// it; sinks subscribe. It knows no socket and no file.
import { type EventBody, type HubEvent, orNaN, type Snapshot } from '../wire/schema.js';
import { Metrics } from './metrics.js';
import { NumberRing, ObjectRing } from './ring.js';

export interface HubOptions {
  /** Sample history kept, seconds at 50 Hz (default 10 minutes). */
  historySeconds?: number;
  /** Console lines kept (default 100,000). */
  consoleLines?: number;
  /** History a new client gets in its snapshot, seconds (default 60). */
  snapshotSeconds?: number;
  /** Console lines a new client gets (default 2,000). */
  snapshotConsoleLines?: number;
  metrics?: Metrics;
}

const modes = ['teleop', 'test', 'autonomous'] as const;

export class Hub {
  readonly metrics: Metrics;
  private n = 0;
  private readonly latest: Record<string, HubEvent> = {};
  private readonly subscribers = new Set<(e: HubEvent) => void>();
  private readonly consoleRing: ObjectRing<HubEvent>;
  private readonly history: {
    time: NumberRing;
    battery: NumberRing;
    tripMs: NumberRing;
    lostPercent: NumberRing;
    enabled: NumberRing;
    mode: NumberRing;
  };
  private readonly snapshotSamples: number;
  private readonly snapshotConsole: number;

  constructor(options: HubOptions = {}) {
    this.metrics = options.metrics ?? new Metrics();
    const capacity = Math.max(1, Math.round((options.historySeconds ?? 600) * 50));
    const ring = () => new NumberRing(capacity);
    this.history = {
      time: ring(),
      battery: ring(),
      tripMs: ring(),
      lostPercent: ring(),
      enabled: ring(),
      mode: ring(),
    };
    this.consoleRing = new ObjectRing(options.consoleLines ?? 100_000);
    this.snapshotSamples = Math.round((options.snapshotSeconds ?? 60) * 50);
    this.snapshotConsole = options.snapshotConsoleLines ?? 2000;
  }

  /** Numbers and stamps an event, keeps what the state needs, and hands it to every subscriber. */
  publish(body: EventBody, t = Date.now()): HubEvent {
    const event = { ...body, n: ++this.n, t } as HubEvent;
    if (event.kind === 'console') {
      this.consoleRing.push(event);
    } else {
      this.latest[event.kind] = event;
    }
    if (event.kind === 'sample') {
      const h = this.history;
      h.time.push(t);
      h.battery.push(orNaN(event.battery));
      h.tripMs.push(orNaN(event.tripMs));
      h.lostPercent.push(orNaN(event.lostPercent));
      h.enabled.push(event.enabled ? 1 : 0);
      h.mode.push(modes.indexOf(event.mode));
    }
    for (const fn of this.subscribers) fn(event);
    return event;
  }

  subscribe(fn: (e: HubEvent) => void): () => void {
    this.subscribers.add(fn);
    return () => this.subscribers.delete(fn);
  }

  get lastEventNumber(): number {
    return this.n;
  }

  /** What a new client needs before the stream: latest of each kind, recent history, console tail. */
  snapshot(): Snapshot {
    const h = this.history;
    const k = this.snapshotSamples;
    return {
      type: 'snapshot',
      n: this.n,
      latest: { ...this.latest },
      history: {
        time: h.time.tail(k),
        battery: h.battery.tail(k),
        tripMs: h.tripMs.tail(k).map((v) => (Number.isNaN(v) ? null : v)),
        lostPercent: h.lostPercent.tail(k),
        enabled: h.enabled.tail(k).map((v) => v === 1),
        mode: h.mode.tail(k).map((v) => modes[v] ?? 'teleop'),
      },
      console: this.consoleRing.tail(this.snapshotConsole),
    };
  }

  /** Samples kept in history (for tests and metrics). */
  get historyLength(): number {
    return this.history.time.length;
  }
}
