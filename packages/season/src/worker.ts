// A worker thread of the indexer: reads the logs it is sent, one at a time, and posts each back.
import { parentPort } from 'node:worker_threads';
import type { WorkItem } from './indexer.js';
import { readLog } from './read-log.js';

parentPort?.on('message', ({ log, maxBytes }: WorkItem) =>
  parentPort?.postMessage(readLog(log, maxBytes)),
);
