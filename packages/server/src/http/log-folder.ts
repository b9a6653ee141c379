// The --logs folder, read safely for the API (docs/security.md): only the paths proto's walker
// listed (its subfolders too, bounded; never a path a request made up, nor a device name such as
// CON or NUL), only regular files (a FIFO or a device never hangs a request), symlinks followed
// only while they stay inside the folder (a drive root or `/` too), never the absolute path and
// never a file's bytes in an answer. Summaries are cached by name, size and mtime, so a
// listing reads each log once.
import { realpath, stat } from 'node:fs/promises';
import { basename, join } from 'node:path';
import {
  checkWpilogHead,
  isDecodeError,
  logHeadCheck,
  readDsevents,
  readDslog,
  readWpilogAsync,
  WPILOG_HEAD_BYTES,
} from '@frc-sim/proto';
import {
  CliError,
  eventsOf,
  isInside,
  type LogKind,
  logBase,
  logKindOf,
  readRegularFileAsync,
  walkLogFolder,
} from '@frc-sim/proto/node';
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
  // Windows refuses a file another program holds open for writing (the DS's current log).
  const code = (error as NodeJS.ErrnoException)?.code;
  if (code === 'EBUSY' || code === 'EPERM')
    return 'the Driver Station is writing it (the file is locked); it is listed again when it closes';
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

  /**
   * Log files in the folder and its subfolders (proto's walker: bounded, any case, no folder
   * symlinks followed), as paths relative to it with `/`.
   */
  async names(): Promise<string[]> {
    const walk = await walkLogFolder(this.dir).catch(() => {
      throw new CliError('the log folder cannot be read (was it moved or deleted?)');
    });
    return walk.files;
  }

  /** The path of a file the folder listed, if it (or its symlink's target) is inside the folder. */
  async resolve(name: string): Promise<string | null> {
    if (!(await this.names()).includes(name)) return null;
    this.real ??= await realpath(this.dir);
    const target = await realpath(join(this.dir, ...name.split('/'))).catch(() => null);
    if (target === null || !isInside(this.real, target)) return null;
    return target;
  }

  /**
   * The listed file of a log by its base (its path without the extension) and kind, whatever the
   * extension's case (`X.DSLOG`); null when the folder has none.
   */
  async find(base: string, kind: LogKind): Promise<string | null> {
    const names = await this.names();
    return names.find((n) => logKindOf(n) === kind && logBase(n) === base) ?? null;
  }

  /** A listed log's bytes, or null when the folder has no such file. */
  async read(name: string): Promise<Uint8Array | null> {
    const path = await this.resolve(name);
    if (path === null) return null;
    const kind = logKindOf(name);
    if (kind === 'wpilog')
      return readRegularFileAsync(path, name, this.maxBytes, {
        bytes: WPILOG_HEAD_BYTES,
        check: checkWpilogHead,
      });
    return readRegularFileAsync(
      path,
      name,
      this.maxBytes,
      logHeadCheck(kind === 'dslog' ? 'dslog' : 'dsevents'),
    );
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
    for (const name of names.filter((n) => logKindOf(n) === 'dslog' || logKindOf(n) === 'wpilog')) {
      // A .wpilog is listed by its whole path (it has no pair); a .dslog by its base.
      const base = logKindOf(name) === 'dslog' ? logBase(name) : name;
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
      if (logKindOf(name) === 'wpilog') {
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
      const pair = eventsOf(name, names);
      const events = pair ? await this.read(pair) : null;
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
