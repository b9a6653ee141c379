// Every log under a folder, recursively (per event, per year, `DSLogs` under `Log Files`, copies
// from other laptops): a .dslog with the .dsevents of the same name is one log, a .dsevents alone
// is none (it has no entries), a .wpilog is one. Symlinked folders are not followed (a loop, or
// a USB stick's whole tree twice); a folder that cannot be read is skipped and said.
import { readdirSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import type { LogFile } from './read-log.js';

export interface Scan {
  logs: LogFile[];
  /** Folders that could not be read, with why. */
  skipped: string[];
}

export function scanFolder(root: string): Scan {
  const logs: LogFile[] = [];
  const skipped: string[] = [];
  const walk = (dir: string) => {
    let names: import('node:fs').Dirent[];
    try {
      names = readdirSync(dir, { withFileTypes: true });
    } catch (error) {
      skipped.push(`${dir}: ${(error as Error).message}`);
      return;
    }
    const files = new Set(names.filter((d) => d.isFile()).map((d) => d.name));
    for (const d of names) {
      const abs = join(dir, d.name);
      if (d.isDirectory()) walk(abs);
      else if (d.isFile() && (d.name.endsWith('.dslog') || d.name.endsWith('.wpilog'))) {
        const eventsName = d.name.endsWith('.dslog')
          ? d.name.replace(/\.dslog$/, '.dsevents')
          : null;
        const events = eventsName && files.has(eventsName) ? join(dir, eventsName) : null;
        try {
          const a = statSync(abs);
          const b = events ? statSync(events) : null;
          logs.push({
            path: relative(root, abs).split(sep).join('/'),
            file: abs,
            events,
            sizeBytes: a.size + (b?.size ?? 0),
            mtimeMs: Math.max(a.mtimeMs, b?.mtimeMs ?? 0),
          });
        } catch (error) {
          skipped.push(`${abs}: ${(error as Error).message}`);
        }
      }
    }
  };
  walk(root);
  logs.sort((a, b) => (a.path < b.path ? -1 : a.path > b.path ? 1 : 0));
  return { logs, skipped };
}
