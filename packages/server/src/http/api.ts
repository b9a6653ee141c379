// GET /api/health, /api/metrics, /api/logs, /api/logs/:name: one plugin, no sibling access.
import { readDsevents, readDslog, readWpilog } from '@frc-sim/proto';
import type { FastifyInstance, FastifyReply } from 'fastify';
import type { Hub } from '../hub/hub.js';
import { replayEvents, replayWpilogEvents, wpilogReplayInfo } from '../sources/replay.js';
import { LogFolder, publicError } from './log-folder.js';
import { MAX_ACTIVE_REPLAYS, replaySlot, replayStream } from './replay-stream.js';

/** An uploaded pair as base64 JSON: a 2-hour .dslog (~16 MB) with its .dsevents fits. */
const MAX_REPLAY_BODY_BYTES = 32 << 20;

export interface ApiOptions {
  hub: Hub;
  sources: () => { name: string; observer?: { recent: unknown } }[];
  logsDir: string | null;
  startedAt: number;
  limits: Record<string, number>;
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
    limits: options.limits,
    memory: { rssBytes: process.memoryUsage.rss(), heapUsedBytes: process.memoryUsage().heapUsed },
  }));

  const folder = options.logsDir ? new LogFolder(options.logsDir) : null;
  const noFolder = { error: 'no log folder: start with --logs DIR' };

  app.get('/api/logs', async (_request, reply) => {
    // No folder is an empty list, not an error: the dashboard's Logs view says how to set one.
    if (!folder) return { folder: null, logs: [] };
    try {
      return { folder: folder.label, logs: await folder.list() };
    } catch (error) {
      return reply.code(503).send({ error: publicError(error) });
    }
  });

  /** Sends a replay in pieces, or 503 when enough are being sent already. */
  const sendReplay = (reply: FastifyReply, dslog: Uint8Array, dsevents: Uint8Array | null) => {
    const slot = replaySlot();
    if (!slot)
      return reply.code(503).send({ error: `busy: ${MAX_ACTIVE_REPLAYS} replays are being sent` });
    try {
      const log = readDslog(dslog);
      const events = dsevents ? readDsevents(dsevents) : null;
      return reply
        .type('application/json')
        .send(
          replayStream(
            { start: log.startIso, problems: log.problems },
            replayEvents(log, events),
            slot.release,
          ),
        );
    } catch (error) {
      slot.release();
      return reply.code(400).send({ error: publicError(error) });
    }
  };

  /** A FIRST DS .wpilog, replayed the same way (its clock from systemTime, else its file time). */
  const sendWpilog = (reply: FastifyReply, bytes: Uint8Array, fileUnixMs: number) => {
    const slot = replaySlot();
    if (!slot)
      return reply.code(503).send({ error: `busy: ${MAX_ACTIVE_REPLAYS} replays are being sent` });
    try {
      const log = readWpilog(bytes);
      const info = wpilogReplayInfo(log, fileUnixMs);
      const head = {
        start: new Date(info.startUnixMs).toISOString(),
        problems: log.problems,
        clock: info.clock,
        missingSchemas: info.missingSchemas,
      };
      return reply
        .type('application/json')
        .send(replayStream(head, replayWpilogEvents(log, fileUnixMs), slot.release));
    } catch (error) {
      slot.release();
      return reply.code(400).send({ error: publicError(error) });
    }
  };

  // The same events the live stream carries, for a log pair of the folder (by its base name),
  // or for a .wpilog of the folder (by its whole name).
  app.get<{ Params: { base: string } }>('/api/replay/:base', async (request, reply) => {
    if (!folder) return reply.code(404).send(noFolder);
    const base = request.params.base;
    try {
      if (base.endsWith('.wpilog')) {
        const file = await folder.readWithTime(base);
        if (!file) return reply.code(404).send({ error: 'no such log in the folder' });
        return sendWpilog(reply, file.bytes, file.mtimeMs);
      }
      const dslog = await folder.read(`${base}.dslog`);
      if (!dslog) return reply.code(404).send({ error: 'no such log in the folder' });
      return sendReplay(reply, dslog, await folder.read(`${base}.dsevents`).catch(() => null));
    } catch (error) {
      return reply.code(400).send({ error: publicError(error) });
    }
  });

  // An uploaded pair, as base64 in JSON ({ dslog, dsevents? }), or a FIRST DS log ({ wpilog }):
  // the same events.
  app.post<{ Body: { dslog?: unknown; dsevents?: unknown; wpilog?: unknown } }>(
    '/api/replay',
    { bodyLimit: MAX_REPLAY_BODY_BYTES },
    async (request, reply) => {
      const { dslog, dsevents, wpilog } = request.body ?? {};
      const bytes = (text: string) => new Uint8Array(Buffer.from(text, 'base64'));
      if (typeof wpilog === 'string' && dslog === undefined && dsevents === undefined)
        return sendWpilog(reply, bytes(wpilog), Date.now());
      if (typeof dslog !== 'string' || (dsevents !== undefined && typeof dsevents !== 'string')) {
        return reply.code(400).send({
          error: 'send { "dslog": base64, "dsevents": base64 (optional) } or { "wpilog": base64 }',
        });
      }
      return sendReplay(reply, bytes(dslog), typeof dsevents === 'string' ? bytes(dsevents) : null);
    },
  );

  app.get<{ Params: { name: string } }>('/api/logs/:name', async (request, reply) => {
    if (!folder) return reply.code(404).send(noFolder);
    // Only a file the folder lists, by its own name: no paths, no device names.
    try {
      const bytes = await folder.read(request.params.name);
      if (!bytes) return reply.code(404).send({ error: 'no such log in the folder' });
      return reply
        .type('application/octet-stream')
        .send(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength));
    } catch (error) {
      return reply.code(400).send({ error: publicError(error) });
    }
  });
}
