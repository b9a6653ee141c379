// bench/ds-sim: timing jitter of the 20 ms control loop (median, p99) and the packet rate the DS
// and an in-process frc-sim sustain, at 1x/10x/100x the normal rate.
import { DriverStation } from '@frc-sim/ds-sim';
import { startRobot } from '@frc-sim/rio-sim';
import { printTable, type Row } from './harness.js';

const quantile = (sorted: number[], q: number) =>
  sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? Number.NaN;

async function run(periodMs: number, seconds: number): Promise<Row> {
  const ds = new DriverStation({
    robot: '127.0.0.1',
    replyPort: 0,
    periodMs,
    versionRequestEveryMs: 0,
  });
  await ds.bindReplies();
  const robot = await startRobot({
    udpPort: 0,
    fmsUdpPort: false,
    tcpPort: 0,
    replyPort: ds.replyPort,
    codeStartMs: 0,
  });
  ds.setRobot('127.0.0.1', robot.ports.udp, robot.ports.tcp);
  const stamps: number[] = [];
  ds.on('sent', () => stamps.push(performance.now()));
  await ds.start();
  ds.setJoystick(0, { axes: [0, 0, 0, 0, 0, 0], buttons: new Array(16).fill(false), povs: [-1] });
  await new Promise((r) => setTimeout(r, seconds * 1000));
  const received = ds.state.received;
  await ds.close();
  await robot.close();
  const gaps = stamps.slice(1).map((t, i) => t - stamps[i]);
  const jitter = gaps.map((g) => Math.abs(g - periodMs)).sort((a, b) => a - b);
  return {
    period: `${periodMs} ms (${periodMs === 20 ? '1x' : `${20 / periodMs}x`})`,
    seconds,
    'sent/s': Math.round(stamps.length / seconds),
    'replies/s': Math.round(received / seconds),
    'jitter median ms': +quantile(jitter, 0.5).toFixed(3),
    'jitter p99 ms': +quantile(jitter, 0.99).toFixed(3),
  };
}

export async function runDsSimBench(): Promise<void> {
  const rows: Row[] = [];
  rows.push(await run(20, 5));
  rows.push(await run(2, 3));
  rows.push(await run(1, 3)); // setInterval's floor: 1 ms
  printTable('ds-sim: control loop with an in-process frc-sim on loopback', rows);
  console.log(
    '\n(setInterval cannot go below 1 ms, so 20x is the highest rate a single loop asks for; 100x would need batching.)',
  );
}
