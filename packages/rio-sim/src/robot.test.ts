// The simulated roboRIO over real loopback sockets: every port its own (bound to 0).
import { createServer } from 'node:net';
import { PortInUseError } from '@frc-sim/node';
import { encodeDsToRioFrame } from '@frc-sim/proto';
import { external, itWith, readCapture } from '@frc-sim/test-support/external';
import { GrainClock } from '@frc-sim/test-support/grain-clock';
import { LoopbackDs } from '@frc-sim/test-support/loopback-ds';
import { waitFor } from '@frc-sim/test-support/wait';
import { afterEach, describe, expect, it } from 'vitest';
import type { RobotOptions } from './roborio.js';
import { type Robot, startRobot } from './robot.js';

const open: { robot: Robot; ds: LoopbackDs }[] = [];
afterEach(async () => {
  for (const { robot, ds } of open.splice(0)) {
    await ds.close();
    await robot.close();
  }
});

/** A robot on free ports whose replies come to a fresh loopback DS. */
async function rig(options: RobotOptions = {}) {
  const ds = new LoopbackDs(0);
  await ds.open();
  const robot = await startRobot({
    udpPort: 0,
    fmsUdpPort: false,
    tcpPort: 0,
    replyPort: ds.replyPort,
    codeStartMs: 100,
    rebootMs: 300,
    ...options,
  });
  (ds as unknown as { robotUdpPort: number }).robotUdpPort = robot.ports.udp;
  open.push({ robot, ds });
  return { robot, ds };
}

