// The --logs folder, read safely for the API (docs/security.md): only names that readdir returned
// (no paths, no device names such as CON or NUL), only regular files (a FIFO or a device never
// hangs a request), symlinks followed only while they stay inside the folder, never the absolute
// path and never a file's bytes in an answer. Summaries are cached by name, size and mtime, so a
// listing reads each log once.
import { readdir, realpath, stat } from 'node:fs/promises';
import { basename, join, sep } from 'node:path';
import {
  checkWpilogHead,
  isDecodeError,
  logHeadCheck,
  readDsevents,
  readDslog,
  readWpilogAsync,
  WPILOG_HEAD_BYTES,
} from '@frc-sim/proto';
import { CliError, readRegularFileAsync } from '@frc-sim/proto/node';
import { wpilogSummary } from '../sources/replay.js';

/**
 * The largest log of any kind a request may make the server read (--max-log-bytes; a 2-hour
 * .dslog is ~16 MB, and the FIRST DS rotates its .wpilog files): the one limit, enforced here.
 */
export const MAX_LOG_BYTES = 64 << 20;

export interface LogSummary {
  name: string;
  /** 'wpilog' for a FIRST DS log; absent for a .dslog pair. */
  kind?: 'wpilog';
  start?: string;
  seconds?: number;
  robot?: boolean;
  match?: unknown;
  problems?: number;
  error?: string;
}

/** An error as an API may show it: our own words, or where a log stops being readable. */
export function publicError(error: unknown): string {
  if (error instanceof CliError) return error.message;
  if (isDecodeError(error)) return `not a log this reader can read (at byte ${error.offset})`;
  return 'cannot read this file';
}

export class LogFolder {
  private real: string | null = null;
  private readonly summaries = new Map<string, { key: string; summary: LogSummary }>();

  constructor(
    readonly dir: string,
    readonly maxBytes = MAX_LOG_BYTES,
  ) {}

  /** The folder's own name, for answers (never its absolute path). */
  get label(): string {
    return basename(this.dir);
  }

  /** Log file names in the folder, as readdir gives them. */
  async names(): Promise<string[]> {
    const entries = await readdir(this.dir).catch(() => {
      throw new CliError('the log folder cannot be read (was it moved or deleted?)');
    });
    return entries.filter((n) => /\.(dslog|dsevents|wpilog)$/.test(n)).sort();
  }

  /** The path of a file the folder listed, if it (or its symlink's target) is inside the folder. */
  async resolve(name: string): Promise<string | null> {
    if (!(await this.names()).includes(name)) return null;
    this.real ??= await realpath(this.dir);
    const target = await realpath(join(this.dir, name)).catch(() => null);
    if (target === null || !target.startsWith(this.real + sep)) return null;
    return target;
  }

  /** A listed log's bytes, or null when the folder has no such file. */
  async read(name: string): Promise<Uint8Array | null> {
    const path = await this.resolve(name);
    if (path === null) return null;
    if (name.endsWith('.wpilog'))
      return readRegularFileAsync(path, name, this.maxBytes, {
        bytes: WPILOG_HEAD_BYTES,
        check: checkWpilogHead,
      });
    const kind = name.endsWith('.dslog') ? 'dslog' : 'dsevents';
    return readRegularFileAsync(path, name, this.maxBytes, logHeadCheck(kind));
  }

  /**
   * A log in a subfolder, by the relative path the season index found it under (forward
   * slashes; the caller checks the index holds it): inside the folder or nothing, a regular file
   * of its kind within the size limit. Null when there is no such file.
   */
  async readNested(path: string): Promise<{ bytes: Uint8Array; mtimeMs: number } | null> {
    const parts = path.split('/');
    if (parts.some((p) => p === '' || p === '.' || p === '..' || p.includes('\\'))) return null;
    if (!/\.(dslog|dsevents|wpilog)$/.test(path)) return null;
    this.real ??= await realpath(this.dir);
    const target = await realpath(join(this.dir, ...parts)).catch(() => null);
    if (target === null || !target.startsWith(this.real + sep)) return null;
    const name = parts[parts.length - 1];
    const check = name.endsWith('.wpilog')
      ? { bytes: WPILOG_HEAD_BYTES, check: checkWpilogHead }
      : logHeadCheck(name.endsWith('.dslog') ? 'dslog' : 'dsevents');
    const info = await stat(target);
    return {
      bytes: await readRegularFileAsync(target, name, this.maxBytes, check),
      mtimeMs: info.mtimeMs,
    };
  }

  /** A listed log's bytes and modification time (a .wpilog without systemTime is placed by it). */
  async readWithTime(name: string): Promise<{ bytes: Uint8Array; mtimeMs: number } | null> {
    const path = await this.resolve(name);
    if (path === null) return null;
    const info = await stat(path);
    const bytes = await this.read(name);
    return bytes ? { bytes, mtimeMs: info.mtimeMs } : null;
  }

  /** One line per .dslog (start, duration, match from its .dsevents, robot) and per .wpilog. */
  async list(): Promise<LogSummary[]> {
    const names = await this.names();
    const out: LogSummary[] = [];
    for (const name of names.filter((n) => /\.(dslog|wpilog)$/.test(n))) {
      // A .wpilog is listed by its whole name (it has no pair); a .dslog by its base.
      const base = name.endsWith('.dslog') ? basename(name, '.dslog') : name;
      const path = await this.resolve(name);
      if (path === null) {
        out.push({ name: base, error: 'outside the log folder (a symlink), not served' });
        continue;
      }
      const info = await stat(path).catch(() => null);
      const key = `${info?.size}:${info?.mtimeMs}`;
      const cached = this.summaries.get(name);
      if (cached?.key === key) {
        out.push(cached.summary);
        continue;
      }
      const summary = await this.summarize(name, base, names);
      this.summaries.set(name, { key, summary });
      out.push(summary);
    }
    return out;
  }

  private async summarize(name: string, base: string, names: string[]): Promise<LogSummary> {
    try {
      if (name.endsWith('.wpilog')) {
        const file = await this.readWithTime(name);
        const log = await readWpilogAsync(file?.bytes as Uint8Array);
        const s = wpilogSummary(log, file?.mtimeMs ?? 0);
        return {
          name: base,
          kind: 'wpilog',
          start: s.start,
          seconds: s.seconds,
          robot: s.robot,
          match: s.match,
          problems: log.problemCount,
        };
      }
      const log = readDslog((await this.read(name)) as Uint8Array);
      const events = names.includes(`${base}.dsevents`)
        ? await this.read(`${base}.dsevents`)
        : null;
      return {
        name: base,
        start: log.startIso,
        seconds: +(log.count * 0.02).toFixed(2),
        robot: log.battery.some((v) => !Number.isNaN(v)),
        match: events ? (readDsevents(events).match ?? null) : null,
        problems: log.problems.length,
      };
    } catch (error) {
      return { name: base, error: publicError(error) };
    }
  }
}
