// frc-season index: the folder's logs into the database, incrementally (a file whose size and
// modification time are unchanged is not read again; one that grew or changed is; a deleted one
// leaves the tables; one that had a problem is tried again), read on worker threads (one per
// core), written in batches.
import { existsSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import type { SeasonDb } from './database.js';
import { type LogFile, MAX_LOG_BYTES, type ReadLog, readLog } from './read-log.js';
import { scanFolder } from './scan.js';

export interface IndexProgress {
  filesDone: number;
  filesTotal: number;
  bytesDone: number;
  bytesTotal: number;
  elapsedMs: number;
}

export interface IndexResult {
  new: number;
  changed: number;
  unchanged: number;
  /** Read this run with a problem (a row each, tried again next run). */
  damaged: number;
  deleted: number;
  seconds: number;
  /** Folders or files the scan could not read, with why. */
  skipped: string[];
}

export interface IndexOptions {
  /** Worker threads (default: one per core; 0 reads on this thread). */
  workers?: number;
  /** Logs written per transaction. */
  batch?: number;
  /** The largest file read (default MAX_LOG_BYTES); larger ones are a row with their problem. */
  maxBytes?: number;
  /** A worker's heap cap, MiB (default: Node's): a file that needs more is a row, not a crash. */
  workerHeapMb?: number;
  onProgress?: (p: IndexProgress) => void;
  now?: () => number;
}

/**
 * The worker's built file: beside this one (dist/), else the package's dist/ (the monorepo's
 * tests run src/ unbuilt); null reads on this thread.
 */
function workerFile(): URL | null {
  for (const candidate of ['./worker.js', '../dist/worker.js']) {
    const url = new URL(candidate, import.meta.url);
    if (existsSync(url)) return url;
  }
  return null;
}

/** What a worker is given: a log, and the largest file it reads. */
export interface WorkItem {
  log: LogFile;
  maxBytes: number;
}

/**
 * Reads `logs` on `count` workers (or this thread), handing each result to `take` as it comes. A
 * worker that dies on a file (its heap cap, a crash) makes that file a row with its problem, and
 * another worker takes its place: a hostile file costs one row, never the index.
 */
async function readAll(
  logs: readonly LogFile[],
  count: number,
  maxBytes: number,
  heapMb: number | undefined,
  take: (r: ReadLog) => Promise<void>,
): Promise<void> {
  const file = count > 0 ? workerFile() : null;
  if (!file || logs.length === 0) {
    for (const log of logs) await take(readLog(log, maxBytes));
    return;
  }
  let next = 0;
  let pending = Promise.resolve();
  const workers = new Set<Worker>();
  const lane = () =>
    new Promise<void>((resolve, reject) => {
      const worker = new Worker(
        file,
        heapMb ? { resourceLimits: { maxOldGenerationSizeMb: heapMb } } : {},
      );
      workers.add(worker);
      let current: LogFile | null = null;
      const send = () => {
        if (next >= logs.length) {
          current = null;
          resolve();
          return;
        }
        current = logs[next++];
        worker.postMessage({ log: current, maxBytes } satisfies WorkItem);
      };
      worker.on('message', (r: ReadLog) => {
        // Results are taken in order of arrival, one write at a time.
        pending = pending.then(() => take(r));
        pending.then(send, reject);
      });
      worker.on('error', (error) => {
        const log = current;
        current = null;
        workers.delete(worker);
        if (!log) return resolve();
        const problem = /memory/i.test(error.message)
          ? `the reader ran out of its memory (${heapMb} MiB) on this file`
          : `the reader failed: ${error.message}`;
        pending = pending.then(() => take({ log, summary: null, console: [], problem }));
        // Another worker goes on with the rest.
        pending.then(() => lane().then(resolve, reject), reject);
      });
      send();
    });
  try {
    await Promise.all(Array.from({ length: Math.min(count, logs.length) }, lane));
    await pending;
  } finally {
    await Promise.all([...workers].map((w) => w.terminate()));
  }
}

export async function indexFolder(
  folder: string,
  db: SeasonDb,
  options: IndexOptions = {},
): Promise<IndexResult> {
  const now = options.now ?? Date.now;
  const started = now();
  const { logs, skipped } = await scanFolder(folder);
  const known = await db.known();
  const todo: LogFile[] = [];
  let fresh = 0;
  let changed = 0;
  for (const log of logs) {
    const k = known.get(log.path);
    if (!k) fresh++;
    // (times are kept to the microsecond)
    else if (
      k.sizeBytes !== log.sizeBytes ||
      Math.abs(k.mtimeMs - log.mtimeMs) > 0.001 ||
      k.problem
    )
      changed++;
    else continue;
    todo.push(log);
  }
  const present = new Set(logs.map((l) => l.path));
  const deleted = [...known.keys()].filter((p) => !present.has(p));
  await db.remove(deleted);
  const labels = new Map([...known].map(([path, k]) => [path, k.battery]));
  const progress: IndexProgress = {
    filesDone: 0,
    filesTotal: todo.length,
    bytesDone: 0,
    bytesTotal: todo.reduce((n, l) => n + l.sizeBytes, 0),
    elapsedMs: 0,
  };
  const batchSize = options.batch ?? 32;
  let batch: ReadLog[] = [];
  let damaged = 0;
  const flush = async () => {
    await db.write(batch, labels);
    batch = [];
  };
  options.onProgress?.({ ...progress });
  const maxBytes = options.maxBytes ?? MAX_LOG_BYTES;
  await readAll(
    todo,
    options.workers ?? availableParallelism(),
    maxBytes,
    options.workerHeapMb,
    async (r) => {
      if (r.problem) damaged++;
      batch.push(r);
      if (batch.length >= batchSize) await flush();
      progress.filesDone++;
      progress.bytesDone += r.log.sizeBytes;
      progress.elapsedMs = now() - started;
      options.onProgress?.({ ...progress });
    },
  );
  await flush();
  await db.assignSessions();
  return {
    new: fresh,
    changed,
    unchanged: logs.length - todo.length,
    damaged,
    deleted: deleted.length,
    seconds: (now() - started) / 1000,
    skipped,
  };
}
