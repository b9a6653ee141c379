// One hostile local process against a real frc-dashboard (loopback only): 65,533-byte error frames
// on the DS dashboard port as fast as it takes them, then thousands of connections that send
// `ff ff` and wait. The server stays up within its memory limits, /api/health keeps answering,
// live data keeps flowing, a new browser still gets a snapshot (capped in bytes), and what the
// recorder already wrote stays readable.
import { type ChildProcess, spawn } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { connect, type Socket } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readDslog } from '@frc-sim/proto';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { repoRoot } from '../packages/proto/src/test-support/fixtures.js';
import { sleep, waitFor } from './support.js';

const dir = mkdtempSync(join(tmpdir(), 'frc-flood-'));
let child: ChildProcess;
let http = '';
let tcpPort = 0;
let out = '';
let err = '';

beforeAll(async () => {
  child = spawn(
    process.execPath,
    [
      join(repoRoot, 'packages/server/bin/frc-dashboard.js'),
      '--demo',
      '--record',
      dir,
      '--port',
      '0',
      '--control-port',
      '0',
      '--status-port',
      '0',
      '--dashboard-tcp-port',
      '0',
      '--ds-status-port',
      '1',
      '--console-bytes',
      String(16 << 20),
    ],
    // The server's heap is capped well below the machine: a leak shows as a crash here.
    {
      stdio: ['ignore', 'pipe', 'pipe'],
      env: { ...process.env, NODE_OPTIONS: '--max-old-space-size=256' },
    },
  );
  child.stdout?.on('data', (d) => {
    out += d;
  });
  child.stderr?.on('data', (d) => {
    err += d;
  });
  http = await waitFor('the HTTP line', () => /http:\/\/127\.0\.0\.1:\d+/.exec(out)?.[0], 15_000);
  tcpPort = Number(
    await waitFor('the DS port line', () => /TCP (\d+) \(DS dashboard TCP\)/.exec(out)?.[1], 5000),
  );
}, 30_000);
afterAll(() => {
  child.kill('SIGKILL');
  rmSync(dir, { recursive: true, force: true });
});

const metrics = async () =>
  (await (await fetch(`${http}/api/metrics`)).json()) as {
    sources: Record<string, { packets: number; clients: number; failures: Record<string, number> }>;
    console: { lines: number; bytes: number; maxBytes: number; dropped: number; cut: number };
    memory: { rssBytes: number; heapUsedBytes: number };
  };

/** Polls /api/health every 20 ms while `attack` runs; returns every latency, ms. */
async function underAttack(attack: () => Promise<void>): Promise<number[]> {
  const latencies: number[] = [];
  let polling = true;
  const poll = (async () => {
    while (polling) {
      const started = performance.now();
      const r = await fetch(`${http}/api/health`);
      expect(r.status).toBe(200);
      await r.text();
      latencies.push(performance.now() - started);
      await sleep(20);
    }
  })();
  await attack();
  polling = false;
  await poll;
  return latencies.sort((a, b) => a - b);
}

const p99 = (l: number[]) => l[Math.floor(l.length * 0.99)];

describe('frc-dashboard under a TCP flood', () => {
  it('65,533-byte error frames for 8 s: the console stays in bytes, the server up and live', async () => {
    const message = 'E'.repeat(65_533 - 1);
    const frame = new Uint8Array(65_535);
    frame[0] = 0xff;
    frame[1] = 0xfd; // length 65,533: id 0 (errorMessage) + text
    frame[2] = 0;
    frame.set(new TextEncoder().encode(message), 3);
    const sock = connect(tcpPort, '127.0.0.1');
    await new Promise<void>((r) => sock.once('connect', () => r()));
    let sent = 0;
    const latencies = await underAttack(async () => {
      const until = Date.now() + 8000;
      while (Date.now() < until && !sock.destroyed) {
        if (sock.write(frame)) sent++;
        else await new Promise((r) => sock.once('drain', r));
      }
    });
    sock.destroy();
    const m = await metrics();
    console.log(
      `console flood: ${sent} frames (${((sent * 65_535) / 2 ** 20).toFixed(0)} MiB) in 8 s; console ${m.console.lines} lines, ${(m.console.bytes / 2 ** 20).toFixed(1)} MiB kept, ${m.console.dropped} dropped, ${m.console.cut} cut; RSS ${(m.memory.rssBytes / 2 ** 20).toFixed(0)} MiB; /api/health p99 ${p99(latencies).toFixed(1)} ms`,
    );
    expect(sent).toBeGreaterThan(500);
    expect(m.console.bytes).toBeLessThanOrEqual(m.console.maxBytes);
    expect(m.console.cut).toBeGreaterThan(0);
    expect(m.memory.heapUsedBytes).toBeLessThan(200 * 2 ** 20);
    expect(child.exitCode).toBeNull();
    // Live data still flows, and a new browser gets a snapshot that is not the whole flood.
    const before = m.sources.demo.packets;
    await sleep(300);
    expect((await metrics()).sources.demo.packets).toBeGreaterThan(before);
    const snapshot = await new Promise<string>((resolve, reject) => {
      const ws = new WebSocket(`${http.replace('http', 'ws')}/ws`);
      ws.once('message', (d) => {
        ws.close();
        resolve(String(d));
      });
      ws.once('error', reject);
    });
    expect(snapshot.length).toBeLessThan(4 << 20);
    expect(JSON.parse(snapshot).type).toBe('snapshot');
  }, 60_000);

  it('5,000 connections sending ff ff: the rest are refused, memory flat, health answers', async () => {
    const before = (await metrics()).memory.rssBytes;
    const sockets: Socket[] = [];
    const latencies = await underAttack(async () => {
      for (let i = 0; i < 5000; i++) {
        const s = connect(tcpPort, '127.0.0.1');
        s.on('error', () => {});
        s.on('connect', () => s.write(Uint8Array.of(0xff, 0xff)));
        sockets.push(s);
        if (i % 250 === 249) await sleep(20);
      }
      await sleep(500);
    });
    const m = await metrics();
    for (const s of sockets) s.destroy();
    const grown = m.memory.rssBytes - before;
    console.log(
      `connection flood: 5,000 connections, ${m.sources['ds-ports'].clients} kept, ${m.sources['ds-ports'].failures['client-dropped']} refused; RSS grew ${(grown / 2 ** 20).toFixed(1)} MiB; /api/health p99 ${p99(latencies).toFixed(1)} ms`,
    );
    expect(m.sources['ds-ports'].clients).toBeLessThanOrEqual(4);
    expect(m.sources['ds-ports'].failures['client-dropped']).toBeGreaterThan(4000);
    expect(grown).toBeLessThan(64 * 2 ** 20);
    expect(child.exitCode).toBeNull();
  }, 60_000);

  it('what the recorder wrote during all of it reads back whole', async () => {
    const name = readdirSync(dir).find((n) => n.endsWith('.dslog')) as string;
    const log = readDslog(new Uint8Array(readFileSync(join(dir, name))));
    expect(log.count).toBeGreaterThan(100);
    expect(log.problems.every((p) => p.reason.includes('partial entry'))).toBe(true);
    expect(err).not.toMatch(/FATAL|heap limit|Error:/);
  });
});
