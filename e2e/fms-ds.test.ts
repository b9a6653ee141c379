// The DS side of the field link against a stand-in FMS on free ports (Cheesy Arena's behaviour
// from WIRE-NOTES): team number first, station info and event code, control on UDP, status back.
import { createSocket } from 'node:dgram';
import { createServer, type Socket } from 'node:net';
import { FmsLink } from '@frc-sim/ds-sim';
import {
  type DsToFms,
  type DsToFmsFrame,
  decodeDsToFms,
  decodeDsToFmsFrame,
  encodeFmsToDs,
  encodeFmsToDsFrame,
  type FmsToDs,
  FrameSplitter,
  toHex,
} from '@frc-sim/proto';
import { describe, expect, it } from 'vitest';
import { robotAndDs, waitFor } from './support.js';

const control = (
  sequence: number,
  c: Partial<FmsToDs['control']>,
  remainingSeconds: number,
): FmsToDs => ({
  sequence,
  commVersion: 0,
  control: { estop: false, astop: false, enabled: false, mode: 'autonomous', ...c },
  request: 0,
  alliance: { color: 'blue', position: 2 },
  tournamentLevel: 'qualification',
  matchNumber: 42,
  playNumber: 1,
  date: { microseconds: 0, second: 0, minute: 30, hour: 14, day: 15, month: 3, year: 2026 },
  remainingSeconds,
  tags: [],
});

describe('DS <-> FMS', () => {
  it('joins the field, obeys its control packets and reports status with the comms tag', async () => {
    const fromDs: DsToFmsFrame[] = [];
    let dsSocket: Socket | null = null;
    const fmsTcp = createServer((socket) => {
      dsSocket = socket;
      const splitter = new FrameSplitter('ds-to-fms-tcp');
      socket.on('data', (chunk) =>
        splitter.push(chunk, (f) => {
          const frame = decodeDsToFmsFrame(f);
          fromDs.push(frame);
          if (frame.type === 'teamNumber') {
            socket.write(
              encodeFmsToDsFrame({
                type: 'stationInfo',
                alliance: { color: 'blue', position: 2 },
                stationStatus: 'good',
              }),
            );
            socket.write(encodeFmsToDsFrame({ type: 'eventCode', eventCode: 'CC' }));
            socket.write(
              encodeFmsToDsFrame({
                type: 'challengeQuestion',
                question: 'Coolest robot EVER!!??',
                randomValue: 1500,
              }),
            );
          }
        }),
      );
    });
    await new Promise<void>((r) => fmsTcp.listen(0, '127.0.0.1', () => r()));
    const fmsUdp = createSocket('udp4');
    await new Promise<void>((r) => fmsUdp.bind(0, '127.0.0.1', () => r()));
    const status: DsToFms[] = [];
    fmsUdp.on('message', (m) => status.push(decodeDsToFms(m)));

    const { robot, ds, close } = await robotAndDs({}, { teamNumber: 254 });
    const fms = new FmsLink(ds, {
      fms: '127.0.0.1',
      tcpPort: (fmsTcp.address() as { port: number }).port,
      udpPort: fmsUdp.address().port,
      controlPort: 0,
      statusEveryMs: 100,
    });
    await fms.start();
    try {
      await waitFor('station good', () => fms.state.stationStatus === 'good');
      expect(fromDs[0]).toEqual({ type: 'teamNumber', teamNumber: 254 });
      expect(
        await waitFor('challenge answered', () =>
          fromDs.find((f) => f.type === 'challengeResponse'),
        ),
      ).toEqual({ type: 'challengeResponse', response: 'Optimus Prime' });
      expect(ds.state.alliance).toEqual({ color: 'blue', position: 2 });
      await waitFor('code', () => ds.state.robotCode);
      // Auto: the FMS enables, the robot follows; the user cannot.
      let seq = 0;
      const sendControl = (c: Partial<FmsToDs['control']>, left: number) =>
        fmsUdp.send(encodeFmsToDs(control(++seq, c, left)), fms.controlPort, '127.0.0.1');
      sendControl({ enabled: true, mode: 'autonomous' }, 15);
      await waitFor(
        'robot enabled in auto by the FMS',
        () => robot.state.enabled && robot.state.mode === 'autonomous',
      );
      expect(ds.state.fmsConnected).toBe(true);
      expect(ds.enable('teleop')).toBe(false);
      await waitFor('match info at the robot', () => robot.state.matchInfo?.matchNumber === 42);
      expect(robot.state.matchInfo).toMatchObject({
        competition: 'CC',
        matchType: 'qualification',
        matchNumber: 42,
        replay: 1,
      });
      // Game data at teleop start, over TCP 0x1c.
      dsSocket!.write(encodeFmsToDsFrame({ type: 'gameData', gameData: 'RBR' }));
      sendControl({ enabled: true, mode: 'teleop' }, 135);
      await waitFor(
        'teleop with game data',
        () => robot.state.mode === 'teleop' && robot.state.gameData === 'RBR',
      );
      // The newer handshake's game data rides in every control packet (tag 0x20).
      const tagged = { ...control(++seq, { enabled: true, mode: 'teleop' }, 130) };
      tagged.tags = [{ type: 'gameData', gameData: 'LLR' }];
      expect(toHex(encodeFmsToDs(tagged)).endsWith('04204c4c52')).toBe(true);
      fmsUdp.send(encodeFmsToDs(tagged), fms.controlPort, '127.0.0.1');
      await waitFor('game data from the control tag', () => robot.state.gameData === 'LLR');
      // A-stop disables; e-stop latches.
      sendControl({ enabled: true, mode: 'autonomous', astop: true }, 10);
      await waitFor('A-stop disables', () => !robot.state.enabled);
      sendControl({ enabled: false, estop: true, mode: 'teleop' }, 100);
      await waitFor('e-stopped', () => robot.state.estop && ds.state.estop);
      // Status to the FMS: team, comms, the comms tag.
      await waitFor('status packets', () => status.length >= 3);
      const last = status.at(-1) as DsToFms;
      expect(last).toMatchObject({ teamNumber: 254, status: { robotComms: true, estop: true } });
      expect(last.tags[0]).toMatchObject({ type: 'commsMetrics' });
      expect((last.tags[0] as { sentPackets: number }).sentPackets).toBeGreaterThan(0);
      await waitFor(
        'a keepalive within 1.5 s',
        () => fromDs.some((f) => f.type === 'dsKeepalive'),
        1500,
      );
    } finally {
      await fms.close();
      await close();
      fmsTcp.close();
      fmsUdp.close();
    }
  });
});
