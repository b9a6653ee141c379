// The recorder: a live session written as .dslog/.dsevents reads back with the same values, and a
// kill -9 of the server leaves readable files.
import { spawn } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { logToEvents, recordedKinds } from '@frc-sim/events';
import { logHeadCheck, readDsevents, readDslog } from '@frc-sim/proto';
import { Recorder } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { freeDsPortFlags, robotSourceWithRobot, startServer } from './server-support.js';
import { sleep, waitFor } from './support.js';

/** The header a .dslog begins with (WIRE-NOTES ".dslog / .dsevents"), written before any entry. */
const LOG_HEADER_BYTES = logHeadCheck('dslog').bytes;

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

describe('recorder', () => {
  it('writes the live session; it reads back with the same values, 50 entries a second', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'frc-record-'));
    cleanups.push(() => rmSync(dir, { recursive: true, force: true }));
    const { source, robot } = await robotSourceWithRobot(200);
    cleanups.push(() => robot.close());
    const server = await startServer([source]);
    cleanups.push(() => server.close());
    const recorder = new Recorder(dir);
    recorder.start(server.hub);
    cleanups.push(() => recorder.stop());
    const samples: number[] = [];
    server.hub.subscribe((e) => {
      if (e.kind === 'sample' && e.battery !== null) samples.push(e.battery);
    });
    await waitFor('code', () => source.ds.state.robotCode);
    // A print once the session is open (the robot's own "program starting" may come before the
    // first reply on a busy machine: the robot's code clock starts before the server does).
    await waitFor('the session open', () => recorder.sessions.length > 0);
    robot.printStdout('Recorded stdout line\n');
    source.ds.enable('teleop');
    await sleep(1500);
    robot.reportError('Recorded error', { code: 7, location: 'Robot.java:1' });
    await sleep(300);
    recorder.stop();
    const stoppedAt = Date.now();
    expect(recorder.sessions).toHaveLength(1);
    const base = recorder.sessions[0];
    expect(base).toMatch(/\d{4}_\d\d_\d\d \d\d_\d\d_\d\d (Sun|Mon|Tue|Wed|Thu|Fri|Sat)$/);
    const log = readDslog(new Uint8Array(readFileSync(`${base}.dslog`)));
    expect(log.problems).toEqual([]);
    // An entry per 20 ms of the recorded time, counted against the clock the recorder ran on
    // (stop writes what is due first), so a busy machine's late timers change nothing.
    const entriesDue = (stoppedAt - log.startUnixMs) / 20;
    expect(Math.abs(log.count - entriesDue)).toBeLessThanOrEqual(2);
    const batteries = new Set(samples);
    const recorded = [...log.battery].filter((v) => !Number.isNaN(v));
    expect(recorded.length).toBeGreaterThan(log.count * 0.9);
    expect(recorded.every((v) => batteries.has(v))).toBe(true);
    expect(log.flags.robotTeleop.some((v) => v === 1)).toBe(true);
    expect(log.pdType.some((t) => t === 1)).toBe(true);
    const events = readDsevents(new Uint8Array(readFileSync(`${base}.dsevents`)));
    expect(events.start).toEqual(log.start);
    const messages = events.records.flatMap((r) => r.messages);
    expect(
      messages.some((m) => m.kind === 'message' && m.message.includes('Recorded stdout line')),
    ).toBe(true);
    expect(messages.find((m) => m.kind === 'error')).toMatchObject({
      details: 'Recorded error',
      code: 7,
      location: 'Robot.java:1',
    });
    // The replay gives back what the event kinds' table says --record writes, and only that.
    const kinds = new Set(logToEvents(log, events).map((e) => e.kind));
    expect([...kinds].sort()).toEqual([...recordedKinds].sort());
  });

  it('a kill -9 of the server leaves a readable recording', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'frc-kill-'));
    cleanups.push(() => rmSync(dir, { recursive: true, force: true }));
    const bin = join(import.meta.dirname, '..', 'packages', 'server', 'dist', 'main.js');
    const child = spawn(process.execPath, [bin, '--demo', '--record', dir, ...freeDsPortFlags], {
      stdio: 'ignore',
    });
    cleanups.push(() => {
      child.kill('SIGKILL');
    });
    await waitFor(
      'a recording with entries',
      () => {
        const f = readdirSync(dir).find((n) => n.endsWith('.dslog'));
        if (!f) return undefined;
        // Between the file's creation and its header's write it is shorter than a header: not yet.
        const bytes = new Uint8Array(readFileSync(join(dir, f)));
        return bytes.length >= LOG_HEADER_BYTES && readDslog(bytes).count > 100 ? f : undefined;
      },
      15_000,
    );
    child.kill('SIGKILL');
    await new Promise((r) => child.once('exit', r));
    const name = readdirSync(dir).find((n) => n.endsWith('.dslog')) as string;
    const log = readDslog(new Uint8Array(readFileSync(join(dir, name))));
    expect(log.count).toBeGreaterThan(100);
    // Whole entries only; at most a torn last one, reported, never garbage.
    expect(log.problems.every((p) => p.reason.includes('partial entry'))).toBe(true);
    const events = readDsevents(
      new Uint8Array(readFileSync(join(dir, name.replace('.dslog', '.dsevents')))),
    );
    expect(events.problems.every((p) => p.reason.includes('partial record'))).toBe(true);
  });
});
