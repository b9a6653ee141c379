// Sink: the recorder writes every live session as .dslog + .dsevents with proto's writers, one
// whole entry per write, so a kill leaves a readable file (a torn last entry is what the readers
// already stop cleanly at). Like the DS, it writes an entry every 20 ms from the latest state
// (entries carry no time: entry i is start + i x 20 ms). A session starts at the first sample
// with comms and ends after 10 s without them.
import { appendFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  dslogStatusByte,
  encodeDseventsHeader,
  encodeDseventsRecord,
  encodeDslogEntry,
  encodeDslogHeader,
  unixMsToLabview,
} from '@frc-sim/proto';
import type { Hub } from '../hub/hub.js';
import type { HubEvent, Sample } from '../wire/schema.js';

const SESSION_GAP_MS = 10_000;
const ENTRY_MS = 20;
/** A sample older than this means no comms for the entry being written. */
const STALE_MS = 500;
const DAYS = ['Sun', 'Mon', 'Tue', 'Wed', 'Thu', 'Fri', 'Sat'];

/** The DS's own file name: `YYYY_MM_DD HH_MM_SS Ddd`, local time (fixture README). */
export function logFileName(ms: number): string {
  const d = new Date(ms);
  const p = (n: number) => String(n).padStart(2, '0');
  return `${d.getFullYear()}_${p(d.getMonth() + 1)}_${p(d.getDate())} ${p(d.getHours())}_${p(d.getMinutes())}_${p(d.getSeconds())} ${DAYS[d.getDay()]}`;
}

export class Recorder {
  /** Base paths (without extension) of the sessions written so far. */
  readonly sessions: string[] = [];
  private current: { base: string; startMs: number; written: number } | null = null;
  private lastCommsMs = 0;
  private latest: (Sample & { t: number }) | null = null;
  private timer: NodeJS.Timeout | null = null;
  private cpu = 0;
  private can = 0;
  private currents: number[] | null = null;
  private unsubscribe: (() => void) | null = null;

  constructor(private readonly dir: string) {}

  start(hub: Hub): void {
    mkdirSync(this.dir, { recursive: true });
    this.unsubscribe = hub.subscribe((e) => this.onEvent(e));
    this.timer = setInterval(() => this.writeDue(Date.now()), ENTRY_MS);
  }

  stop(): void {
    if (this.timer) clearInterval(this.timer);
    this.unsubscribe?.();
  }

  private onEvent(e: HubEvent): void {
    if (e.kind === 'diagnostics') {
      if (e.cpuPercent !== undefined) this.cpu = e.cpuPercent;
      if (e.canUtilization !== undefined) this.can = e.canUtilization;
    } else if (e.kind === 'pdp') {
      this.currents = e.currents.length === 16 ? e.currents : null;
    } else if (e.kind === 'sample') {
      this.latest = e;
      if (e.comms) {
        this.lastCommsMs = e.t;
        if (!this.current) this.open(e.t);
      }
    } else if (e.kind === 'console' && this.current) {
      const display = e.timestamp === null ? '' : e.timestamp.toFixed(3).padStart(6, '0');
      const message =
        e.level === 'error' || e.level === 'warning'
          ? {
              kind: e.level,
              displayTime: display,
              message: e.message,
              count: 1,
              flags: e.level === 'error' ? 1 : 0,
              code: e.code ?? 0,
              details: e.message,
              location: e.location ?? '',
              stack: e.callStack ?? '',
            }
          : { kind: 'message' as const, displayTime: display, message: e.message };
      appendFileSync(
        `${this.current.base}.dsevents`,
        encodeDseventsRecord({ time: unixMsToLabview(e.t), messages: [message] }),
      );
    }
  }

  private open(t: number): void {
    const base = join(this.dir, logFileName(t));
    const start = unixMsToLabview(t);
    writeFileSync(`${base}.dslog`, encodeDslogHeader(start));
    writeFileSync(`${base}.dsevents`, encodeDseventsHeader(start));
    this.current = { base, startMs: t, written: 0 };
    this.sessions.push(base);
  }

  /** Writes every entry due by now: after an event-loop stall, the missed ones (never skipped,
   * or later entries would shift in time). */
  private writeDue(now: number): void {
    const session = this.current;
    if (!session) return;
    if (now - this.lastCommsMs > SESSION_GAP_MS) {
      this.current = null;
      return;
    }
    const due = Math.floor((now - session.startMs) / ENTRY_MS) + 1 - session.written;
    for (let i = 0; i < due; i++) this.writeEntry(session.base, now);
    session.written += due;
  }

  private writeEntry(base: string, now: number): void {
    const fresh = this.latest && now - this.latest.t < STALE_MS ? this.latest : null;
    const s = fresh ?? {
      comms: false,
      robotCode: false,
      enabled: false,
      mode: 'teleop' as const,
      brownout: false,
      tripMs: 0,
      lostPercent: 100,
      battery: 0,
    };
    const robot = s.comms && s.robotCode;
    const status = dslogStatusByte({
      brownout: s.brownout,
      dsTeleop: s.enabled && s.mode === 'teleop',
      dsAuto: s.enabled && s.mode === 'autonomous',
      dsDisabled: !s.enabled,
      robotTeleop: robot && s.enabled && s.mode === 'teleop',
      robotAuto: robot && s.enabled && s.mode === 'autonomous',
      robotDisabled: robot && !s.enabled,
    });
    const currents = s.comms ? this.currents : null;
    appendFileSync(
      `${base}.dslog`,
      encodeDslogEntry({
        tripMs: Math.min(127.5, Math.round((s.tripMs ?? 0) * 2) / 2),
        lostRaw: Math.min(25, Math.round(s.lostPercent / 4)),
        battery: s.comms ? Math.round(s.battery * 256) / 256 : Number.NaN,
        cpuPercent: Math.min(127.5, Math.round(this.cpu * 2) / 2),
        status,
        canPercent: Math.min(127.5, Math.round(this.can * 2) / 2),
        wifiDb: 0,
        bandwidthMbps: 0,
        pd: currents
          ? {
              type: 'ctre',
              canId: 0,
              currents: currents.map((a) => Math.min(127.875, Math.round(a * 8) / 8)),
              resistance: 255,
              voltage: 12,
              temperature: 25,
            }
          : { type: 'none' },
      }),
    );
  }
}
