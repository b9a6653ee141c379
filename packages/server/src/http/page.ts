// GET / and its assets: the built dashboard (packages/server/dashboard, written by vite). Without
// a build, / says so and points at the live API, rather than pretending. With control on, the
// page carries the per-run token in a meta tag (as Jupyter does): only this origin can read it,
// since every request's Host and Origin are checked (http/guard.ts, docs/security.md).
import { existsSync, readFileSync } from 'node:fs';
import fastifyStatic from '@fastify/static';
import type { FastifyInstance, FastifyReply } from 'fastify';

const notBuilt =
  '<!doctype html><meta charset="utf-8"><title>frc-dashboard</title><h1>frc-dashboard</h1><p>The server is running, but the browser dashboard is not built (npm run build -w @frc-sim/dashboard); live data is on the WebSocket <code>/ws</code>, state on <a href="/api/health">/api/health</a> and <a href="/api/metrics">/api/metrics</a>.</p>';

export async function pageRoutes(
  app: FastifyInstance,
  options: { dashboardDir: string; token: string | null },
): Promise<void> {
  const index = `${options.dashboardDir}/index.html`;
  if (!options.dashboardDir || !existsSync(index)) {
    app.get('/', async (_request, reply) => reply.type('text/html').send(notBuilt));
    return;
  }
  const meta = options.token ? `<meta name="frc-control-token" content="${options.token}">` : '';
  const page = readFileSync(index, 'utf8').replace('<head>', `<head>${meta}`);
  const sendPage = async (_request: unknown, reply: FastifyReply) =>
    reply.type('text/html').header('cache-control', 'no-store').send(page);
  app.get('/', sendPage);
  app.get('/index.html', sendPage);
  await app.register(fastifyStatic, {
    root: options.dashboardDir,
    index: false,
    allowedPath: (path) => path !== '/index.html',
  });
}
