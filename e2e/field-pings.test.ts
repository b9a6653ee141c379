// Issue 14, item 4: the radio and roboRIO pings the field shows are what the DS measured, not
// its robot link copied twice.
import { FmsLink, type Reachability } from '@frc-sim/ds-sim';
import { FmsSource, Hub } from '@frc-sim/server';
import { afterEach, describe, expect, it } from 'vitest';
import { robotAndDs, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

async function stationWith(pings: Reachability | undefined) {
  const fms = new FmsSource({ tcpPort: 0, udpPort: 0, controlEveryMs: 50 });
  await fms.start(new Hub());
  cleanups.push(() => fms.stop());
  const pair = await robotAndDs({}, { teamNumber: 254 });
  cleanups.push(pair.close);
  const link = new FmsLink(pair.ds, {
    fms: '127.0.0.1',
    tcpPort: fms.bound.tcp,
    udpPort: fms.bound.udp,
    protocol: 'new', // names its own control port: no fixed 1121
    controlPort: 0,
    statusEveryMs: 50,
    ...(pings ? { pings } : {}),
  });
  await link.start();
  cleanups.push(() => link.close());
  await waitFor(
    'robot comms at the field',
    () => fms.state().stations.some((s) => s.robotComms),
    8000,
  );
  return () => fms.state().stations.find((s) => s.teamNumber === 254);
}

describe('field pings', () => {
  it('radio unreachable, roboRIO reachable: the field shows exactly that', async () => {
    const station = await stationWith({ radio: () => false, rio: () => true });
    await waitFor('status', () => station()?.rioPing === true);
    expect(station()).toMatchObject({ robotComms: true, radioPing: false, rioPing: true });
  });

  it('no way to measure: not reachable, even with robot comms', async () => {
    const station = await stationWith(undefined);
    await waitFor('status', () => (station()?.sentPackets ?? 0) > 0);
    expect(station()).toMatchObject({ robotComms: true, radioPing: false, rioPing: false });
  });
});
