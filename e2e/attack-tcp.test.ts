// One hostile local process against a real frc-dashboard (loopback only): 65,533-byte error frames
// on the DS dashboard port as fast as it takes them, then thousands of connections that send
// `ff ff` and wait. The server (heap capped at 256 MB) stays up within its memory limits,
// /api/health keeps answering, live data keeps flowing, a new browser still gets a snapshot
// (capped in bytes), and what the recorder already wrote stays readable.
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readDslog } from '@frc-sim/proto';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import {
  connectionFlood,
  errorFrameFlood,
  quantile,
  type ServerProcess,
  serverMetrics,
  startServerProcess,
  underAttack,
} from './attack-support.js';
import { sleep } from './support.js';

const dir = mkdtempSync(join(tmpdir(), 'frc-flood-'));
let server: ServerProcess;

beforeAll(async () => {
  server = await startServerProcess([
    '--demo',
    '--record',
    dir,
    '--console-bytes',
    String(16 << 20),
  ]);
}, 30_000);
afterAll(() => {
  server.child.kill('SIGKILL');
  rmSync(dir, { recursive: true, force: true });
});

describe('frc-dashboard under a TCP flood', () => {
  it('65,533-byte error frames for 8 s: the console stays in bytes, the server up and live', async () => {
    let sent = 0;
    const attack = await underAttack(server.http, async () => {
      sent = await errorFrameFlood(server.dsTcpPort, 8000);
    });
    const m = await serverMetrics(server.http);
    console.log(
      `console flood: ${sent} frames (${((sent * 65_535) / 2 ** 20).toFixed(0)} MiB) in 8 s; console ${m.console.lines} lines, ${(m.console.bytes / 2 ** 20).toFixed(1)} MiB kept, ${m.console.dropped} dropped, ${m.console.cut} cut; peak RSS ${(attack.peakRss / 2 ** 20).toFixed(0)} MiB; /api/health p99 ${quantile(attack.latencies, 0.99).toFixed(1)} ms`,
    );
    expect(attack.allOk).toBe(true);
    expect(sent).toBeGreaterThan(500);
    expect(m.console.bytes).toBeLessThanOrEqual(m.console.maxBytes);
    expect(m.console.cut).toBeGreaterThan(0);
    expect(m.memory.heapUsedBytes).toBeLessThan(200 * 2 ** 20);
    expect(server.child.exitCode).toBeNull();
    // Live data still flows, and a new browser gets a snapshot that is not the whole flood.
    const before = m.sources.demo.packets;
    await sleep(300);
    expect((await serverMetrics(server.http)).sources.demo.packets).toBeGreaterThan(before);
    const snapshot = await new Promise<string>((resolve, reject) => {
      const ws = new WebSocket(`${server.http.replace('http', 'ws')}/ws`);
      ws.once('message', (d) => {
        ws.close();
        resolve(String(d));
      });
      ws.once('error', reject);
    });
    // The console's newest 4 MiB (--snapshot-console-bytes) with the history and the story:
    // never the 16 MiB the console holds.
    expect(snapshot.length).toBeLessThan(8 << 20);
    expect(JSON.parse(snapshot).type).toBe('snapshot');
  }, 60_000);

  it('5,000 connections sending ff ff: the rest are refused, memory flat, health answers', async () => {
    const before = (await serverMetrics(server.http)).memory.rssBytes;
    let close = () => {};
    const attack = await underAttack(server.http, async () => {
      close = await connectionFlood(server.dsTcpPort, 5000);
    });
    const m = await serverMetrics(server.http);
    close();
    const grown = m.memory.rssBytes - before;
    console.log(
      `connection flood: 5,000 connections, ${m.sources['ds-ports'].clients} kept, ${m.sources['ds-ports'].failures['client-dropped']} refused; RSS grew ${(grown / 2 ** 20).toFixed(1)} MiB; /api/health p99 ${quantile(attack.latencies, 0.99).toFixed(1)} ms`,
    );
    expect(attack.allOk).toBe(true);
    expect(m.sources['ds-ports'].clients).toBeLessThanOrEqual(4);
    expect(m.sources['ds-ports'].failures['client-dropped']).toBeGreaterThan(4000);
    expect(grown).toBeLessThan(64 * 2 ** 20);
    expect(server.child.exitCode).toBeNull();
  }, 60_000);

  it('what the recorder wrote during all of it reads back whole', async () => {
    const name = readdirSync(dir).find((n) => n.endsWith('.dslog')) as string;
    const log = readDslog(new Uint8Array(readFileSync(join(dir, name))));
    expect(log.count).toBeGreaterThan(100);
    expect(log.problems.every((p) => p.reason.includes('partial entry'))).toBe(true);
    expect(server.stderr()).not.toMatch(/FATAL|heap limit|Error:/);
  });
});
