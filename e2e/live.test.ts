// The live story: rio-sim + ds-sim (+ its dashboard mirror) + the server on loopback; a
// WebSocket client sees the snapshot, then the numbered stream of what the DS and robot saw.
import { decodeDsToRio, fromHex } from '@frc-sim/proto';
import { afterEach, describe, expect, it } from 'vitest';
import { mirrorInto, robotSourceWithRobot, startServer, wsClient } from './server-support.js';
import { robotAndDs, sleep, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

describe('live: NI-DS-style dashboard ports', () => {
  it('streams status at 50 Hz, battery, PDP currents, errors and link metrics matching the DS', async () => {
    const server = await startServer();
    cleanups.push(() => server.close());
    const { robot, ds, close } = await robotAndDs();
    cleanups.push(close);
    const mirror = await mirrorInto(ds, server);
    cleanups.push(() => mirror.close());
    await waitFor('robot code', () => ds.state.robotCode);
    const client = await wsClient(server.url);
    cleanups.push(client.close);
    await waitFor('snapshot', () => client.messages[0]);
    const snapshot = client.messages[0];
    expect(snapshot.type).toBe('snapshot');
    const start = snapshot.type === 'snapshot' ? snapshot.n : 0;
    ds.setJoystick(0, { axes: [0, -128, 0, 0, 0, 0], buttons: [], povs: [-1] });
    ds.enable('teleop');
    await sleep(1000);
    ds.setMode('autonomous');
    await sleep(300);
    ds.disable();
    robot.reportError('Shooter stalled', { code: 12, location: 'Shooter.java:3' });
    await sleep(400);
    const events = client.events;
    // Numbered, in order, continuing the snapshot.
    expect(events[0].n).toBe(start + 1);
    for (let i = 1; i < events.length; i++) expect(events[i].n).toBe(events[i - 1].n + 1);
    const samples = events.filter((e) => e.kind === 'sample');
    const seconds = (samples.at(-1)!.t - samples[0].t) / 1000;
    expect(samples.length / seconds).toBeGreaterThan(40);
    expect(samples.length / seconds).toBeLessThan(60);
    // Battery as the robot reports it: sagging while the motors pull, never a brownout here.
    const volts = samples.map((s) => (s.kind === 'sample' ? (s.battery ?? 0) : 0));
    expect(Math.min(...volts)).toBeGreaterThan(6.8);
    expect(Math.max(...volts)).toBeLessThan(13);
    expect(Math.min(...volts)).toBeLessThan(Math.max(...volts) - 1); // the sag under load shows
    // Enable and mode changes arrive in order.
    const phases = samples
      .map((s) => (s.kind === 'sample' ? `${s.enabled ? 'on' : 'off'}:${s.mode}` : ''))
      .filter((p, i, all) => p !== all[i - 1]);
    // (Samples before the enable may be in the snapshot's history rather than the stream.)
    expect(phases.filter((p, i) => !(i === 0 && p === 'off:teleop'))).toEqual([
      'on:teleop',
      'on:autonomous',
      'off:autonomous',
    ]);
    const pdp = events.filter((e) => e.kind === 'pdp');
    expect(pdp.length).toBeGreaterThan(5);
    expect(
      Math.max(...pdp.map((p) => (p.kind === 'pdp' ? (p.currents[0] ?? 0) : 0))),
    ).toBeGreaterThan(20);
    const error = events.find((e) => e.kind === 'console' && e.message.includes('Shooter stalled'));
    // The DS forwards it on 1741 as text; it stays an error (issue 12), not a plain message.
    expect(error).toMatchObject({
      level: 'error',
      message: 'ERROR 12 Shooter stalled Shooter.java:3',
    });
    // Link metrics derived from the two copy streams match what ds-sim measured.
    const last = samples.at(-1)!;
    expect(last.kind === 'sample' && last.lostPercent).toBe(0);
    const trips = samples
      .map((s) => (s.kind === 'sample' ? s.tripMs : null))
      .filter((t): t is number => t !== null);
    expect(trips.length).toBeGreaterThan(samples.length * 0.9);
    const median = trips.sort((a, b) => a - b)[trips.length >> 1];
    expect(Math.abs(median - ds.state.tripMs)).toBeLessThan(2);
    expect(server.hub.metrics.source('ds-ports').decodeErrors).toBe(0);
    // The DS's joysticks, from its control copies, and the last raw packets for the Packets view.
    const sticks = events.find((e) => e.kind === 'joysticks' && e.sticks.length === 1);
    expect(sticks).toMatchObject({ sticks: [{ axes: [0, -128, 0, 0, 0, 0], povs: [-1] }] });
    const packets = (await (await fetch(`${server.http}/api/packets`)).json()) as Record<
      string,
      { control: { hex: string; decoded: { sequence: number } }[]; reply: { hex: string }[] }
    >;
    const recent = packets['ds-ports'];
    // At most the last 100 of each stream, about 1.9 s of this session's 50 Hz.
    expect(recent.control.length).toBeGreaterThan(50);
    expect(recent.control.length).toBeLessThanOrEqual(100);
    expect(recent.reply.length).toBeGreaterThan(50);
    const newest = recent.control.at(-1)!;
    expect(decodeDsToRio(fromHex(newest.hex)).sequence).toBe(newest.decoded.sequence);
  });
});

describe('live: the server drives the robot itself (--robot)', () => {
  it('sees stdout, version info and the usage report the robot sent', async () => {
    const { source, robot } = await robotSourceWithRobot(300);
    cleanups.push(() => robot.close());
    const server = await startServer([source]);
    cleanups.push(() => server.close());
    const client = await wsClient(server.url);
    cleanups.push(client.close);
    const banner = await waitFor(
      'stdout banner',
      () => client.events.find((e) => e.kind === 'console' && e.level === 'stdout'),
      5000,
    );
    expect(banner).toMatchObject({
      message: '********** Robot program starting **********\n',
      sequence: 1,
      source: 'robot',
    });
    // Sent on connect, possibly before this client joined: then they are in its snapshot.
    const seen = (kind: string) =>
      client.events.find((e) => e.kind === kind) ??
      (client.messages[0]?.type === 'snapshot' ? client.messages[0].latest[kind] : undefined);
    const versions = await waitFor('versions', () => seen('versions'));
    expect(versions.kind === 'versions' && versions.versions.map((v) => v.name)).toEqual([
      'roboRIO Image',
      'FRC_Lib_Version',
      'PDP',
    ]);
    const descriptors = await waitFor('descriptors', () => seen('descriptors'));
    expect(descriptors.kind === 'descriptors' && descriptors.descriptors).toHaveLength(6);
    source.ds.setJoystick(
      0,
      { axes: [0, 0], buttons: [false], povs: [-1] },
      { name: 'Xbox', isXbox: true, joystickType: 1 },
    );
    const named = await waitFor('a named descriptor', () =>
      client.events.find((e) => e.kind === 'descriptors' && e.descriptors[0].name === 'Xbox'),
    );
    expect(named.kind === 'descriptors' && named.descriptors[0]).toMatchObject({
      index: 0,
      isXbox: true,
      buttonCount: 1,
      povCount: 1,
    });
    const usage = await waitFor('usage report', () => seen('usageReport'));
    expect(usage.kind === 'usageReport' && usage.entries[0]).toMatchObject({
      resource: 'Language',
      label: 'Java',
    });
    // A late client gets all of that in its snapshot.
    const late = await wsClient(server.url);
    cleanups.push(late.close);
    const snap = await waitFor('late snapshot', () => late.messages[0]);
    expect(snap.type === 'snapshot' && Object.keys(snap.latest)).toEqual(
      expect.arrayContaining(['sample', 'versions', 'usageReport', 'faults']),
    );
    expect(
      snap.type === 'snapshot' &&
        snap.console.some(
          (c) => c.kind === 'console' && c.message.includes('Robot program starting'),
        ),
    ).toBe(true);
  });

  it('refuses a WebSocket from another origin, and serves health and metrics', async () => {
    const server = await startServer();
    cleanups.push(() => server.close());
    // Refused at the upgrade, before any data (http/guard.ts).
    await expect(wsClient(server.url, { origin: 'http://evil.example' })).rejects.toThrow(/403/);
    const health = await (await fetch(`${server.http}/api/health`)).json();
    expect(health).toMatchObject({ ok: true, sources: ['ds-ports'] });
    const metrics = (await (await fetch(`${server.http}/api/metrics`)).json()) as {
      sources: Record<string, unknown>;
    };
    expect(metrics.sources['ds-ports']).toMatchObject({ packets: 0, decodeErrors: 0 });
  });
});
