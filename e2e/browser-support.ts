// Driving Debian's Chromium over the DevTools protocol, for the browser test and bench/dashboard:
// no Playwright, no downloaded browser. Chromium runs headless with a throwaway profile.
import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import WebSocket from 'ws';
import { external } from '../packages/proto/src/test-support/external.js';
import { freeDsPortFlags } from './server-support.js';
import { sleep, waitFor } from './support.js';

const root = join(import.meta.dirname, '..');
export const chromium = external.chromium.available ? external.chromium.path : undefined;
export const artifacts = join(root, 'e2e', 'artifacts');
const children: ChildProcess[] = [];
const dirs: string[] = [];
/** Kills every process started here and removes the profiles. */
export async function stopAll(): Promise<void> {
  // Chromium's helpers are in its process group: kill the group, then remove its profile.
  for (const c of children) {
    try {
      process.kill(-(c.pid as number), 'SIGKILL');
    } catch {
      c.kill('SIGKILL');
    }
  }
  await Promise.all(
    children.map((c) =>
      c.exitCode === null && c.signalCode === null ? new Promise((r) => c.once('exit', r)) : null,
    ),
  );
  await sleep(300);
  for (const d of dirs) rmSync(d, { recursive: true, force: true, maxRetries: 5, retryDelay: 200 });
  children.length = 0;
  dirs.length = 0;
}

/** A minimal DevTools protocol client: commands by id, events by name. */
export class Cdp {
  private id = 0;
  private readonly pending = new Map<
    number,
    (v: { result?: unknown; error?: { message: string } }) => void
  >();
  readonly events: { method: string; params: Record<string, unknown> }[] = [];
  constructor(private readonly ws: WebSocket) {
    ws.on('message', (data) => {
      const m = JSON.parse(String(data));
      if (m.id !== undefined) this.pending.get(m.id)?.(m);
      else this.events.push(m);
    });
  }
  static async open(url: string): Promise<Cdp> {
    const ws = new WebSocket(url);
    await new Promise<void>((r, j) => {
      ws.once('open', () => r());
      ws.once('error', j);
    });
    return new Cdp(ws);
  }
  send<T = Record<string, unknown>>(
    method: string,
    params: Record<string, unknown> = {},
  ): Promise<T> {
    const id = ++this.id;
    this.ws.send(JSON.stringify({ id, method, params }));
    return new Promise((resolve, reject) => {
      this.pending.set(id, (m) =>
        m.error ? reject(new Error(`${method}: ${m.error.message}`)) : resolve(m.result as T),
      );
    });
  }
  /** Sets the files of the page's file input (what a user picking them does). */
  async pickFiles(selector: string, files: string[]): Promise<void> {
    const { root } = await this.send<{ root: { nodeId: number } }>('DOM.getDocument');
    const { nodeId } = await this.send<{ nodeId: number }>('DOM.querySelector', {
      nodeId: root.nodeId,
      selector,
    });
    await this.send('DOM.setFileInputFiles', { nodeId, files });
  }
  async evaluate<T>(expression: string): Promise<T> {
    const r = await this.send<{ result: { value: T } }>('Runtime.evaluate', {
      expression,
      returnByValue: true,
      awaitPromise: true,
    });
    return r.result.value;
  }
  close(): void {
    this.ws.close();
  }
}

/** frc-dashboard on free ports: with --demo unless `demo` is false (then `extra` names a source). */
export async function startDashboard(
  extra: string[] = [],
  demo = true,
): Promise<{ url: string; pid: number }> {
  const bin = join(root, 'packages', 'server', 'dist', 'main.js');
  const args = [bin, ...(demo ? ['--demo'] : []), ...extra, ...freeDsPortFlags];
  const child = spawn(process.execPath, args, {
    stdio: ['ignore', 'pipe', 'inherit'],
    detached: true,
  });
  children.push(child);
  let out = '';
  child.stdout?.on('data', (d) => {
    out += d;
  });
  const port = await waitFor(
    'frc-dashboard listening',
    () => /127\.0\.0\.1:(\d+) \(WebSocket/.exec(out)?.[1],
    15_000,
  );
  return { url: `http://127.0.0.1:${port}`, pid: child.pid as number };
}

export async function startChromium(): Promise<Cdp> {
  const profile = mkdtempSync(join(tmpdir(), 'frc-chromium-'));
  dirs.push(profile);
  const child = spawn(
    chromium as string,
    [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--disable-quic',
      '--no-first-run',
      `--user-data-dir=${profile}`,
      '--remote-debugging-port=0',
      '--window-size=1280,900',
      'about:blank',
    ],
    { stdio: 'ignore', detached: true },
  );
  children.push(child);
  const active = join(profile, 'DevToolsActivePort');
  const [port] = await waitFor(
    'DevToolsActivePort',
    () => existsSync(active) && readFileSync(active, 'utf8').split('\n').filter(Boolean),
    20_000,
  );
  const list = (await (await fetch(`http://127.0.0.1:${port}/json/list`)).json()) as {
    type: string;
    webSocketDebuggerUrl: string;
  }[];
  const page = list.find((t) => t.type === 'page') as { webSocketDebuggerUrl: string };
  return Cdp.open(page.webSocketDebuggerUrl);
}
