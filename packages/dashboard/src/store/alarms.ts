// Alarms that latch (issue 12): a fault shows in the header until someone acknowledges it, with
// how often it happened and when last, so a 0.2 s brownout is still there a minute later. Each
// kind fires on its rising edge; "robot code lost" only after code was seen (never-seen is not a
// loss) and only when it stays lost for CODE_LOST_MS: a real .dslog has single entries with an
// empty robot trace around mode changes (518 in one 4-minute log), which are not crashes.
// Thresholds are options; the defaults follow the NI DS's own (brownout at 6.8 V).
import type { HubEvent } from '@frc-sim/server/wire';

export type AlarmKind =
  | 'brownout'
  | 'code-lost'
  | 'comms-lost'
  | 'battery-low'
  | 'battery-critical'
  | 'estop'
  | 'can-bus-off'
  | 'can-tx-full'
  | 'can-utilization'
  | 'lost-packets'
  | 'ds-error'
  | 'ds-warning';

export interface Alarm {
  kind: AlarmKind;
  label: string;
  severity: 'red' | 'yellow';
  /** Times it fired since it was last acknowledged. */
  count: number;
  firstT: number;
  lastT: number;
}

export interface AlarmThresholds {
  /** Battery below this (volts, with comms) is yellow... */
  batteryLowVolts: number;
  /** ...and below this, red. */
  batteryCriticalVolts: number;
  canUtilizationPercent: number;
  lostPercent: number;
}

export const defaultThresholds: AlarmThresholds = {
  batteryLowVolts: 7.5,
  batteryCriticalVolts: 6.8,
  canUtilizationPercent: 90,
  lostPercent: 10,
};

/** Robot code must be gone this long (with comms) to count as lost. */
export const CODE_LOST_MS = 250;

const labels: Record<AlarmKind, [string, Alarm['severity']]> = {
  brownout: ['BROWNOUT', 'red'],
  'code-lost': ['robot code lost', 'red'],
  'comms-lost': ['comms lost', 'red'],
  'battery-low': ['battery low', 'yellow'],
  'battery-critical': ['battery critical', 'red'],
  estop: ['E-STOP', 'red'],
  'can-bus-off': ['CAN bus-off', 'red'],
  'can-tx-full': ['CAN TX full', 'yellow'],
  'can-utilization': ['CAN busy', 'yellow'],
  'lost-packets': ['packets lost', 'yellow'],
  'ds-error': ['errors', 'red'],
  'ds-warning': ['warnings', 'yellow'],
};

/** The latches, fed every event in order (live or replay). */
export class Alarms {
  private readonly latched = new Map<AlarmKind, Alarm>();
  /** What the last events said, for rising edges. */
  private was = {
    brownout: false,
    comms: false,
    code: false,
    codeSeen: false,
    /** When code went away (with comms), until it fires or comes back. */
    codeGoneAt: null as number | null,
    estop: false,
    low: false,
    critical: false,
    busOff: null as number | null,
    txFull: null as number | null,
    busy: false,
    lossy: false,
  };

  constructor(readonly thresholds: AlarmThresholds = defaultThresholds) {}

  /** The latched alarms, red first, then by last time (newest first). */
  list(): Alarm[] {
    return [...this.latched.values()].sort((a, b) =>
      a.severity === b.severity ? b.lastT - a.lastT : a.severity === 'red' ? -1 : 1,
    );
  }

  acknowledge(kind: AlarmKind): void {
    this.latched.delete(kind);
  }

  /** Applies one event; true when the latches changed. */
  apply(e: HubEvent): boolean {
    let changed = false;
    const fire = (kind: AlarmKind) => {
      const a = this.latched.get(kind);
      if (a) {
        a.count++;
        a.lastT = e.t;
      } else {
        const [label, severity] = labels[kind];
        this.latched.set(kind, { kind, label, severity, count: 1, firstT: e.t, lastT: e.t });
      }
      changed = true;
    };
    const w = this.was;
    const t = this.thresholds;
    if (e.kind === 'sample') {
      if (e.brownout && !w.brownout) fire('brownout');
      if (!e.comms && w.comms) fire('comms-lost');
      if (e.comms && !e.robotCode && w.codeSeen) {
        if (w.code) w.codeGoneAt = e.t;
        if (w.codeGoneAt !== null && e.t - w.codeGoneAt >= CODE_LOST_MS) {
          fire('code-lost');
          w.codeGoneAt = null;
        }
      } else if (e.robotCode) w.codeGoneAt = null;
      if (e.estop && !w.estop) fire('estop');
      const volts = e.comms ? e.battery : null;
      const low = volts !== null && volts > 0 && volts < t.batteryLowVolts;
      const critical = volts !== null && volts > 0 && volts < t.batteryCriticalVolts;
      if (critical && !w.critical) fire('battery-critical');
      else if (low && !w.low) fire('battery-low');
      const lossy = e.comms && (e.lostPercent ?? 0) >= t.lostPercent;
      if (lossy && !w.lossy) fire('lost-packets');
      w.brownout = e.brownout;
      w.comms = e.comms;
      if (e.comms) {
        w.code = e.robotCode;
        if (e.robotCode) w.codeSeen = true;
      }
      w.estop = e.estop;
      w.low = low;
      w.critical = critical;
      w.lossy = lossy;
    } else if (e.kind === 'diagnostics') {
      if (e.canBusOff !== undefined) {
        if (w.busOff !== null && e.canBusOff > w.busOff) fire('can-bus-off');
        w.busOff = e.canBusOff;
      }
      if (e.canTxFull !== undefined) {
        if (w.txFull !== null && e.canTxFull > w.txFull) fire('can-tx-full');
        w.txFull = e.canTxFull;
      }
      if (e.canUtilization !== undefined && e.canUtilization !== null) {
        const busy = e.canUtilization >= t.canUtilizationPercent;
        if (busy && !w.busy) fire('can-utilization');
        w.busy = busy;
      }
    } else if (e.kind === 'console') {
      if (e.level === 'error') fire('ds-error');
      else if (e.level === 'warning') fire('ds-warning');
    }
    return changed;
  }
}
