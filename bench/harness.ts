// Bench helpers: time a prebuilt workload at 1x/10x/100x, track peak memory, print a table.
import { performance } from 'node:perf_hooks';

export interface Row {
  [column: string]: string | number;
}

let peakRss = 0;
let peakHeap = 0;
export function sampleMemory(): void {
  const m = process.memoryUsage();
  peakRss = Math.max(peakRss, m.rss);
  peakHeap = Math.max(peakHeap, m.heapUsed);
}
export function peakMemory(): { rssMiB: number; heapMiB: number } {
  sampleMemory();
  return { rssMiB: +(peakRss / 2 ** 20).toFixed(1), heapMiB: +(peakHeap / 2 ** 20).toFixed(1) };
}

/** Runs fn `count` times (after a warm-up) and returns seconds taken. */
export function time(fn: (i: number) => void, count: number): number {
  for (let i = 0; i < Math.min(count, 20_000); i++) fn(i);
  const start = performance.now();
  for (let i = 0; i < count; i++) {
    fn(i);
    if ((i & 0xffff) === 0) sampleMemory();
  }
  return (performance.now() - start) / 1000;
}

export const fmt = (n: number): string =>
  n >= 1e6 ? `${(n / 1e6).toFixed(2)} M` : n >= 1e3 ? `${(n / 1e3).toFixed(1)} k` : n.toFixed(1);

/** One row per scale: work = base x scale operations of `bytes` bytes each. */
export function scaled(
  name: string,
  base: number,
  bytesPerOp: number,
  fn: (i: number) => void,
): Row[] {
  return [1, 10, 100].map((scale) => {
    const count = base * scale;
    const seconds = time(fn, count);
    return {
      benchmark: name,
      scale: `${scale}x`,
      ops: count,
      'ops/s': fmt(count / seconds),
      'MB/s': +((count * bytesPerOp) / seconds / 1e6).toFixed(1),
      'ns/op': +((seconds / count) * 1e9).toFixed(1),
    };
  });
}

export function printTable(title: string, rows: Row[]): void {
  console.log(`\n## ${title}\n`);
  if (rows.length === 0) return;
  const columns = Object.keys(rows[0]);
  const widths = columns.map((c) => Math.max(c.length, ...rows.map((r) => String(r[c]).length)));
  const line = (cells: string[]) => `| ${cells.map((c, i) => c.padEnd(widths[i])).join(' | ')} |`;
  console.log(line(columns));
  console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
  for (const r of rows) console.log(line(columns.map((c) => String(r[c]))));
}
