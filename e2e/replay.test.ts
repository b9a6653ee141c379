// The replay story: real logs and the real capture through the server give the live path's events.

import { createSocket } from 'node:dgram';
import { connect } from 'node:net';
import { join } from 'node:path';
import { readDsevents, readDslog } from '@frc-sim/proto';
import { buildApp, eventSchema, Hub } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { external, itWith, readCapture } from '../packages/proto/src/test-support/external.js';
import { readFixture, realLogs } from '../packages/proto/src/test-support/fixtures.js';
import { startServer } from './server-support.js';
import { sleep, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

describe('replay', () => {
  it('serves a real log pair of the --logs folder as the live stream events', async () => {
    const hub = new Hub();
    const app = await buildApp({ hub, sources: () => [], logsDir: realLogs });
    cleanups.push(() => app.close());
    const list = (await app.inject({ method: 'GET', url: '/api/logs' })).json();
    expect(list.logs.map((l: { name: string }) => l.name)).toEqual([
      '2022_02_25 21_25_39 Fri',
      '2022_02_27 15_17_59 Sun',
      '2022_02_28 21_49_43 Mon',
      '2022_03_19 12_55_56 Sat',
    ]);
    const r = await app.inject({
      method: 'GET',
      url: `/api/replay/${encodeURIComponent('2022_02_25 21_25_39 Fri')}`,
    });
    expect(r.statusCode).toBe(200);
    const { events } = r.json();
    for (const e of events.slice(0, 500)) eventSchema.parse(e);
    const log = readDslog(readFixture(join(realLogs, '2022_02_25 21_25_39 Fri.dslog')));
    const samples = events.filter((e: { kind: string }) => e.kind === 'sample');
    expect(samples).toHaveLength(log.count);
    expect(samples[0]).toMatchObject({
      battery: 12.0859375,
      tripMs: 17.5,
      enabled: false,
      comms: true,
    });
    expect(samples[1].t - samples[0].t).toBe(20);
    const pdp = events.filter((e: { kind: string }) => e.kind === 'pdp');
    expect(pdp).toHaveLength(log.count);
    expect(pdp[0].currents.slice(0, 3)).toEqual([1.5, 2.0, 2.125]);
    const dsevents = readDsevents(readFixture(join(realLogs, '2022_02_25 21_25_39 Fri.dsevents')));
    const lines = events.filter((e: { kind: string }) => e.kind === 'console');
    expect(lines).toHaveLength(dsevents.records.reduce((n, rec) => n + rec.messages.length, 0));
    expect(
      lines.some((l: { message: string }) => l.message.includes('Robot program starting')),
    ).toBe(true);
    // Only logs the folder lists: a path is simply not one of them.
    expect((await app.inject({ method: 'GET', url: '/api/replay/..%2Fsecret' })).statusCode).toBe(
      404,
    );
    const raw = await app.inject({
      method: 'GET',
      url: `/api/logs/${encodeURIComponent('2022_02_28 21_49_43 Mon.dslog')}`,
    });
    expect(raw.rawPayload.length).toBe(3100);
  });

  itWith([external.capture])(
    "reproduces the real capture's messages when its payloads are replayed into 1164/1166/1741",
    async () => {
      const server = await startServer();
      cleanups.push(() => server.close());
      const b = server.dsPorts.bound;
      const capture = readCapture();
      const control = capture.udp.filter((d) => d.dstPort === 1110).slice(0, 1500);
      const replies = capture.udp.filter((d) => d.dstPort === 1150).slice(0, 1500);
      const samples: number[] = [];
      server.hub.subscribe((e) => {
        if (e.kind === 'sample') samples.push(e.sequence);
      });
      const udp = createSocket('udp4');
      await new Promise<void>((r) => udp.bind(0, '127.0.0.1', () => r()));
      for (let i = 0; i < 1500; i++) {
        udp.send(control[i].payload, b.control as number, '127.0.0.1');
        udp.send(replies[i].payload, b.status as number, '127.0.0.1');
        if (i % 10 === 9) await sleep(2);
      }
      // The DS -> roboRIO TCP stream (descriptors, match info, game data, keepalives) on 1741.
      const stream = capture.tcp.find((s) => s.dstPort === 1740 && s.data.length > 100) as {
        data: Uint8Array;
      };
      const tcp = connect(b.tcp as number, '127.0.0.1');
      await new Promise<void>((r) => tcp.once('connect', () => r()));
      tcp.write(stream.data);
      await waitFor('every reply as a sample', () => samples.length === 1500, 10_000);
      expect(samples).toEqual(replies.map((d) => (d.payload[0] << 8) | d.payload[1]));
      await waitFor('match info from 1741', () => server.hub.snapshot().latest.match);
      expect(server.hub.metrics.source('ds-ports').decodeErrors).toBe(0);
      tcp.destroy();
      udp.close();
    },
  );
});
