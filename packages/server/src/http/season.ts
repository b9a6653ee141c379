// The Season view's API (issue 21): GET /api/season/status (the index's progress), /api/season/logs
// (the logs rows; filters and the sort as query parameters, never SQL), /api/season/console?q=
// (every log's console lines that hold the words), POST /api/season/battery (a row's battery
// label). The log itself opens through /api/season/replay (api.ts), by an indexed path only.
import type { FastifyInstance } from 'fastify';
import { type SeasonColumn, type SeasonService, seasonColumns } from '../season/season-service.js';

const off = { error: 'no season index: start with --logs DIR (and without --season=false)' };

export async function seasonRoutes(
  app: FastifyInstance,
  options: { season: SeasonService | null },
): Promise<void> {
  const { season } = options;
  app.get('/api/season/status', async (_request, reply) =>
    season ? season.status : reply.code(404).send(off),
  );
  app.get<{ Querystring: { q?: string; event?: string; sort?: string; desc?: string } }>(
    '/api/season/logs',
    async (request, reply) => {
      if (!season) return reply.code(404).send(off);
      const { q, event, sort, desc } = request.query;
      if (sort !== undefined && !seasonColumns.includes(sort as SeasonColumn))
        return reply.code(400).send({ error: `sort: one of ${seasonColumns.join(', ')}` });
      if ((q?.length ?? 0) > 200 || (event?.length ?? 0) > 200)
        return reply.code(400).send({ error: 'q and event: at most 200 characters' });
      return {
        status: season.status,
        logs: await season.logs({ q, event, sort: sort as SeasonColumn, desc: desc === '1' }),
      };
    },
  );
  app.get<{ Querystring: { q?: string } }>('/api/season/console', async (request, reply) => {
    if (!season) return reply.code(404).send(off);
    const q = request.query.q ?? '';
    if (q.length > 200) return reply.code(400).send({ error: 'q: at most 200 characters' });
    return { lines: await season.console(q) };
  });
  app.post<{ Body: { path?: unknown; battery?: unknown } }>(
    '/api/season/battery',
    async (request, reply) => {
      if (!season) return reply.code(404).send(off);
      const { path, battery } = request.body ?? {};
      if (typeof path !== 'string' || (battery !== null && typeof battery !== 'string'))
        return reply
          .code(400)
          .send({ error: 'a JSON body { "path": "...", "battery": "B7" or null }' });
      if (typeof battery === 'string' && battery.length > 40)
        return reply.code(400).send({ error: 'battery: a label of at most 40 characters' });
      if (!(await season.setBattery(path, battery === '' ? null : battery)))
        return reply.code(404).send({ error: 'no such log in the season index' });
      return { path, battery: battery === '' ? null : battery };
    },
  );
}
