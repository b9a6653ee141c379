// bench/rio-sim: reply latency of a frc-sim process (median, p99) at 50 Hz, beside a bare Node
// UDP echo in its own process (the floor for any Node robot: issue 25) and the same echo on
// frc-sim's socket lookup, rounds interleaved, all warmed first and timed by a native DS stand-in
// (bench/peers/udp-rtt.cpp); and the packet rate it sustains before replies lag, at 1x/10x/100x
// the DS rate and beyond. Every packet carries 6 joysticks, as a DS with every slot full sends.
import { spawn } from 'node:child_process';
import { createSocket } from 'node:dgram';
import { join } from 'node:path';
import { encodeDsToRio, makeDsToRio } from '@frc-sim/proto';
import { printTable, type Row } from './harness.js';
import { udpRttPeer } from './peers.js';

const bin = join(import.meta.dirname, '..', 'packages', 'rio-sim', 'dist', 'node', 'cli.js');

function packet(sequence: number): Uint8Array {
  const joystick = {
    type: 'joystick' as const,
    axes: [0, 0, 0, 0, 0, 0],
    buttons: new Array(16).fill(false),
    povs: [-1],
  };
  return encodeDsToRio(makeDsToRio({ sequence, tags: new Array(6).fill(joystick) }));
}

/**
 * A bare Node UDP echo: each datagram back to the bench's port, nothing else. With `literal`,
 * its socket is frc-sim's (@frc-sim/node's createUdpSocket, an address literal answered at once):
 * the echo of the goal is Node's default, and this one shows what frc-sim costs beside
 * the same socket.
 */
const echoCode = (replyPort: number, literal: boolean) => `
${literal ? "import { createUdpSocket } from '@frc-sim/node';" : "import { createSocket } from 'node:dgram';"}
const d = ${literal ? 'createUdpSocket()' : "createSocket('udp4')"};
d.on('message', (m) => d.send(m, ${replyPort}, '127.0.0.1'));
d.bind(0, '127.0.0.1', () => console.log('UDP ' + d.address().port));`;

/** A child process's UDP port, from the "UDP <port>" it prints. */
function portOf(child: ReturnType<typeof spawn>): Promise<number> {
  return new Promise<number>((resolve, reject) => {
    child.stdout?.on('data', (d: Buffer) => {
      const m = /UDP (\d+)/.exec(String(d));
      if (m) resolve(Number(m[1]));
    });
    child.once('exit', () => reject(new Error('the peer exited')));
  });
}

/**
 * The latency rounds: the DS's rate, each round's length, rounds per side. Short rounds taken in
 * turn: this machine's slow stretches last seconds, and in rounds of 4 s one fell on one side (a
 * ratio moved from 0.95 to 1.30 between runs); in rounds of 1 s they fall on every side.
 */
const DS_HZ = 50;
const ROUND_SECONDS = 1;
const ROUNDS = 12;

const quantile = (sorted: number[], q: number) =>
  sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? Number.NaN;

