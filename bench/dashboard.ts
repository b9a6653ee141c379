// bench/dashboard: the dashboard in headless Chromium against frc-dashboard --demo (50 Hz, PDP),
// at a DS laptop's 1366x768: frames per second, main-thread busy time per second over 20 s per
// view (10 s varied by a third from run to run), JS heap after each minute
// (BENCH_DASHBOARD_MINUTES, default 1; the figure is 10).

import {
  type Cdp,
  setViewport,
  startChromium,
  startDashboard,
  stopAll,
} from '../e2e/browser-support.js';
import { printTable, type Row } from './harness.js';

interface Metrics {
  [name: string]: number;
}

async function metrics(cdp: Cdp): Promise<Metrics> {
  const { metrics: list } = await cdp.send<{ metrics: { name: string; value: number }[] }>(
    'Performance.getMetrics',
  );
  return Object.fromEntries(list.map((m) => [m.name, m.value]));
}

export async function runDashboardBench(): Promise<void> {
  const minutes = Number(process.env.BENCH_DASHBOARD_MINUTES ?? 1);
  const { url } = await startDashboard();
  const cdp: Cdp = await startChromium();
  await cdp.send('Performance.enable', { timeDomain: 'timeTicks' });
  await cdp.send('Page.enable');
  await setViewport(cdp, 1366, 768);
  await cdp.send('Page.navigate', { url });
  await new Promise((r) => setTimeout(r, 5000)); // load, connect, demo robot code starts
  // Frames counted in the page with requestAnimationFrame; busy time from the task durations.
  await cdp.evaluate(
    'window.__frames = 0; (function f() { window.__frames++; requestAnimationFrame(f); })(); 0',
  );
  const rows: Row[] = [];
  for (const view of ['overview', 'power', 'console']) {
    await cdp.evaluate(
      `[...document.querySelectorAll('nav button')].find((b) => b.textContent === ${JSON.stringify(view)}).click()`,
    );
    await new Promise((r) => setTimeout(r, 1000));
    const before = await metrics(cdp);
    const frames0 = await cdp.evaluate<number>('window.__frames');
    const seconds = 20;
    await new Promise((r) => setTimeout(r, seconds * 1000));
    const after = await metrics(cdp);
    const frames1 = await cdp.evaluate<number>('window.__frames');
    const busy = (after.TaskDuration - before.TaskDuration) / seconds;
    rows.push({
      view,
      'rAF/s': +((frames1 - frames0) / seconds).toFixed(1),
      'main-thread busy %': +(busy * 100).toFixed(1),
      'script ms/s': +(((after.ScriptDuration - before.ScriptDuration) / seconds) * 1000).toFixed(
        1,
      ),
      'layout ms/s': +(((after.LayoutDuration - before.LayoutDuration) / seconds) * 1000).toFixed(
        1,
      ),
      'JS heap MiB': +(after.JSHeapUsedSize / 2 ** 20).toFixed(1),
    });
  }
  printTable('dashboard: headless Chromium at 1366x768, demo at 50 Hz (20 s per view)', rows);
  await cdp.evaluate(
    `[...document.querySelectorAll('nav button')].find((b) => b.textContent === 'overview').click()`,
  );
  const heap: Row[] = [];
  for (let m = 1; m <= minutes; m++) {
    await new Promise((r) => setTimeout(r, 60_000));
    await cdp.send('HeapProfiler.collectGarbage').catch(() => undefined);
    const now = await metrics(cdp);
    heap.push({
      minute: m,
      'JS heap MiB': +(now.JSHeapUsedSize / 2 ** 20).toFixed(1),
      nodes: now.Nodes,
    });
  }
  printTable(`dashboard: JS heap on the overview, ${minutes} min`, heap);
  cdp.close();
  await stopAll();
}
