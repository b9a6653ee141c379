// A hostile local process against the practice field's TCP 1750: connections that never name a
// team. At most 12 are held (six stations and six waiting); the rest are refused at once, and
// silent ones are closed after 5 s, each counted; a real DS still joins.
import { connect, type Socket } from 'node:net';
import { FmsLink } from '@frc-sim/ds-sim';
import { FmsSource, Hub } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { robotAndDs, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

describe('the field under attack', () => {
  it('holds at most 12 connections, closes silent ones after 5 s, and a DS still joins', async () => {
    const hub = new Hub();
    const fms = new FmsSource({ tcpPort: 0, udpPort: 0, eventCode: 'CC' });
    await fms.start(hub);
    cleanups.push(() => fms.stop());
    const closed: boolean[] = [];
    const idle: Socket[] = [];
    for (let i = 0; i < 40; i++) {
      const s = connect(fms.bound.tcp as number, '127.0.0.1');
      s.on('error', () => {});
      s.on('close', () => closed.push(true));
      idle.push(s);
    }
    cleanups.push(() => {
      for (const s of idle) s.destroy();
    });
    await waitFor('28 refused', () => closed.length >= 28, 3000);
    expect(closed.length).toBe(28);
    await waitFor('the silent 12 closed', () => closed.length === 40, 8000);
    expect(hub.metrics.source('fms').failures['client-dropped']).toBe(40);
    // A real DS joins once the squatters are gone.
    const pair = await robotAndDs({}, { teamNumber: 254 });
    cleanups.push(pair.close);
    const link = new FmsLink(pair.ds, {
      fms: '127.0.0.1',
      tcpPort: fms.bound.tcp as number,
      udpPort: fms.bound.udp as number,
      controlPort: 0,
    });
    await link.start();
    cleanups.push(() => link.close());
    await waitFor('a station', () => link.state.stationStatus === 'good', 5000);
  }, 20_000);
});
