// The dashboard's data, outside React: a snapshot plus the event stream (live) or a log's events
// (replay) -> current state, typed-array series and a bounded console. Views read it once a frame.
import { type HubEvent, orNaN, type Snapshot } from '@frc-sim/server/wire';
import { type Alarm, type AlarmKind, Alarms } from './alarms.js';
import { Series } from './series.js';

export type Level = 'stdout' | 'warning' | 'error' | 'message';
export interface ConsoleEntry {
  n: number;
  t: number;
  level: Level;
  message: string;
  sequence: number | null;
  timestamp: number | null;
  code?: number;
  location?: string;
  callStack?: string;
}
type Latest<K extends HubEvent['kind']> = Extract<HubEvent, { kind: K }> | null;

export interface StoreState {
  /** Bumps on every change: views compare it to skip work. */
  version: number;
  connection: 'connecting' | 'open' | 'closed' | 'replay';
  sample: Latest<'sample'>;
  pdp: Latest<'pdp'>;
  /** 16 (CTRE PDP) or 24 (REV PDH), from the data; 0 before any PDP data. */
  channels: 0 | 16 | 24;
  cpuPercent: number | null;
  canUtilization: number | null;
  canBusOff: number | null;
  canTxFull: number | null;
  versions: Latest<'versions'>;
  usageReport: Latest<'usageReport'>;
  faults: Latest<'faults'>;
  match: Latest<'match'>;
  dsStatus: Latest<'dsStatus'>;
  field: Latest<'field'>;
  joysticks: Latest<'joysticks'>;
  descriptors: Latest<'descriptors'>;
  /** Mode changes, for the bands behind the charts: [time ms, 'disabled' | 'autonomous' | 'teleop' | 'test']. */
  modeBands: [number, string][];
  /** Times of brownout starts, for markers. */
  brownouts: number[];
  consoleCount: number;
  /** Latched alarms until acknowledged (store/alarms.ts). */
  alarms: Alarm[];
  /** A time (Unix ms) a view was asked to show, e.g. by clicking an alarm; null: none. */
  cursor: number | null;
}

export const CONSOLE_LINES = 100_000;
const HISTORY_SECONDS = 600;
/** Columns of the link/robot series. */
export const linkColumns = [
  'battery',
  'tripMs',
  'lostPercent',
  'cpuPercent',
  'canUtilization',
] as const;

export class Store {
  state: StoreState = Store.empty();
  readonly link: Series;
  readonly currents: Series;
  readonly console: ConsoleEntry[] = [];
  /** The Overview's window (seconds, and how far back it ends), for "export the visible range". */
  view = { seconds: 60, endOffsetSeconds: 0 };
  private readonly listeners = new Set<() => void>();
  private latches = new Alarms();

  constructor(historySeconds = HISTORY_SECONDS) {
    this.link = new Series(historySeconds * 50, linkColumns);
    this.currents = new Series(
      historySeconds * 50,
      Array.from({ length: 24 }, (_, i) => `ch${i}`),
    );
  }

  static empty(): StoreState {
    return {
      version: 0,
      connection: 'connecting',
      sample: null,
      pdp: null,
      channels: 0,
      cpuPercent: null,
      canUtilization: null,
      canBusOff: null,
      canTxFull: null,
      versions: null,
      usageReport: null,
      faults: null,
      match: null,
      dsStatus: null,
      field: null,
      joysticks: null,
      descriptors: null,
      modeBands: [],
      brownouts: [],
      consoleCount: 0,
      alarms: [],
      cursor: null,
    };
  }

