// GET / and its assets: the built dashboard (packages/server/dashboard, written by vite). Without
// a build, / says so and points at the live API, rather than pretending. The per-run token
// reaches a browser the Jupyter way (docs/security.md): GET /?token=T with the right token sets
// an HttpOnly, SameSite=Strict cookie and redirects to /; a page carries the token in a meta tag
// (for its control buttons) only for a request with that cookie, never for one that merely
// names an allowed Host.
import { existsSync, readFileSync } from 'node:fs';
import fastifyStatic from '@fastify/static';
import type { FastifyInstance, FastifyReply, FastifyRequest } from 'fastify';
import { type Access, isToken, TOKEN_COOKIE, tokenProof } from './guard.js';

const notBuilt =
  '<!doctype html><meta charset="utf-8"><title>frc-dashboard</title><h1>frc-dashboard</h1><p>The server is running, but the browser dashboard is not built (npm run build -w @frc-sim/dashboard); live data is on the WebSocket <code>/ws</code>, state on <a href="/api/health">/api/health</a> and <a href="/api/metrics">/api/metrics</a>.</p>';

const wrongToken =
  '<!doctype html><meta charset="utf-8"><title>frc-dashboard</title><p>That token is not this run&#39;s: open the address the server printed when it last started.</p>';

export async function pageRoutes(
  app: FastifyInstance,
  options: { dashboardDir: string; access: Access },
): Promise<void> {
  const { access } = options;
  const index = `${options.dashboardDir}/index.html`;
  const built = Boolean(options.dashboardDir) && existsSync(index);
  const page = built ? readFileSync(index, 'utf8') : notBuilt;
  const withToken =
    access.token && built
      ? page.replace('<head>', `<head><meta name="frc-control-token" content="${access.token}">`)
      : page;
  const sendPage = async (
    request: FastifyRequest<{ Querystring: { token?: string } }>,
    reply: FastifyReply,
  ) => {
    const given = request.query.token;
    if (given !== undefined) {
      // The printed URL: the right token becomes this browser's cookie, and the address bar
      // loses it (a redirect, so it stays out of history and of any Referer).
      if (!isToken(access, given)) return reply.code(403).type('text/html').send(wrongToken);
      return reply
        .header('set-cookie', `${TOKEN_COOKIE}=${given}; HttpOnly; SameSite=Strict; Path=/`)
        .redirect('/', 303);
    }
    // The token goes only to the page of a browser that proved it has it (its cookie), and only
    // when there is control to use it for.
    const give = access.control && tokenProof(access, request) !== null;
    return reply
      .type('text/html')
      .header('cache-control', 'no-store')
      .send(give ? withToken : page);
  };
  app.get('/', sendPage);
  app.get('/index.html', sendPage);
  if (!built) return;
  await app.register(fastifyStatic, {
    root: options.dashboardDir,
    index: false,
    allowedPath: (path) => path !== '/index.html',
  });
}
