// The DS's field link after a "waiting" answer and across matches, over real loopback sockets,
// against a stand-in FMS that speaks exact bytes (WIRE-NOTES; the faults seen on a real FMS):
// - `00 03 19 00 02` (station info: byte 0, status waiting) means "no station": nothing then tells
//   the robot it is at Red 1; the DS redials at least 2 s later, not every 250 ms;
// - the new handshake's `00 06 1f 00 02 00 00 00` (team 0: no station yet) and `... 01 ...` (wrong
//   station) on a connection the field then only reads: the DS closes it and redials 2 s later in
//   the same handshake, and joins when a later dial gets its station;
// - game data `00 03 1c 01 52` ("R") lasts one match: cleared on a new FMS connection and when
//   the field says the match is over (waiting), so match 2 never starts with match 1's data.
import { createServer, type Socket } from 'node:net';
import { FmsLink } from '@frc-sim/ds-sim';
import { encodeFmsToDsFrame, fromHex, toHex } from '@frc-sim/proto';
import { FmsSource, Hub } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { robotAndDs, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

const WAITING = '0003190002';
/** The new handshake's answers when the field has no station for the DS: team 0, flags 0. */
const NEW_WAITING = '00061f0002000000';
const NEW_WRONG_STATION = '00061f0001000000';
/** Blue 2 (station byte 4), good, flags 1, team 254 (0x00fe). */
const NEW_BLUE2 = '00061f04000100fe';
const GAME_DATA_R = '00031c0152';

/** A stand-in FMS on a free port: every connection runs `onConnect`; dial times are kept. */
async function fakeFms(onConnect: (socket: Socket, dial: number) => void) {
  const dials: number[] = [];
  const sockets: Socket[] = [];
  const server = createServer((socket) => {
    dials.push(performance.now());
    sockets.push(socket);
    socket.on('error', () => {});
    onConnect(socket, dials.length);
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', () => r()));
  cleanups.push(() => {
    for (const s of sockets) s.destroy();
    server.close();
  });
  return { port: (server.address() as { port: number }).port, dials, sockets };
}

async function dsOnField(fmsPort: number, protocol: 'classic' | 'new' = 'classic') {
  const pair = await robotAndDs({}, { teamNumber: 254, alliance: { color: 'blue', position: 2 } });
  cleanups.push(pair.close);
  const link = new FmsLink(pair.ds, {
    fms: '127.0.0.1',
    tcpPort: fmsPort,
    udpPort: 9,
    controlPort: 0,
    protocol,
  });
  await link.start();
  cleanups.push(() => link.close());
  return { ...pair, link };
}

describe('the field link', () => {
  it('the bytes are what the field sends', () => {
    expect(toHex(encodeFmsToDsFrame({ type: 'gameData', gameData: 'R' }))).toBe(GAME_DATA_R);
    const red1 = { color: 'red', position: 1 } as const;
    expect(
      toHex(
        encodeFmsToDsFrame({
          type: 'stationAssignment',
          alliance: red1,
          stationStatus: 'waiting',
          flags: 0,
          teamNumber: 0,
        }),
      ),
    ).toBe(NEW_WAITING);
  });

  it("a scrimmage: a new-handshake DS dials before its team is on frc-dashboard's field, waits, and joins once it is", async () => {
    const hub = new Hub();
    const field = new FmsSource({
      tcpPort: 0,
      udpPort: 0,
      eventCode: 'SCRIM',
      teams: { 254: 'blue2' },
    });
    await field.start(hub);
    cleanups.push(() => field.stop());
    const pair = await robotAndDs({}, { teamNumber: 1678 });
    cleanups.push(pair.close);
    const link = new FmsLink(pair.ds, {
      fms: '127.0.0.1',
      tcpPort: field.bound.tcp as number,
      udpPort: field.bound.udp as number,
      controlPort: 0,
      protocol: 'new',
    });
    await link.start();
    cleanups.push(() => link.close());
    await waitFor('waiting', () => link.state.stationStatus === 'waiting', 5000);
    expect(field.state().stations.some((s) => s.teamNumber === 1678)).toBe(false);
    // The field schedules 1678 at red 3: the DS's next dial (2 s on) gets it, in the new handshake.
    expect(field.assignTeam(1678, 'red3')).toBeNull();
    await waitFor('red 3', () => link.state.stationStatus === 'good', 10_000);
    expect(pair.ds.state.alliance).toEqual({ color: 'red', position: 3 });
    expect(link.state.protocol).toBe('new');
    expect(field.state().stations.find((s) => s.station === 'red3')?.teamNumber).toBe(1678);
  }, 20_000);

  it(`after ${WAITING} nothing tells the robot it is at Red 1, and dials are at least 2 s apart`, async () => {
    const fms = await fakeFms((socket) => socket.write(fromHex(WAITING)));
    const { ds } = await dsOnField(fms.port);
    const alliances = new Set<string>();
    ds.on('sent', (bytes) => alliances.add(toHex(bytes.subarray(5, 6))));
    await waitFor('three dials', () => fms.dials.length >= 3, 8000);
    const gaps = fms.dials.slice(1).map((t, i) => t - fms.dials[i]);
    expect(Math.min(...gaps)).toBeGreaterThanOrEqual(1900);
    expect(ds.state.alliance).toEqual({ color: 'blue', position: 2 });
    // The station byte of every control packet was blue 2 (4), never red 1 (0).
    expect([...alliances]).toEqual(['04']);
  }, 15_000);

  for (const [answer, what] of [
    [NEW_WAITING, 'waiting'],
    [NEW_WRONG_STATION, 'wrong station'],
  ])
    it(`the new handshake: after ${answer} (${what}) the DS closes, redials 2 s later in the same handshake, and joins when it gets a station`, async () => {
      // A field that only reads a connection it answered so, never upgrades it, never closes it.
      const hellos: string[] = [];
      const fms = await fakeFms((socket, dial) => {
        socket.once('data', (d) => {
          hellos.push(toHex(d.subarray(2, 3)));
          socket.write(fromHex(dial < 3 ? answer : NEW_BLUE2));
        });
      });
      const { ds, link } = await dsOnField(fms.port, 'new');
      await waitFor(
        'the station on the third dial',
        () => link.state.stationStatus === 'good',
        12_000,
      );
      const gaps = fms.dials.slice(1).map((t, i) => t - fms.dials[i]);
      expect(gaps).toHaveLength(2);
      expect(Math.min(...gaps)).toBeGreaterThanOrEqual(1900);
      // Every dial was the DS hello (0x1e), never a fall back to the classic 0x18.
      expect(hellos).toEqual(['1e', '1e', '1e']);
      // The DS left each refused connection itself.
      await waitFor(
        'the refused sockets closed',
        () => fms.sockets.slice(0, 2).every((x) => x.closed),
        5000,
      );
      expect(ds.state.alliance).toEqual({ color: 'blue', position: 2 });
    }, 20_000);

  it(`game data ${GAME_DATA_R} is cleared when the field drops the DS and it connects again`, async () => {
    const fms = await fakeFms((socket, dial) => {
      socket.write(fromHex('0003190400')); // blue 2, good
      if (dial === 1) socket.write(fromHex(GAME_DATA_R)); // only the first match has game data
    });
    const { robot, ds } = await dsOnField(fms.port);
    await waitFor('game data at the robot', () => robot.state.gameData === 'R', 5000);
    fms.sockets[0].destroy(); // between matches the field drops the DS; it dials again
    await waitFor('the second connection', () => fms.dials.length >= 2, 5000);
    await waitFor('game data cleared at the robot', () => robot.state.gameData === '', 5000);
    expect(ds.state.gameData).toBe('');
  }, 15_000);

  it(`game data is cleared when the field answers ${WAITING} (the match is over)`, async () => {
    const fms = await fakeFms((socket) => {
      socket.write(fromHex('0003190400'));
      socket.write(fromHex(GAME_DATA_R));
    });
    const { robot, ds } = await dsOnField(fms.port);
    await waitFor('game data at the robot', () => robot.state.gameData === 'R', 5000);
    fms.sockets[0].write(fromHex(WAITING));
    await waitFor('game data cleared at the robot', () => robot.state.gameData === '', 5000);
    expect(ds.state.gameData).toBe('');
    expect(ds.state.alliance).toEqual({ color: 'blue', position: 2 });
  }, 15_000);
});
