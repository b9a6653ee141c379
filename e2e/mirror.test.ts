// The DS's dashboard mirror: a test dashboard listens on its own ports (1164/1166/1741 stand-ins)
// and checks the copies are byte-identical to what went to and came from the robot.
import { createSocket } from 'node:dgram';
import { createServer, connect as tcpConnect } from 'node:net';
import { DashboardMirror } from '@frc-sim/ds-sim';
import {
  type DsToDashboardFrame,
  decodeDsToDashboardFrame,
  FrameSplitter,
  parseDsStatus,
  toHex,
} from '@frc-sim/proto';
import { DsPortsSource, Hub } from '@frc-sim/server';
import { describe, expect, it } from 'vitest';
import { robotAndDs, sleep, waitFor } from './support.js';

describe('dashboard mirror', () => {
  it('copies every control packet to the control port and every reply to the status port, byte for byte', async () => {
    const control = createSocket('udp4');
    const status = createSocket('udp4');
    await Promise.all(
      [control, status].map((s) => new Promise<void>((r) => s.bind(0, '127.0.0.1', () => r()))),
    );
    const gotControl: string[] = [];
    const gotStatus: string[] = [];
    control.on('message', (m) => gotControl.push(toHex(m)));
    status.on('message', (m) => gotStatus.push(toHex(m)));
    // A TCP 1741 stand-in.
    const frames: DsToDashboardFrame[] = [];
    const dashboardTcp = createServer((socket) => {
      const splitter = new FrameSplitter('ds-to-dashboard-tcp');
      socket.on('data', (chunk) =>
        splitter.push(chunk, (f) => frames.push(decodeDsToDashboardFrame(f))),
      );
    });
    await new Promise<void>((r) => dashboardTcp.listen(0, '127.0.0.1', () => r()));
    const { robot, ds, close } = await robotAndDs();
    const sent: string[] = [];
    const replies: string[] = [];
    ds.on('sent', (b) => sent.push(toHex(b)));
    ds.on('reply', (_r, b) => replies.push(toHex(b)));
    const mirror = new DashboardMirror(ds, {
      dashboard: '127.0.0.1',
      controlPort: control.address().port,
      statusPort: status.address().port,
      tcpPort: (dashboardTcp.address() as { port: number }).port,
      jsonPort: 0,
    });
    await mirror.start();
    try {
      // The JSON status line on "1742": one line on connect, one per change.
      const lines: string[] = [];
      const json = tcpConnect(mirror.jsonPort, '127.0.0.1');
      let buffered = '';
      json.on('data', (d) => {
        buffered += d;
        const parts = buffered.split('\n');
        buffered = parts.pop() ?? '';
        lines.push(...parts);
      });
      await waitFor('code', () => ds.state.robotCode);
      await waitFor('TCP frames at the dashboard', () =>
        frames.some((f) => f.type === 'disableCounts'),
      );
      ds.setMatchInfo({
        competition: 'NYRO',
        matchType: 'qualification',
        matchNumber: 14,
        replay: 1,
      });
      robot.reportError('Brownout on the shooter', { code: 44004, location: 'Shooter.java:12' });
      await waitFor('error message at the dashboard', () =>
        frames.find((f) => f.type === 'errorMessage'),
      );
      await sleep(300);
      await waitFor('status lines', () => lines.length >= 2);
      // Byte-identical copies, in order (loopback keeps order; every copy arrived).
      expect(sent.length).toBeGreaterThan(10);
      expect(gotControl).toEqual(sent.slice(0, gotControl.length));
      expect(gotControl.length).toBeGreaterThanOrEqual(sent.length - 2);
      expect(gotStatus).toEqual(replies.slice(0, gotStatus.length));
      expect(gotStatus.length).toBeGreaterThanOrEqual(replies.length - 2);
      expect(frames.find((f) => f.type === 'robotIp')).toEqual({
        type: 'robotIp',
        robotIp: '127.0.0.1',
      });
      expect(frames.find((f) => f.type === 'dbMode')).toEqual({
        type: 'dbMode',
        docked: false,
        simulated: true,
      });
      expect(frames.filter((f) => f.type === 'matchInfo').at(-1)).toMatchObject({
        competition: 'NYRO',
        matchNumber: 14,
      });
      expect(frames.find((f) => f.type === 'errorMessage')).toEqual({
        type: 'errorMessage',
        message: 'ERROR 44004 Brownout on the shooter Shooter.java:12',
      });
      const first = parseDsStatus(lines[0]);
      const last = parseDsStatus(lines.at(-1) as string);
      expect(last).toEqual({
        robotIp: 0x7f000001,
        dashboardIp: 0x7f000001,
        fmsConnected: false,
        robotConnected: true,
        robotCode: true,
      });
      expect(
        first.robotCode === last.robotCode && first.robotConnected === last.robotConnected,
      ).toBe(lines.length === 1);
      json.destroy();
      // The server's ds-ports source reads the same JSON line as a DS status event.
      const hub = new Hub();
      const reader = new DsPortsSource({
        controlPort: 0,
        statusPort: 0,
        tcpPort: 0,
        dsStatusPort: mirror.jsonPort,
      });
      await reader.start(hub);
      try {
        const status = await waitFor('dsStatus from 1742', () => hub.snapshot().latest.dsStatus);
        expect(status).toMatchObject({
          kind: 'dsStatus',
          robotIp: 0x7f000001,
          robotConnected: true,
          robotCode: true,
          fmsConnected: false,
        });
      } finally {
        await reader.stop();
      }
    } finally {
      await mirror.close();
      await close();
      control.close();
      status.close();
      dashboardTcp.close();
    }
  });
});
