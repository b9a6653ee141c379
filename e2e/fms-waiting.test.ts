// The DS's field link after a "waiting" answer and across matches, over real loopback sockets,
// against a stand-in FMS that speaks exact bytes (WIRE-NOTES; the faults seen on a real FMS):
// - `00 03 19 00 02` (station info: byte 0, status waiting) means "no station": nothing then tells
//   the robot it is at Red 1; the DS redials at least 2 s later, not every 250 ms;
// - game data `00 03 1c 01 52` ("R") lasts one match: cleared on a new FMS connection and when
//   the field says the match is over (waiting), so match 2 never starts with match 1's data.
import { createServer, type Socket } from 'node:net';
import { FmsLink } from '@frc-sim/ds-sim';
import { encodeFmsToDsFrame, fromHex, toHex } from '@frc-sim/proto';
import { afterEach, describe, expect, it } from 'vitest';
import { robotAndDs, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

const WAITING = '0003190002';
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

async function dsOnField(fmsPort: number) {
  const pair = await robotAndDs({}, { teamNumber: 254, alliance: { color: 'blue', position: 2 } });
  cleanups.push(pair.close);
  const link = new FmsLink(pair.ds, {
    fms: '127.0.0.1',
    tcpPort: fmsPort,
    udpPort: 9,
    controlPort: 0,
  });
  await link.start();
  cleanups.push(() => link.close());
  return { ...pair, link };
}

describe('the field link', () => {
  it('the bytes are what the field sends', () => {
    expect(toHex(encodeFmsToDsFrame({ type: 'gameData', gameData: 'R' }))).toBe(GAME_DATA_R);
  });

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
