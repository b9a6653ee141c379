// Opening a .dslog (+ .dsevents) in the browser: proto's readers, then the same events the live
// stream carries (the server's logToEvents), so the Overview, Power and Console views play it.
import { readDsevents, readDslog } from '@frc-sim/proto';
import { logToEvents } from '@frc-sim/server/replay';
import type { HubEvent } from '@frc-sim/server/wire';

export interface ImportedLog {
  name: string;
  start: string;
  entries: number;
  events: HubEvent[];
  problems: string[];
}

export function importLogFiles(files: readonly { name: string; bytes: Uint8Array }[]): ImportedLog {
  const dslog = files.find((f) => f.name.endsWith('.dslog'));
  if (!dslog) throw new Error('drop a .dslog file (and its .dsevents, if you have it)');
  const base = dslog.name.replace(/\.dslog$/, '');
  const dsevents =
    files.find((f) => f.name === `${base}.dsevents`) ??
    files.find((f) => f.name.endsWith('.dsevents'));
  const log = readDslog(dslog.bytes);
  const events = dsevents ? readDsevents(dsevents.bytes) : null;
  const problems = [...log.problems, ...(events?.problems ?? [])].map(
    (p) => `byte ${p.offset}: ${p.reason}`,
  );
  return {
    name: base,
    start: log.startIso,
    entries: log.count,
    events: logToEvents(log, events),
    problems,
  };
}

/** The visible range of the link series as CSV (time, battery, trip, lost, CPU, CAN). */
export function toCsv(columns: readonly ArrayLike<number>[], names: readonly string[]): string {
  const lines = [['time', ...names].join(',')];
  const [time, ...rest] = columns;
  for (let i = 0; i < time.length; i++) {
    lines.push(
      [
        new Date(time[i] * 1000).toISOString(),
        ...rest.map((c) => (Number.isNaN(c[i]) ? '' : String(c[i]))),
      ].join(','),
    );
  }
  return lines.join('\n');
}
