// bench/server: frc-dashboard in its own process. Latency from UDP arrival (a reply copy on the
// status port) to WebSocket delivery, at 50 Hz and at a field's 6 x 50 Hz; the rate it sustains
// with 1, 10 and 50 clients; RSS after a soak (BENCH_SOAK_SECONDS, default 60; the figure
// is 600).
import { spawn } from 'node:child_process';
import { createSocket } from 'node:dgram';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { encodeRioToDs, makeRioToDs } from '@frc-sim/proto';
import WebSocket from 'ws';
import { freeDsPortFlags } from '../e2e/server-support.js';
import { printTable, type Row } from './harness.js';

const bin = join(import.meta.dirname, '..', 'packages', 'server', 'dist', 'main.js');
const quantile = (sorted: number[], q: number) =>
  sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? Number.NaN;

function reply(sequence: number): Uint8Array {
  return encodeRioToDs(makeRioToDs({ sequence, enabled: true }));
}

const rssMiB = (pid: number) =>
  Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))?.[1] ?? 0) / 1024;

export async function runServerBench(): Promise<void> {
  const child = spawn(process.execPath, [bin, ...freeDsPortFlags], {
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const { http, status } = await new Promise<{ http: number; status: number }>((resolve) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const h = /127\.0\.0\.1:(\d+) \(WebSocket/.exec(out);
      const s = /UDP \d+ \(control copies\), UDP (\d+)/.exec(out);
      if (h && s) resolve({ http: Number(h[1]), status: Number(s[1]) });
    });
  });
  const udp = createSocket('udp4');
  await new Promise<void>((r) => udp.bind(0, '127.0.0.1', () => r()));
  const sentAt = new Float64Array(65536);
  let seq = 0;

  async function clients(count: number) {
    const list: { ws: WebSocket; latencies: number[]; samples: number }[] = [];
    for (let i = 0; i < count; i++) {
      const ws = new WebSocket(`ws://127.0.0.1:${http}/ws`);
      const c = { ws, latencies: [] as number[], samples: 0 };
      ws.on('message', (data) => {
        const now = performance.now();
        const m = JSON.parse(String(data));
        if (m.type !== 'events') return;
        for (const e of m.events) {
          if (e.kind !== 'sample') continue;
          c.samples++;
          c.latencies.push(now - sentAt[e.sequence]);
        }
      });
      await new Promise<void>((r) => ws.once('open', () => r()));
      list.push(c);
    }
    await new Promise((r) => setTimeout(r, 200));
    return list;
  }

  async function load(rate: number, seconds: number) {
    const total = Math.round(rate * seconds);
    const perMs = rate / 1000;
    const start = performance.now();
    for (let sent = 0; sent < total; ) {
      const due = Math.min(total, Math.floor((performance.now() - start) * perMs) + 1);
      for (; sent < due; sent++) {
        seq = (seq + 1) & 0xffff;
        sentAt[seq] = performance.now();
        udp.send(reply(seq), status, '127.0.0.1');
      }
      await new Promise((r) => setTimeout(r, 1));
    }
    await new Promise((r) => setTimeout(r, 500));
    return total;
  }

  const rows: Row[] = [];
  for (const [label, rate, n] of [
    ['50 Hz, 1 client', 50, 1],
    ['6 x 50 Hz (a field), 1 client', 300, 1],
    ['6 x 50 Hz, 10 clients', 300, 10],
    ['5,000/s, 1 client', 5000, 1],
    ['5,000/s, 10 clients', 5000, 10],
    ['5,000/s, 50 clients', 5000, 50],
    ['20,000/s, 1 client', 20000, 1],
    ['20,000/s, 10 clients', 20000, 10],
  ] as const) {
    const list = await clients(n);
    const total = await load(rate, rate <= 300 ? 5 : 2);
    const all = list.flatMap((c) => c.latencies).sort((a, b) => a - b);
    const delivered = list.reduce((s, c) => s + c.samples, 0) / (total * n);
    rows.push({
      load: label,
      'delivered %': +(delivered * 100).toFixed(1),
      'median ms': +quantile(all, 0.5).toFixed(3),
      'p99 ms': +quantile(all, 0.99).toFixed(3),
      'server RSS MiB': +rssMiB(child.pid as number).toFixed(1),
    });
    for (const c of list) c.ws.close();
    await new Promise((r) => setTimeout(r, 200));
  }
  printTable('server: UDP arrival -> WebSocket delivery (frc-dashboard in its own process)', rows);

  const soak = Number(process.env.BENCH_SOAK_SECONDS ?? 60);
  const list = await clients(10);
  const rssStart = rssMiB(child.pid as number);
  const soakRows: Row[] = [];
  for (let t = 0; t < soak; t += Math.min(30, soak)) {
    await load(300, Math.min(30, soak - t));
    soakRows.push({
      'after s': t + Math.min(30, soak - t),
      'server RSS MiB': +rssMiB(child.pid as number).toFixed(1),
    });
  }
  printTable(
    `server: RSS at 6 x 50 Hz with 10 clients for ${soak} s (start ${rssStart.toFixed(1)} MiB; the history rings are preallocated, 10 min at 50 Hz)`,
    soakRows,
  );
  for (const c of list) c.ws.close();
  child.kill();
  udp.close();
}
