// Source 'replay': a .dslog/.dsevents pair turned into the same events the live path produces
// (one sample per 20 ms entry, PDP and diagnostics, console lines from the records), so one set
// of dashboard views serves both.
import type { Dsevents, Dslog } from '@frc-sim/proto';
import { dslogFlag, PdType } from '@frc-sim/proto';
import type { EventBody, HubEvent } from '../wire/schema.js';

const NAME = 'replay';

/** Events of a log, numbered from 1 and stamped with the log's own times. */
export function logToEvents(log: Dslog, events: Dsevents | null = null): HubEvent[] {
  const out: HubEvent[] = [];
  const stamped: { t: number; body: EventBody }[] = [];
  for (let i = 0; i < log.count; i++) {
    const t = log.startUnixMs + (log.firstIndex + i) * 20; // computed, never accumulated
    const status = log.status[i];
    const comms = !Number.isNaN(log.battery[i]);
    const robotDisabled = dslogFlag(status, 'robotDisabled');
    const robotAuto = dslogFlag(status, 'robotAuto');
    const robotTeleop = dslogFlag(status, 'robotTeleop');
    const dsAuto = dslogFlag(status, 'dsAuto');
    stamped.push({
      t,
      body: {
        kind: 'sample',
        source: NAME,
        sequence: i & 0xffff,
        comms,
        robotCode: robotDisabled || robotAuto || robotTeleop,
        enabled: !dslogFlag(status, 'dsDisabled'),
        mode: robotAuto || dsAuto ? 'autonomous' : 'teleop',
        estop: false,
        brownout: dslogFlag(status, 'brownout'),
        codeInitializing: false,
        battery: comms ? log.battery[i] : 0,
        tripMs: comms ? log.tripMs[i] : null,
        lostPercent: log.lostPercent[i],
      },
    });
    if (log.pdType[i] === PdType.ctre || log.pdType[i] === PdType.rev) {
      const channels = log.pdType[i] === PdType.ctre ? 16 : 24;
      stamped.push({
        t,
        body: {
          kind: 'pdp',
          source: NAME,
          currents: log.currents.slice(0, channels).map((c) => c[i]),
        },
      });
    }
    if (i % 50 === 0)
      stamped.push({
        t,
        body: {
          kind: 'diagnostics',
          source: NAME,
          cpuPercent: log.cpuPercent[i],
          canUtilization: log.canPercent[i],
        },
      });
  }
  for (const record of events?.records ?? []) {
    for (const m of record.messages) {
      const level =
        m.kind === 'error'
          ? 'error'
          : m.kind === 'warning'
            ? 'warning'
            : m.kind === 'info'
              ? 'message'
              : 'stdout';
      stamped.push({
        t: record.unixMs,
        body: {
          kind: 'console',
          source: NAME,
          level,
          sequence: null,
          timestamp:
            m.displayTime !== undefined && !Number.isNaN(Number(m.displayTime))
              ? Number(m.displayTime)
              : null,
          message: m.message,
          ...(m.code !== undefined ? { code: m.code } : {}),
          ...(m.location !== undefined ? { location: m.location } : {}),
          ...(m.stack !== undefined ? { callStack: m.stack } : {}),
        },
      });
    }
  }
  // Stable by time: records interleave with entries.
  stamped.sort((a, b) => a.t - b.t);
  for (const [k, { t, body }] of stamped.entries()) out.push({ ...body, n: k + 1, t } as HubEvent);
  return out;
}
