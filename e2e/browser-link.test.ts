// The page never looks live when it is not (issue 22, item 2), in Debian's Chromium against
// frc-dashboard --demo: live, the link says "live" and the lights are lit; the server killed
// (SIGKILL) under the open page: within 2 s the link is "down", every light unknown, the battery
// dimmed and a banner says since when; the server back on the same port: live again, no reload.
// Before that, a reload keeps the moments the page had (the server's whole history).
import { join } from 'node:path';
import { afterAll, expect, it } from 'vitest';
import { describeWith, external } from '../packages/proto/src/test-support/external.js';
import { repoRoot } from '../packages/proto/src/test-support/fixtures.js';
import {
  freeTcpPort,
  type KeptProcess,
  spawnKept,
} from '../packages/proto/src/test-support/processes.js';
import { screenshot, setViewport, startChromium, stopAll } from './browser-support.js';
import { waitFor, waitForAsync } from './support.js';

const running: KeptProcess[] = [];
afterAll(async () => {
  for (const p of running) p.child.kill('SIGKILL');
  await stopAll();
});

/** frc-dashboard --demo on `port` (the rest free), up and listening. */
async function dashboard(port: number): Promise<KeptProcess> {
  const p = spawnKept(process.execPath, [
    join(repoRoot, 'packages/server/dist/main.js'),
    '--demo',
    ...['--port', String(port), '--control-port', '0', '--status-port', '0'],
    ...['--dashboard-tcp-port', '0', '--ds-status-port', '1', '--source', 'ni-ds'],
  ]);
  running.push(p);
  await waitFor('listening', () => p.out().includes(`:${port} (WebSocket`), 15_000);
  return p;
}

describeWith([external.chromium])('the page knows when it is not live', () => {
  it('a killed server is "down" within 2 s: lights unknown, a banner; back, it is live again', async () => {
    const port = await freeTcpPort();
    let server = await dashboard(port);
    const cdp = await startChromium();
    await cdp.send('Runtime.enable');
    await cdp.send('Page.enable');
    await setViewport(cdp, 1366, 768);
    await cdp.send('Page.navigate', { url: `http://127.0.0.1:${port}/` });
    const state = () =>
      cdp.evaluate<{
        link: string | null;
        lights: string[];
        banner: string | null;
        battery: string;
      }>(
        `({
          link: document.querySelector('[data-link]')?.dataset.link ?? null,
          lights: [...document.querySelectorAll('.header .light')].map((l) => l.className),
          banner: document.querySelector('[data-testid=stale-banner]')?.textContent ?? null,
          battery: document.querySelector('[data-testid=battery]')?.className ?? '',
        })`,
      );
    // Live, and the demo robot's code up: server, comms and code lit.
    const lit = async () => (await state()).lights.filter((c) => c.includes(' on')).length;
    await waitForAsync('live', async () => (await state()).link === 'live', 15_000);
    await waitForAsync('three lights on', async () => (await lit()) === 3, 15_000);
    expect((await state()).banner).toBeNull();
    // A reload keeps the story: the same first moments (no invented "robot code started" at
    // the reload), from the server's whole history.
    const moments = () =>
      cdp.evaluate<string[]>(
        `[...document.querySelectorAll('[data-testid=events] [data-kind]')].map((b) => b.textContent)`,
      );
    await waitForAsync('a moment', async () => (await moments()).length > 0, 10_000);
    const before = await moments();
    await cdp.send('Page.reload');
    await waitForAsync(
      'live after the reload',
      async () => (await state()).link === 'live',
      15_000,
    );
    await waitForAsync(
      'the moments again',
      async () => (await moments()).length >= before.length,
      10_000,
    );
    const after = await moments();
    expect(after.slice(0, before.length)).toEqual(before);
    const started = (list: string[]) => list.filter((m) => m.includes('robot code started'));
    expect(started(after)).toEqual(started(before)); // none invented at the reload
    // Killed: no close handshake, as when a laptop's server dies.
    server.child.kill('SIGKILL');
    await server.exited;
    const killedAt = Date.now();
    await waitForAsync('down', async () => (await state()).link === 'down', 5000);
    const down = await state();
    // The page's own clock said it within 2 s (the bound is what a drive team may miss).
    expect(Date.now() - killedAt).toBeLessThan(2000 + 250);
    expect(down.lights.slice(1).every((c) => c.includes('unknown'))).toBe(true);
    expect(down.banner).toMatch(/^No connection to frc-dashboard since \d\d:\d\d:\d\d/);
    expect(down.battery).toContain('stale');
    await screenshot(cdp, 'link-down');
    // Back on the same port: the page reconnects (its backoff is at most 5 s) and is live.
    server = await dashboard(port);
    await waitForAsync('live again', async () => (await state()).link === 'live', 15_000);
    expect((await state()).banner).toBeNull();
    cdp.close();
  }, 60_000);
});
