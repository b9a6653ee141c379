// Issue 12's alarms in scenario runs: a simulated robot with a fault (frc-sim's scenarios), the DS
// mirroring into a server, the server's events into the dashboard's store as the page receives
// them: each fault latches its alarm.
import { scenarios } from '@frc-sim/rio-sim';
import { afterEach, describe, expect, it } from 'vitest';
import { Store } from '../packages/dashboard/src/store/store.js';
import { mirrorInto, startServer } from './server-support.js';
import { robotAndDs, waitFor } from './support.js';

const cleanups: (() => Promise<void> | void)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

async function run(
  scenario: NonNullable<Parameters<typeof robotAndDs>[0]>['scenario'],
  enable: boolean,
) {
  const server = await startServer();
  cleanups.push(() => server.close());
  const pair = await robotAndDs({ scenario }, {});
  cleanups.push(pair.close);
  const mirror = await mirrorInto(pair.ds, server);
  cleanups.push(() => mirror.close());
  const store = new Store();
  server.hub.subscribe((e) => store.applyEvents([e]));
  if (enable) {
    await waitFor('robot code', () => pair.ds.state.robotCode, 5000);
    pair.ds.enable('teleop');
  }
  const latched = () => store.state.alarms.map((a) => a.kind);
  return { latched };
}

describe('alarms in scenario runs', () => {
  it('brownout: hard driving on a tired battery latches BROWNOUT and the battery alarm', async () => {
    const { latched } = await run('brownout', true);
    await waitFor('brownout latched', () => latched().includes('brownout'), 10_000);
    expect(latched()).toContain('battery-critical');
  }, 20_000);

  it('code-crash: the error and robot code lost latch', async () => {
    const { latched } = await run(
      { ...scenarios['code-crash'], crashAfterSeconds: 1, restartSeconds: 1 },
      false,
    );
    await waitFor(
      'code lost and the error',
      () => latched().includes('code-lost') && latched().includes('ds-error'),
      10_000,
    );
  }, 20_000);

  it('can-faults: bus-off, TX-full rising and a busy bus latch', async () => {
    const { latched } = await run('can-faults', false);
    await waitFor(
      'CAN alarms',
      () =>
        ['can-bus-off', 'can-tx-full', 'can-utilization'].every((k) =>
          latched().includes(k as never),
        ),
      10_000,
    );
  }, 20_000);
});
