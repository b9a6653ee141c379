// GET / and its assets: the built dashboard (packages/server/dashboard, written by vite). Without a build, / says so
// and points at the live API, rather than pretending.
import { existsSync } from 'node:fs';
import fastifyStatic from '@fastify/static';
import type { FastifyInstance } from 'fastify';

export async function pageRoutes(
  app: FastifyInstance,
  options: { dashboardDir: string },
): Promise<void> {
  if (options.dashboardDir && existsSync(`${options.dashboardDir}/index.html`)) {
    await app.register(fastifyStatic, { root: options.dashboardDir, index: 'index.html' });
    return;
  }
  app.get('/', async (_request, reply) =>
    reply
      .type('text/html')
      .send(
        '<!doctype html><meta charset="utf-8"><title>frc-dashboard</title><h1>frc-dashboard</h1><p>The server is running, but the browser dashboard is not built (npm run build -w @frc-sim/dashboard); live data is on the WebSocket <code>/ws</code>, state on <a href="/api/health">/api/health</a> and <a href="/api/metrics">/api/metrics</a>.</p>',
      ),
  );
}
