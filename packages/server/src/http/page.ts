// GET /: the built dashboard once it exists (packages/dashboard/dist); until then a page that
// says so and points at the live API, rather than pretending.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { FastifyInstance } from 'fastify';

export async function pageRoutes(
  app: FastifyInstance,
  options: { dashboardDir: string },
): Promise<void> {
  app.get('/', async (_request, reply) => {
    const html = await readFile(join(options.dashboardDir, 'index.html'), 'utf8').catch(() => null);
    if (html) return reply.type('text/html').send(html);
    return reply
      .type('text/html')
      .send(
        '<!doctype html><meta charset="utf-8"><title>frc-dashboard</title><h1>frc-dashboard</h1><p>The server is running. The browser dashboard is not built yet (packages/dashboard); live data is on the WebSocket <code>/ws</code>, state on <a href="/api/health">/api/health</a> and <a href="/api/metrics">/api/metrics</a>.</p>',
      );
  });
}
