// GET /api/health, /api/metrics, /api/logs, /api/logs/:name: one plugin, no sibling access.
import { readdir, readFile, stat } from 'node:fs/promises';
import { basename, join } from 'node:path';
import { readDsevents, readDslog } from '@frc-sim/proto';
import type { FastifyInstance } from 'fastify';
import type { Hub } from '../hub/hub.js';
import { logToEvents } from '../sources/replay.js';

export interface ApiOptions {
  hub: Hub;
  sources: () => { name: string; observer?: { recent: unknown } }[];
  logsDir: string | null;
  startedAt: number;
}

export async function apiRoutes(app: FastifyInstance, options: ApiOptions): Promise<void> {
  const { hub } = options;
  app.get('/api/health', async () => ({
    ok: true,
    uptimeSeconds: Math.round((Date.now() - options.startedAt) / 1000),
    sources: options.sources().map((s) => s.name),
    events: hub.lastEventNumber,
  }));

  // The last 100 control packets and replies of each DS-traffic source, hex and decoded.
  app.get('/api/packets', async () =>
    Object.fromEntries(
      options
        .sources()
        .filter((s) => s.observer)
        .map((s) => [s.name, s.observer?.recent]),
    ),
  );

  app.get('/api/metrics', async () => ({
    sources: hub.metrics.toJSON(),
    historySamples: hub.historyLength,
    events: hub.lastEventNumber,
    console: hub.console,
    memory: { rssBytes: process.memoryUsage.rss(), heapUsedBytes: process.memoryUsage().heapUsed },
  }));

  app.get('/api/logs', async () => {
    // No folder is an empty list, not an error: the dashboard's Logs view says how to set one.
    if (!options.logsDir) return { folder: null, logs: [] };
    const names = (await readdir(options.logsDir)).filter((n) => n.endsWith('.dslog')).sort();
    const logs = [];
    for (const name of names) {
      const base = basename(name, '.dslog');
      try {
        const log = readDslog(new Uint8Array(await readFile(join(options.logsDir, name))));
        const events = join(options.logsDir, `${base}.dsevents`);
        const match = (await stat(events).catch(() => null))
          ? (readDsevents(new Uint8Array(await readFile(events))).match ?? null)
          : null;
        logs.push({
          name: base,
          start: log.startIso,
          seconds: +(log.count * 0.02).toFixed(2),
          robot: log.battery.some((v) => !Number.isNaN(v)),
          match,
          problems: log.problems.length,
        });
      } catch (error) {
        logs.push({ name: base, error: (error as Error).message });
      }
    }
    return { folder: options.logsDir, logs };
  });

  // The same events the live stream carries, for a log pair of the folder (by its base name).
  app.get<{ Params: { base: string } }>('/api/replay/:base', async (request, reply) => {
    if (!options.logsDir)
      return reply.code(404).send({ error: 'no log folder: start with --logs DIR' });
    const base = request.params.base;
    if (base !== basename(base)) return reply.code(400).send({ error: 'name a log of the folder' });
    const dslog = await readFile(join(options.logsDir, `${base}.dslog`)).catch(() => null);
    if (!dslog) return reply.code(404).send({ error: `no log named ${base}` });
    const dsevents = await readFile(join(options.logsDir, `${base}.dsevents`)).catch(() => null);
    const log = readDslog(new Uint8Array(dslog));
    return {
      start: log.startIso,
      problems: log.problems,
      events: logToEvents(log, dsevents ? readDsevents(new Uint8Array(dsevents)) : null),
    };
  });

  // An uploaded pair, as base64 in JSON ({ dslog, dsevents? }): the same events.
  app.post<{ Body: { dslog?: unknown; dsevents?: unknown } }>(
    '/api/replay',
    { bodyLimit: 64 << 20 },
    async (request, reply) => {
      const { dslog, dsevents } = request.body ?? {};
      if (typeof dslog !== 'string' || (dsevents !== undefined && typeof dsevents !== 'string')) {
        return reply
          .code(400)
          .send({ error: 'send { "dslog": base64, "dsevents": base64 (optional) }' });
      }
      try {
        const log = readDslog(new Uint8Array(Buffer.from(dslog, 'base64')));
        const events =
          typeof dsevents === 'string'
            ? readDsevents(new Uint8Array(Buffer.from(dsevents, 'base64')))
            : null;
        return { start: log.startIso, problems: log.problems, events: logToEvents(log, events) };
      } catch (error) {
        return reply.code(400).send({ error: (error as Error).message });
      }
    },
  );

  app.get<{ Params: { name: string } }>('/api/logs/:name', async (request, reply) => {
    if (!options.logsDir)
      return reply.code(404).send({ error: 'no log folder: start with --logs DIR' });
    const name = request.params.name;
    // Only a file of the folder, by its own name: no paths.
    if (name !== basename(name) || !/\.(dslog|dsevents)$/.test(name))
      return reply.code(400).send({ error: 'name a .dslog or .dsevents file of the log folder' });
    try {
      const bytes = await readFile(join(options.logsDir, name));
      return reply.type('application/octet-stream').send(bytes);
    } catch {
      return reply.code(404).send({ error: `no log named ${name}` });
    }
  });
}
