// A restarted server picks up where it stopped (issue 22): with --record, the newest recording in
// the folder, when it ended within the history kept, is read back into the hub before anything
// else runs: its samples into the history ring, every event through the story, so a page left
// open over the restart (or opened after it) loses nothing but the seconds the server was down.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { readDsevents, readDslog } from '@frc-sim/proto';
import type { Hub } from '../hub/hub.js';
import type { EventBody } from '../wire/schema.js';
import { replayEvents } from './replay.js';

/** The events read back say where they came from. */
const SOURCE = 'recording';

export interface PickedUp {
  /** The .dslog read back (its file name). */
  file: string;
  /** Events put into the hub; the span they cover, Unix ms. */
  events: number;
  from: number;
  to: number;
}

/**
 * Reads the newest `.dslog` in `folder` (and its `.dsevents`) into `hub` when it ended within
 * `historyMs` of `now`, only the part within the history. Null when there is none to pick up; a
 * file that cannot be read is said in `warn` and skipped (the server starts either way).
 */
export function pickUpLastRecording(
  hub: Hub,
  folder: string,
  options: { historyMs: number; maxBytes: number; now?: number; warn?: (line: string) => void },
): PickedUp | null {
  const now = options.now ?? Date.now();
  const warn = options.warn ?? ((line: string) => console.warn(line));
  let newest: { name: string; mtime: number; size: number } | null = null;
  try {
    for (const name of readdirSync(folder)) {
      if (!name.endsWith('.dslog')) continue;
      const st = statSync(join(folder, name));
      if (st.isFile() && (!newest || st.mtimeMs > newest.mtime))
        newest = { name, mtime: st.mtimeMs, size: st.size };
    }
  } catch {
    return null; // a folder that does not exist yet: the recorder makes it
  }
  if (!newest || now - newest.mtime > options.historyMs) return null;
  const path = join(folder, newest.name);
  if (newest.size > options.maxBytes) {
    warn(`frc-dashboard: the last recording ${newest.name} is over --max-log-bytes; not read back`);
    return null;
  }
  try {
    const log = readDslog(new Uint8Array(readFileSync(path)));
    const eventsPath = path.replace(/\.dslog$/, '.dsevents');
    let events = null;
    try {
      events = readDsevents(new Uint8Array(readFileSync(eventsPath)));
    } catch {
      events = null; // no .dsevents (or a damaged one): the samples alone
    }
    const end = log.startUnixMs + (log.firstIndex + log.count) * 20;
    if (now - end > options.historyMs) return null;
    const from = Math.max(log.startUnixMs, end - options.historyMs);
    let count = 0;
    for (const e of replayEvents(log, events)) {
      if (e.t < from) continue;
      const { n: _n, t, ...body } = e;
      hub.publish({ ...body, source: SOURCE } as EventBody, t);
      count++;
    }
    return count === 0 ? null : { file: newest.name, events: count, from, to: end };
  } catch (error) {
    warn(
      `frc-dashboard: the last recording ${newest.name} could not be read back (${(error as Error).message}); starting without it`,
    );
    return null;
  }
}
