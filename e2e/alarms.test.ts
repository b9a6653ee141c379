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
  // Rising edges of the brownout flag as the samples carry them (what the old count was).
  let flickers = 0;
  let was = false;
  server.hub.subscribe((e) => {
    if (e.kind !== 'sample') return;
    if (e.brownout && !was) flickers++;
    was = e.brownout;
  });
  return { latched, store, flickers: () => flickers };
}

describe('alarms in scenario runs', () => {
  it('brownout: hard driving on a tired battery latches BROWNOUT (once per sag) and the battery alarm', async () => {
    const { latched, store, flickers } = await run('brownout', true);
    await waitFor('brownout latched', () => latched().includes('brownout'), 10_000);
    expect(latched()).toContain('battery-critical');
    // A few seconds of flicker: many rising edges of the flag, far fewer sags; the alarm counts
    // sags, each a moment with its length and lowest voltage once it is over.
    await waitFor('the flag flickering', () => flickers() >= 10, 15_000);
    const sags = store.timeline.moments.filter((m) => m.kind === 'brownout');
    const alarm = store.state.alarms.find((a) => a.kind === 'brownout');
    console.log(`brownout scenario: ${flickers()} rising edges of the flag, ${sags.length} sag(s)`);
    expect(alarm?.count).toBe(sags.length);
    expect(sags.length).toBeLessThan(flickers());
    expect(alarm?.firstT).toBe(sags[0].t);
    for (const m of sags.filter((x) => x.endT !== undefined))
      expect(m.label).toMatch(/^BROWNOUT \d+\.\d s, lowest \d+\.\d\d V$/);
  }, 30_000);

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
