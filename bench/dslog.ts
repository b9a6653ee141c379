// bench/dslog: .dslog/.dsevents read throughput on the real files and a synthetic 2-hour log.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { readDsevents, readDslog, writeDslog } from '@frc-sim/proto';
import { syntheticDslog } from '../packages/proto/src/test-support/synthetic-log.js';
import { fmt, peakMemory, printTable, type Row } from './harness.js';

const logsDir = join(import.meta.dirname, '..', 'fixtures', 'real-logs');

function best(fn: () => void, runs: number): number {
  let bestMs = Number.POSITIVE_INFINITY;
  for (let i = 0; i < runs; i++) {
    const t = performance.now();
    fn();
    bestMs = Math.min(bestMs, performance.now() - t);
  }
  return bestMs;
}

export function runDslogBench(): void {
  const rows: Row[] = [];
  for (const name of [
    '2022_02_25 21_25_39 Fri',
    '2022_02_27 15_17_59 Sun',
    '2022_03_19 12_55_56 Sat',
  ]) {
    const bytes = new Uint8Array(readFileSync(join(logsDir, `${name}.dslog`)));
    const count = readDslog(bytes).count;
    const ms = best(() => readDslog(bytes), 20);
    rows.push({
      input: `${name}.dslog`,
      entries: count,
      MB: +(bytes.length / 1e6).toFixed(2),
      'best ms': +ms.toFixed(2),
      'MB/s': Math.round(bytes.length / 1e3 / ms),
      'entries/s': fmt((count / ms) * 1000),
    });
  }
  for (const scale of [1, 10, 100]) {
    const entries = 3600 * scale;
    const bytes = syntheticDslog(entries);
    const ms = best(() => readDslog(bytes), scale === 100 ? 5 : 20);
    rows.push({
      input: `synthetic REV ${scale === 100 ? '2 h' : `${(entries * 0.02) / 60} min`}`,
      entries,
      MB: +(bytes.length / 1e6).toFixed(2),
      'best ms': +ms.toFixed(2),
      'MB/s': Math.round(bytes.length / 1e3 / ms),
      'entries/s': fmt((entries / ms) * 1000),
    });
  }
  const twoHours = syntheticDslog(360_000);
  const log = readDslog(twoHours);
  const writeMs = best(() => writeDslog(log), 3);
  rows.push({
    input: 'write synthetic 2 h (writeDslog)',
    entries: log.count,
    MB: +(twoHours.length / 1e6).toFixed(2),
    'best ms': +writeMs.toFixed(2),
    'MB/s': Math.round(twoHours.length / 1e3 / writeMs),
    'entries/s': fmt((log.count / writeMs) * 1000),
  });
  printTable('logs: readDslog', rows);

  const eventRows: Row[] = [];
  for (const name of ['2022_02_25 21_25_39 Fri', '2022_02_27 15_17_59 Sun']) {
    const bytes = new Uint8Array(readFileSync(join(logsDir, `${name}.dsevents`)));
    const records = readDsevents(bytes).records.length;
    const ms = best(() => readDsevents(bytes), 20);
    eventRows.push({
      input: `${name}.dsevents`,
      records,
      MB: +(bytes.length / 1e6).toFixed(2),
      'best ms': +ms.toFixed(2),
      'MB/s': Math.round(bytes.length / 1e3 / ms),
    });
  }
  printTable('logs: readDsevents', eventRows);
  const mem = peakMemory();
  console.log(
    `\npeak RSS ${mem.rssMiB} MiB, peak heap ${mem.heapMiB} MiB (the 2-hour log's columns are ${((log.count * (24 + 12) * 4) / 2 ** 20).toFixed(0)} MiB of typed arrays)`,
  );
}
