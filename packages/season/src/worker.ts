// A worker thread of the indexer: reads the logs it is sent, one at a time, and posts each back.
import { parentPort } from 'node:worker_threads';
import { type LogFile, readLog } from './read-log.js';

parentPort?.on('message', (log: LogFile) => parentPort?.postMessage(readLog(log)));