export async function runRioSimBench(): Promise<void> {
  const sentAt = new Float64Array(65536);
  const latencies: number[] = [];
  /** The bench's socket on `port` (0: any free one), timing the replies it takes. */
  const open = async (port: number) => {
    const s = createSocket('udp4');
    s.on('message', (msg) => {
      const seq = (msg[0] << 8) | msg[1];
      latencies.push(performance.now() - sentAt[seq]);
    });
    await new Promise<void>((r) => s.bind(port, '127.0.0.1', () => r()));
    return s;
  };
  let socket = await open(0);
  const replyPort = socket.address().port;
  const native = udpRttPeer();
  const child = spawn(
    process.execPath,
    [
      bin,
      '--udp-port',
      '0',
      '--fms-udp-port',
      '0',
      '--tcp-port',
      '0',
      '--reply-port',
      String(replyPort),
      '--quiet',
      '--code-start',
      '0ms',
    ],
    { stdio: ['ignore', 'pipe', 'inherit'] },
  );
  const udpPort = await portOf(child);
  const echoes = [false, true].map((literal) =>
    spawn(process.execPath, ['--input-type=module', '-e', echoCode(replyPort, literal)], {
      stdio: ['ignore', 'pipe', 'inherit'],
    }),
  );
  const [echoPort, literalEchoPort] = await Promise.all(echoes.map(portOf));
  let seq = 0;
  /** Sends at `rate` for `seconds` to `port`; the latencies of the replies, sorted. */
  const run = async (port: number, rate: number, seconds: number) => {
    latencies.length = 0;
    const total = rate * seconds;
    const perTick = Math.max(1, Math.round(rate / 1000)); // send in 1 ms ticks
    const tickMs = perTick / (rate / 1000);
    const start = performance.now();
    for (let sent = 0; sent < total; ) {
      for (let k = 0; k < perTick && sent < total; k++, sent++) {
        seq = (seq + 1) & 0xffff;
        sentAt[seq] = performance.now();
        socket.send(packet(seq), port, '127.0.0.1');
      }
      const due = start + (sent / perTick) * tickMs;
      const wait = due - performance.now();
      await new Promise((r) => (wait > 1 ? setTimeout(r, wait) : setImmediate(r)));
    }
    await new Promise((r) => setTimeout(r, 300));
    return { total, sorted: [...latencies].sort((a, b) => a - b) };
  };
  const row = (label: string, r: { total: number; sorted: number[] }): Row => ({
    load: label,
    sent: r.total,
    replies: `${((r.sorted.length / r.total) * 100).toFixed(1)} %`,
    'median ms': +quantile(r.sorted, 0.5).toFixed(3),
    'p99 ms': +quantile(r.sorted, 0.99).toFixed(3),
    'max ms': +(r.sorted.at(-1) ?? Number.NaN).toFixed(3),
  });

  // Both warmed first (20,000 packets): a robot runs for minutes, and its first few hundred
  // packets run before the JIT has compiled its path (a reply took 41 us then, 10 us after).
  for (const port of [udpPort, echoPort, literalEchoPort]) await run(port, 5000, 4);
  // 50 Hz, frc-sim and both echoes in turn, ROUNDS rounds each: the same machine state for all. The
  // native stand-in takes the reply port while it runs (the bench's own socket lets go of it).
  const hex = Buffer.from(packet(1)).toString('hex');
  if (native) await new Promise<void>((r) => socket.close(() => r()));
  const at50Hz = async (port: number) =>
    native
      ? native(port, replyPort, DS_HZ * ROUND_SECONDS, 1000 / DS_HZ, hex)
      : (await run(port, DS_HZ, ROUND_SECONDS)).sorted;
  const sim: number[] = [];
  const bare: number[] = [];
  const literal: number[] = [];
  for (let round = 0; round < ROUNDS; round++) {
    sim.push(...(await at50Hz(udpPort)));
    bare.push(...(await at50Hz(echoPort)));
    literal.push(...(await at50Hz(literalEchoPort)));
  }
  const client = native ? 'native client' : 'Node client';
  const at50HzRow = (who: string, sorted: number[]) =>
    row(`${who}, ${DS_HZ} Hz, ${ROUNDS} x ${ROUND_SECONDS} s, ${client}`, {
      total: ROUNDS * DS_HZ * ROUND_SECONDS,
      sorted,
    });
  const simRow = at50HzRow(
    'frc-sim',
    sim.sort((a, b) => a - b),
  );
  const bareRow = at50HzRow(
    'bare Node UDP echo',
    bare.sort((a, b) => a - b),
  );
  const literalRow = at50HzRow(
    "the echo on frc-sim's socket lookup",
    literal.sort((a, b) => a - b),
  );
  const p50 = (r: Row) => r['median ms'] as number;
  printTable(
    `rio-sim beside a bare echo: frc-sim's p50 is ${(p50(simRow) / p50(bareRow)).toFixed(2)}x ` +
      `the echo's, ${(p50(simRow) / p50(literalRow)).toFixed(2)}x the echo's on its own lookup`,
    [simRow, bareRow, literalRow],
  );
  if (native) socket = await open(replyPort);
  for (const echo of echoes) echo.kill();

  const rows: Row[] = [];
  for (const [label, rate, seconds] of [
    ['500/s (10x)', 500, 2],
    ['5,000/s (100x)', 5000, 2],
    ['20,000/s', 20_000, 1],
    ['50,000/s', 50_000, 1],
  ] as const)
    rows.push(row(label, await run(udpPort, rate, seconds)));
  child.kill();
  socket.close();
  printTable('rio-sim: reply latency, frc-sim in its own process, loopback', rows);
}
