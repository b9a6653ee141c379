// The practice field's roster (--stations 254=blue2): a listed team gets its station, a team not
// on it waits (no squatting an empty station), and a team's second DS takes over its station once
// the first has gone quiet for 2 s (on the field's injected clock), never a second one; while
// the first is live, a claim from another address is told "waiting" and closed. Spoken as bytes on TCP 1750: team number `00 03 18 00 fe` (254), answers
// `00 03 19 04 00` (blue 2, good) and `00 03 19 00 02` (waiting); the new handshake's waiting is
// `00 06 1f 00 02 00 00 00` on a connection read until the DS leaves, never upgraded.
import { connect, type Socket } from 'node:net';
import { encodeDsToFmsFrame, toHex } from '@frc-sim/proto';
import { FmsSource, Hub } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

/**
 * A DS that names its team (the classic 0x18, or `hello` for the new handshake's 0x1e) and keeps
 * what the field answers, as hex; `say` sends a frame again on the same connection.
 */
async function join(port: number, team: number, localAddress = '127.0.0.1', hello = false) {
  const socket: Socket = connect({ port, host: '127.0.0.1', localAddress });
  socket.on('error', () => {});
  let heard = '';
  let closed = false;
  socket.on('data', (d) => {
    heard += toHex(new Uint8Array(d));
  });
  socket.on('close', () => {
    closed = true;
  });
  await new Promise<void>((r) => socket.once('connect', () => r()));
  const frame = encodeDsToFmsFrame(
    hello
      ? { type: 'dsHello', udpPort: 1121, flags: 0, teamNumber: team }
      : { type: 'teamNumber', teamNumber: team },
  );
  socket.write(frame);
  cleanups.push(() => {
    socket.destroy();
  });
  return { heard: () => heard, closed: () => closed, say: () => socket.write(frame) };
}

describe('the field roster', () => {
  it('places listed teams, makes others wait, and gives a team one station only', async () => {
    expect(toHex(encodeDsToFmsFrame({ type: 'teamNumber', teamNumber: 254 }))).toBe('00031800fe');
    const hub = new Hub();
    let now = 1_000_000;
    const fms = new FmsSource({
      tcpPort: 0,
      udpPort: 0,
      eventCode: 'CC',
      teams: { 254: 'blue2' },
      now: () => now,
    });
    await fms.start(hub);
    cleanups.push(() => fms.stop());
    const port = fms.bound.tcp as number;
    const first = await join(port, 254);
    await waitFor('blue 2, good', () => first.heard().startsWith('0003190400'));
    const stranger = await join(port, 999);
    await waitFor('waiting', () => stranger.heard().startsWith('0003190002'));
    expect(fms.state().stations.find((s) => s.teamNumber === 999)).toBeUndefined();
    // While the first is live (it spoke 1.9 s ago), a claim from another address is refused and
    // closed (from the holder's own address it would be its DS redialing, taken at once).
    now += 1900;
    const early = await join(port, 254, '127.0.0.3');
    await waitFor('refused: waiting, closed', () => early.closed());
    expect(early.heard()).toBe('0003190002');
    expect(first.closed()).toBe(false);
    // Quiet for 2 s: 254's second DS takes blue 2 over; the first connection is closed; 254
    // holds one station.
    now += 100;
    const second = await join(port, 254);
    await waitFor('blue 2 again', () => second.heard().startsWith('0003190400'));
    await waitFor('the first closed', () => first.closed());
    expect(
      fms
        .state()
        .stations.filter((s) => s.teamNumber === 254)
        .map((s) => s.station),
    ).toEqual(['blue2']);
  });

  it('without a roster a DS takes the first free station, and a reconnecting team keeps its own', async () => {
    const hub = new Hub();
    let now = 1_000_000;
    const fms = new FmsSource({ tcpPort: 0, udpPort: 0, eventCode: 'CC', now: () => now });
    await fms.start(hub);
    cleanups.push(() => fms.stop());
    const port = fms.bound.tcp as number;
    const a = await join(port, 1);
    await waitFor('red 1', () => a.heard().startsWith('0003190000'));
    const b = await join(port, 2);
    await waitFor('red 2', () => b.heard().startsWith('0003190100'));
    now += 2000; // team 1's first DS has gone quiet
    const a2 = await join(port, 1);
    await waitFor('red 1 again', () => a2.heard().startsWith('0003190000'));
    expect(fms.state().stations.filter((s) => s.teamNumber === 1)).toHaveLength(1);
  });

  it('a roster address binding: a claim from elsewhere is refused, one from there takes over at once', async () => {
    const hub = new Hub();
    const fms = new FmsSource({
      tcpPort: 0,
      udpPort: 0,
      eventCode: 'CC',
      teams: { 254: 'blue2' },
      addresses: { 254: '127.0.0.2' },
    });
    await fms.start(hub);
    cleanups.push(() => fms.stop());
    const port = fms.bound.tcp as number;
    const elsewhere = await join(port, 254, '127.0.0.1');
    await waitFor('refused and closed', () => elsewhere.closed());
    expect(elsewhere.heard()).toBe('0003190002');
    const bound = await join(port, 254, '127.0.0.2');
    await waitFor('blue 2, good', () => bound.heard().startsWith('0003190400'));
    // The bound address again, while the first is live: it takes the station at once.
    const again = await join(port, 254, '127.0.0.2');
    await waitFor('blue 2 again', () => again.heard().startsWith('0003190400'));
    await waitFor('the first closed', () => bound.closed());
    expect(fms.addresses()).toEqual({ 254: '127.0.0.2' });
  });

  it('a new-handshake DS not on the roster: 00 06 1f 00 02 00 00 00, then read and never upgraded', async () => {
    const fms = new FmsSource({ tcpPort: 0, udpPort: 0, eventCode: 'CC', teams: { 254: 'blue2' } });
    await fms.start(new Hub());
    cleanups.push(() => fms.stop());
    const ds = await join(fms.bound.tcp as number, 1678, '127.0.0.1', true);
    await waitFor('waiting', () => ds.heard() === '00061f0002000000');
    // Now on the roster: this connection still is not upgraded, however often it says hello;
    // the field keeps reading it (past the 2 s a silent connection gets) until the DS leaves.
    expect(fms.assignTeam(1678, 'red3')).toBeNull();
    ds.say();
    await new Promise((r) => setTimeout(r, 2500));
    expect([ds.heard(), ds.closed()]).toEqual(['00061f0002000000', false]);
    expect(fms.state().stations.find((x) => x.station === 'red3')?.teamNumber ?? null).not.toBe(
      1678,
    );
  });
});