describe('rio-sim over loopback', () => {
  itWith([external.capture])(
    'echoes every packet of the real capture with its sequence number',
    async () => {
      const { robot, ds } = await rig();
      const packets = readCapture()
        .udp.filter((d) => d.dstPort === 1110)
        .slice(0, 200);
      for (const p of packets) {
        ds.send(p.payload);
        await new Promise((r) => setTimeout(r, 1));
      }
      await waitFor('200 replies', () => ds.replies.length >= 200);
      expect(ds.replies.map((r) => r.sequence)).toEqual(
        packets.map((p) => (p.payload[0] << 8) | p.payload[1]),
      );
      expect(robot.state.counts.packets).toBe(200);
    },
  );

  it('starts code (status 0x08, no code trace), then runs; enabled and mode follow the DS', async () => {
    const { robot, ds } = await rig({ codeStartMs: 150 });
    ds.control();
    const first = await waitFor('a reply', () => ds.last());
    expect(first.status.codeInitializing).toBe(true);
    expect(first.trace).toMatchObject({ robotCode: false, isRoborio: true });
    expect(first.requestDate).toBe(true);
    await waitFor('robot code', () => robot.state.phase === 'running');
    await ds.run(100, { enabled: true, mode: 'autonomous' });
    await waitFor(
      'enabled autonomous reply',
      () => ds.last()?.status.enabled && ds.last()?.trace.autonomous,
    );
    expect(ds.last()?.status.mode).toBe('autonomous');
    await ds.run(60, { enabled: true, mode: 'teleop' });
    await waitFor('teleop', () => ds.last()?.trace.teleop);
    await ds.run(60, { enabled: false });
    await waitFor('disabled', () => ds.last()?.trace.disabled && !ds.last()?.status.enabled);
  });

  it('will not enable without the DS-present request bit (WPILib behaviour)', async () => {
    const { robot, ds } = await rig();
    await waitFor('code', () => robot.state.phase === 'running');
    await ds.run(80, { enabled: true, request: 0x00 });
    expect(robot.state.enabled).toBe(false);
  });

  it('latches e-stop until a reboot, and a reboot silences it, then it boots and asks for the date', async () => {
    const { robot, ds } = await rig({ rebootMs: 300 });
    await waitFor('code', () => robot.state.phase === 'running');
    await ds.run(60, { estop: true });
    await ds.run(80, { enabled: true });
    expect(ds.last()?.status.estop).toBe(true);
    expect(ds.last()?.status.enabled).toBe(false);
    // The date clears the request; then a reboot request.
    ds.control({
      tags: [
        {
          type: 'date',
          microseconds: 0,
          second: 1,
          minute: 2,
          hour: 3,
          day: 4,
          month: 5,
          year: 2026,
        },
        { type: 'timezone', timezone: 'UTC' },
      ],
    });
    await waitFor('date taken', () => ds.last()?.requestDate === false);
    ds.control({ request: 0x18 });
    await waitFor('booting', () => robot.state.phase === 'booting');
    const before = ds.replies.length;
    await ds.run(150);
    expect(ds.replies.length).toBe(before); // silent while rebooting
    await waitFor('booted', () => robot.state.phase !== 'booting', 3000);
    await ds.run(60);
    expect(ds.last()).toMatchObject({ requestDate: true, status: { estop: false } });
  });

  it('disables after 100 ms of DS silence and counts a comms disable', async () => {
    const { robot, ds } = await rig({ silenceMs: 100 });
    await waitFor('code', () => robot.state.phase === 'running');
    await ds.run(100, { enabled: true });
    expect(robot.state.enabled).toBe(true);
    const t = Date.now();
    await waitFor(
      'disabled by silence',
      () => !robot.state.enabled && !robot.state.dsLinkAlive,
      1000,
    );
    expect(Date.now() - t).toBeLessThan(400);
    expect(robot.state.disableFaults.comms).toBe(1);
  });

  it('serves TCP 1740: versions, usage report and faults on connect; versions again on request; stdout', async () => {
    const { robot, ds } = await rig();
    await ds.connectTcp(robot.ports.tcp);
    await waitFor('usage report', () => ds.frames.find((f) => f.type === 'usageReport'));
    expect(
      ds.frames.filter((f) => f.type === 'versionInfo').map((f) => (f as { name: string }).name),
    ).toEqual(['roboRIO Image', 'FRC_Lib_Version', 'PDP', '']);
    const usage = ds.frames.find((f) => f.type === 'usageReport') as {
      entries: { resource: string; label?: string }[];
    };
    expect(usage.entries.map((e) => e.label ?? e.resource)).toEqual([
      'Java',
      'Iterative',
      'Joystick',
      'Joystick',
      'PWM',
      'PWM',
      'PWM',
      'PWM',
      'ArcadeStandard',
      'PDP',
    ]);
    expect(
      ds.frames.some((f) => f.type === 'disableFaults') &&
        ds.frames.some((f) => f.type === 'railFaults'),
    ).toBe(true);
    const starting = await waitFor('stdout', () => ds.frames.find((f) => f.type === 'stdout'));
    expect(starting).toMatchObject({
      message: '********** Robot program starting **********\n',
      sequence: 1,
    });
    ds.frames.length = 0;
    ds.control({ request: 0x11 });
    await waitFor(
      'versions on request',
      () => ds.frames.filter((f) => f.type === 'versionInfo').length === 4,
    );
  });

  it('restart-code request: code initializes again and prints its banner with a new sequence run', async () => {
    const { robot, ds } = await rig({ codeStartMs: 100 });
    await ds.connectTcp(robot.ports.tcp);
    await waitFor('code', () => robot.state.phase === 'running');
    robot.printStdout('hello\n');
    robot.reportError('careful', { isError: false });
    await waitFor(
      '3 console frames',
      () => ds.frames.filter((f) => f.type === 'stdout' || f.type === 'error').length === 3,
    );
    const seqs = ds.frames
      .filter((f) => f.type === 'stdout' || f.type === 'error')
      .map((f) => (f as { sequence: number }).sequence);
    expect(seqs).toEqual([1, 2, 3]); // one counter for stdout and errors
    ds.frames.length = 0;
    ds.control({ request: 0x14 });
    await ds.run(60);
    await waitFor('code initializing', () =>
      ds.replies.slice(-3).some((r) => r.status.codeInitializing && !r.trace.robotCode),
    );
    await waitFor('banner again', () => ds.frames.find((f) => f.type === 'stdout'));
    expect(ds.frames.find((f) => f.type === 'stdout')).toMatchObject({ sequence: 1 });
  });

  it('reassembles DS TCP frames sent one byte at a time', async () => {
    const { robot, ds } = await rig();
    const socket = await ds.connectTcp(robot.ports.tcp);
    const bytes = Uint8Array.from([
      ...encodeDsToRioFrame({
        type: 'joystickDescriptor',
        index: 0,
        isXbox: true,
        joystickType: 1,
        name: 'Controller (Xbox One For Windows)',
        axisTypes: [0, 1, 2, 3, 4, 5],
        buttonCount: 16,
        povCount: 1,
      }),
      ...encodeDsToRioFrame({
        type: 'matchInfo',
        competition: 'NYRO',
        matchType: 'qualification',
        matchNumber: 14,
        replay: 1,
      }),
      ...encodeDsToRioFrame({ type: 'gameData', gameData: 'LRL' }),
      0,
      0,
    ]);
    for (const b of bytes) {
      socket.write(Uint8Array.of(b));
      await new Promise((r) => setImmediate(r));
    }
    await waitFor('game data', () => robot.state.gameData === 'LRL');
    expect(robot.state.descriptors[0]).toMatchObject({
      name: 'Controller (Xbox One For Windows)',
      buttonCount: 16,
    });
    expect(robot.state.matchInfo).toMatchObject({ competition: 'NYRO', matchNumber: 14 });
    expect(robot.state.counts.tcpFrames).toBe(4);
  });

  it('counts and ignores garbage datagrams and keeps answering', async () => {
    const { robot, ds } = await rig();
    for (const junk of [
      Uint8Array.of(),
      Uint8Array.of(1, 2, 3),
      Uint8Array.of(0, 1, 1, 3, 0x10, 0),
      Uint8Array.of(0, 1, 1, 0, 0x10, 9),
    ])
      ds.send(junk);
    ds.control();
    await waitFor('a reply', () => ds.last());
    expect(robot.state.counts.garbage).toBe(4);
    expect(ds.replies).toHaveLength(1);
  });

  it('survives 100 TCP connect/disconnect cycles without leaking a socket', async () => {
    const { robot, ds } = await rig();
    for (let i = 0; i < 100; i++) {
      const s = await ds.connectTcp(robot.ports.tcp);
      s.destroy();
    }
    await waitFor('all closed', () => robot.state.tcpClients === 0);
    const server = (robot as unknown as { server: import('node:net').Server }).server;
    const count = await new Promise<number>((r) => server.getConnections((_e, n) => r(n)));
    expect(count).toBe(0);
  });

  it('answers a packet before it takes its joysticks: the reply has left when they are told', async () => {
    const { robot, ds } = await rig();
    const seen: { packets: number; replies: number }[] = [];
    robot.on('joysticks', () => {
      const { packets, replies } = robot.state.counts;
      seen.push({ packets, replies });
    });
    const stick = { type: 'joystick' as const, axes: [5, 0], buttons: [true], povs: [-1] };
    ds.control({ tags: [stick] });
    await waitFor('the joysticks taken', () => seen.length > 0);
    expect(seen[0].replies).toBe(seen[0].packets); // the reply to this packet counted already
    await waitFor('its reply', () => ds.replies.length > 0);
  });

  it('moves outputs only while enabled and fed: joystick -> PWM pins -> PDP currents', async () => {
    const { robot, ds } = await rig();
    await waitFor('code', () => robot.state.phase === 'running');
    const stick = {
      type: 'joystick' as const,
      axes: [0, -128, 0, 0, 0, 0],
      buttons: [],
      povs: [-1],
    };
    await ds.run(200, { enabled: false, tags: [stick] });
    expect(robot.fpga.output('PWM.Hdr0')).toBe(0);
    expect(robot.model.currents[0]).toBe(0);
    await ds.run(300, { enabled: true, tags: [stick] });
    expect(robot.fpga.output('PWM.Hdr0')).toBe(2000); // full forward at the pin
    expect(robot.model.currents[0]).toBeGreaterThan(20);
    expect(robot.state.battery).toBeLessThan(12.6);
    const pdp = ds.replies
      .flatMap((r) => r.tags)
      .filter((t) => t.type === 'pdp')
      .at(-1) as { currents: number[] };
    expect(pdp.currents[0]).toBeGreaterThan(10);
    // DS silence: the HAL stops feeding, and the watchdog turns the pins off on its own.
    await waitFor('watchdog off', () => robot.fpga.output('PWM.Hdr0') === 0, 1000);
    expect(robot.fpga.registers.read('PWM.Hdr0')).toBe(0);
  });

  it('a port in use is one clear PortInUseError', async () => {
    const holder = createServer();
    await new Promise<void>((r) => holder.listen(0, '127.0.0.1', () => r()));
    const port = (holder.address() as { port: number }).port;
    await expect(startRobot({ udpPort: 0, fmsUdpPort: false, tcpPort: port })).rejects.toThrow(
      PortInUseError,
    );
    await expect(startRobot({ udpPort: 0, fmsUdpPort: false, tcpPort: port })).rejects.toThrow(
      `TCP port ${port} on 127.0.0.1 is in use`,
    );
    holder.close();
  });
});

describe('rio-sim timing', () => {
  it.each([15.6, 1])(
    'on a %s ms timer grain the robot program still ticks 50 times a second, and code starts on time',
    async (grain) => {
      const clock = new GrainClock(grain);
      clock.time = 1_000;
      const { robot } = await rig({ clock, codeStartMs: 1000 });
      clock.advance(999);
      expect(robot.state.phase).toBe('codeStarting');
      clock.advance(10_001 - 999);
      expect(robot.state.phase).toBe('running');
      // 10 s of virtual time: 500 ticks, one short at most (the first deadline is 20 ms in).
      expect(robot.state.counts.ticks).toBeGreaterThanOrEqual(499);
      expect(robot.state.counts.ticks).toBeLessThanOrEqual(500);
    },
  );
});
