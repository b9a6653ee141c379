// bench/rio-sim: reply latency of a frc-sim process (median, p99) at 50 Hz, and the packet rate
// it sustains before replies lag, at 1x/10x/100x the DS rate and beyond.
import { spawn } from 'node:child_process';
import { createSocket } from 'node:dgram';
import { join } from 'node:path';
import { encodeDsToRio, makeDsToRio } from '@frc-sim/proto';
import { printTable, type Row } from './harness.js';

const bin = join(import.meta.dirname, '..', 'packages', 'rio-sim', 'dist', 'node', 'cli.js');

function packet(sequence: number): Uint8Array {
  const joystick = {
    type: 'joystick' as const,
    axes: [0, 0, 0, 0, 0, 0],
    buttons: new Array(16).fill(false),
    povs: [-1],
  };
  return encodeDsToRio(makeDsToRio({ sequence, tags: [joystick] }));
}

const quantile = (sorted: number[], q: number) =>
  sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? Number.NaN;

export async function runRioSimBench(): Promise<void> {
  const socket = createSocket('udp4');
  await new Promise<void>((r) => socket.bind(0, '127.0.0.1', () => r()));
  const replyPort = socket.address().port;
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
  const udpPort = await new Promise<number>((resolve, reject) => {
    child.stdout.on('data', (d: Buffer) => {
      const m = /UDP (\d+)/.exec(String(d));
      if (m) resolve(Number(m[1]));
    });
    child.once('exit', () => reject(new Error('frc-sim exited')));
  });
  const sentAt = new Float64Array(65536);
  const latencies: number[] = [];
  socket.on('message', (msg) => {
    const seq = (msg[0] << 8) | msg[1];
    latencies.push(performance.now() - sentAt[seq]);
  });
  const rows: Row[] = [];
  let seq = 0;
  for (const [label, rate, seconds] of [
    ['50 Hz (one DS, 1x)', 50, 4],
    ['500/s (10x)', 500, 2],
    ['5,000/s (100x)', 5000, 2],
    ['20,000/s', 20_000, 1],
    ['50,000/s', 50_000, 1],
  ] as const) {
    latencies.length = 0;
    const total = rate * seconds;
    const perTick = Math.max(1, Math.round(rate / 1000)); // send in 1 ms ticks
    const tickMs = perTick / (rate / 1000);
    const start = performance.now();
    for (let sent = 0; sent < total; ) {
      for (let k = 0; k < perTick && sent < total; k++, sent++) {
        seq = (seq + 1) & 0xffff;
        sentAt[seq] = performance.now();
        socket.send(packet(seq), udpPort, '127.0.0.1');
      }
      const due = start + (sent / perTick) * tickMs;
      const wait = due - performance.now();
      await new Promise((r) => (wait > 1 ? setTimeout(r, wait) : setImmediate(r)));
    }
    await new Promise((r) => setTimeout(r, 300));
    const sorted = [...latencies].sort((a, b) => a - b);
    rows.push({
      load: label,
      sent: total,
      replies: `${((latencies.length / total) * 100).toFixed(1)} %`,
      'median ms': +quantile(sorted, 0.5).toFixed(3),
      'p99 ms': +quantile(sorted, 0.99).toFixed(3),
      'max ms': +(sorted.at(-1) ?? Number.NaN).toFixed(3),
    });
  }
  child.kill();
  socket.close();
  printTable('rio-sim: reply latency, frc-sim in its own process, loopback', rows);
}