  subscribe(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  getState = (): StoreState => this.state;

  /** The live connection's state; ignored while a log is open (replay owns the views then). */
  setConnection(connection: StoreState['connection']): void {
    if (this.replaying) return;
    this.update({ connection });
  }

  /** True once a log was opened: live messages no longer reach the views. */
  get replaying(): boolean {
    return this.state.connection === 'replay';
  }

  /** Starts over from a snapshot (a new connection, or a client that fell behind). */
  applySnapshot(s: Snapshot): void {
    this.reset(this.state.connection);
    const h = s.history;
    for (let i = 0; i < h.time.length; i++) {
      this.link.push(h.time[i], [
        orNaN(h.battery[i]),
        orNaN(h.tripMs[i]),
        orNaN(h.lostPercent[i]),
        Number.NaN,
        Number.NaN,
      ]);
      this.trackMode(h.time[i], h.enabled[i], h.mode[i]);
    }
    const latest = Object.values(s.latest).sort((a, b) => a.n - b.n);
    this.applyEvents([...latest.filter((e) => e.kind !== 'sample'), ...s.console], false);
    const sample = s.latest.sample;
    if (sample?.kind === 'sample') this.update({ sample });
    this.notify();
  }

  /** Applies events in order; `history` false skips adding samples to the series (a snapshot's latest). */
  applyEvents(events: readonly HubEvent[], history = true): void {
    let changes: Partial<StoreState> = {};
    for (const e of events) {
      if (this.latches.apply(e)) changes.alarms = this.latches.list();
      switch (e.kind) {
        case 'sample': {
          const cpu = this.state.cpuPercent ?? changes.cpuPercent ?? Number.NaN;
          const can = this.state.canUtilization ?? changes.canUtilization ?? Number.NaN;
          if (history)
            this.link.push(e.t, [
              e.comms ? orNaN(e.battery) : Number.NaN,
              orNaN(e.tripMs),
              orNaN(e.lostPercent),
              cpu ?? Number.NaN,
              can ?? Number.NaN,
            ]);
          if (e.brownout && !this.state.sample?.brownout) this.state.brownouts.push(e.t);
          this.trackMode(e.t, e.enabled, e.mode);
          changes.sample = e;
          this.state.sample = e;
          break;
        }
        case 'pdp': {
          if (history) this.currents.push(e.t, e.currents.map(orNaN));
          const channels = e.currents.length > 16 ? 24 : 16;
          changes = {
            ...changes,
            pdp: e,
            channels: Math.max(this.state.channels, channels) as 16 | 24,
          };
          this.state.channels = changes.channels as 16 | 24;
          break;
        }
        case 'diagnostics':
          if (e.cpuPercent !== undefined) changes.cpuPercent = this.state.cpuPercent = e.cpuPercent;
          if (e.canUtilization !== undefined)
            changes.canUtilization = this.state.canUtilization = e.canUtilization;
          if (e.canBusOff !== undefined) changes.canBusOff = e.canBusOff;
          if (e.canTxFull !== undefined) changes.canTxFull = e.canTxFull;
          break;
        case 'console':
          this.console.push({
            n: e.n,
            t: e.t,
            level: e.level,
            message: e.message,
            sequence: e.sequence,
            timestamp: e.timestamp,
            code: e.code,
            location: e.location,
            callStack: e.callStack,
          });
          if (this.console.length > CONSOLE_LINES)
            this.console.splice(0, this.console.length - CONSOLE_LINES);
          changes.consoleCount = this.console.length;
          break;
        case 'versions':
        case 'usageReport':
        case 'faults':
        case 'match':
        case 'dsStatus':
        case 'field':
        case 'joysticks':
        case 'descriptors':
          (changes as Record<string, unknown>)[e.kind] = e;
          break;
        case 'source':
          break;
      }
    }
    this.update(changes);
  }

  /** Takes an alarm off the header until it fires again. */
  acknowledgeAlarm(kind: AlarmKind): void {
    this.latches.acknowledge(kind);
    this.update({ alarms: this.latches.list() });
  }

  /** Asks the views to show this time (Unix ms): the Overview's window moves to it. */
  jumpTo(t: number): void {
    this.update({ cursor: t });
  }

  /** Replaces everything with a log's events (the same views serve a replay). */
  loadReplay(events: readonly HubEvent[]): void {
    this.reset('replay');
    this.applyEvents(events);
  }

  private reset(connection: StoreState['connection']): void {
    this.latches = new Alarms();
    this.link.clear();
    this.currents.clear();
    this.console.length = 0;
    this.state = { ...Store.empty(), connection, version: this.state.version + 1 };
  }

  private trackMode(t: number, enabled: boolean, mode: string): void {
    const label = enabled ? mode : 'disabled';
    const bands = this.state.modeBands;
    if (bands.length === 0 || bands[bands.length - 1][1] !== label) bands.push([t, label]);
  }

  private update(changes: Partial<StoreState>): void {
    this.state = { ...this.state, ...changes, version: this.state.version + 1 };
    this.notify();
  }

  private notify(): void {
    for (const fn of this.listeners) fn();
  }
}
