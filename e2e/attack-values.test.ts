// Values JSON cannot carry, from a peer on the DS ports: CAN utilization NaN, +Infinity and -0 in
// a real reply layout on 1166. Every browser keeps working: the events arrive (the value as null,
// "missing"), every message still matches the wire schema (wsClient parses each strictly), a new
// client's snapshot parses, and ordinary data keeps flowing after them.
import { createSocket } from 'node:dgram';
import { fromHex } from '@frc-sim/proto';
import { afterEach, describe, expect, it } from 'vitest';
import { startServer, wsClient } from './server-support.js';
import { waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

/** A RIO -> DS reply with a CAN tag whose utilization float is `f32hex`. */
const reply = (sequence: number, f32hex: string) =>
  fromHex(`${sequence.toString(16).padStart(4, '0')}0100310c38000f0e${f32hex}0000000000000001f280`);

describe('non-finite values from a peer', () => {
  it('NaN, Infinity and -0 reach every client as missing values; no batch or snapshot is lost', async () => {
    const server = await startServer();
    cleanups.push(() => server.close());
    const first = await wsClient(server.url);
    cleanups.push(first.close);
    const udp = createSocket('udp4');
    cleanups.push(() => {
      udp.close();
    });
    const port = server.dsPorts.bound.status as number;
    const floats = ['7fc00000', '7f800000', '80000000', 'ffc00001', '3f000000'];
    for (const [i, f] of floats.entries()) udp.send(reply(100 + i, f), port, '127.0.0.1');
    await waitFor(
      'five CAN diagnostics',
      () => first.events.filter((e) => e.kind === 'diagnostics').length >= 5,
    );
    const can = first.events
      .filter((e) => e.kind === 'diagnostics')
      .map((e) => (e.kind === 'diagnostics' ? e.canUtilization : undefined));
    // NaN, +Infinity, a NaN with payload bits: missing (null). -0 and 0.5 are numbers (percent).
    expect(can.slice(0, 5)).toEqual([null, null, 0, null, 50]);
    expect(first.events.filter((e) => e.kind === 'sample').map((e) => e.sequence)).toEqual([
      100, 101, 102, 103, 104,
    ]);
    // A browser that connects now gets a snapshot that matches the schema (wsClient parses it).
    const second = await wsClient(server.url);
    cleanups.push(second.close);
    await waitFor('a snapshot', () => second.messages[0]);
    expect(second.messages[0].type).toBe('snapshot');
    udp.send(reply(200, '3f800000'), port, '127.0.0.1');
    await waitFor('data after them', () =>
      second.events.some((e) => e.kind === 'diagnostics' && e.canUtilization === 100),
    );
    expect(server.hub.metrics.source('ds-ports').decodeErrors).toBe(0);
  });
});
