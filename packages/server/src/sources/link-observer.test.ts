// The DS-traffic decode path: what peers accept though it bends the format (issue 14) is decoded,
// shown and counted as an anomaly, never a decode error.
import { encodeRioToDs, fromHex, makeRioToDs } from '@frc-sim/proto';
import { describe, expect, it } from 'vitest';
import { Hub } from '../hub/hub.js';
import { LinkObserver } from './link-observer.js';

describe('LinkObserver', () => {
  it('an empty joystick slot and a zero-size tag: both sticks shown, anomalies counted', () => {
    const hub = new Hub();
    const events: { kind: string; sticks?: unknown }[] = [];
    hub.subscribe((e) => events.push(e));
    const observer = new LinkObserver(hub, 'ds-ports');
    observer.control(fromHex('000101041000010c0e0c060000000000000a020101ffff00'));
    const counters = hub.metrics.source('ds-ports');
    expect([counters.decodeErrors, counters.anomalies]).toEqual([0, 2]);
    expect(events.find((e) => e.kind === 'joysticks')?.sticks).toEqual([
      { axes: [], buttons: [], povs: [] },
      {
        axes: [0, 0, 0, 0, 0, 0],
        buttons: [true, false, false, false, false, false, false, false, false, true],
        povs: [-1],
      },
    ]);
    const reply = encodeRioToDs(makeRioToDs({ sequence: 1, enabled: true }));
    observer.reply(new Uint8Array([...reply, 0x00]));
    expect(counters.anomalies).toBe(3);
    expect(events.some((e) => e.kind === 'sample')).toBe(true);
  });
});

describe('lines the DS forwards on 1741', () => {
  it('errors and warnings keep their level; anything else is a message', async () => {
    const { forwardedLevel } = await import('./link-observer.js');
    expect(
      forwardedLevel('ERROR  -1  Unhandled exception: NullPointerException  Robot.java:42'),
    ).toBe('error');
    expect(forwardedLevel('Error at frc.robot.Robot.teleopPeriodic')).toBe('error');
    expect(forwardedLevel('Warning 44004 CAN frame not received')).toBe('warning');
    expect(forwardedLevel('  WARNING: loop overrun')).toBe('warning');
    expect(forwardedLevel('Robot program starting')).toBe('message');
    const hub = new Hub();
    const lines: { level: string }[] = [];
    hub.subscribe((e) => e.kind === 'console' && lines.push(e));
    new LinkObserver(hub, 'ds-ports').dashboardFrame({
      type: 'errorMessage',
      message: 'ERROR  crash',
    });
    expect(lines.map((l) => l.level)).toEqual(['error']);
  });
});
