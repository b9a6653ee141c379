// The field API: GET /api/field (stations, phase) and /api/field/roster always; POST start, pause,
// stop, estop/astop/bypass per station and the roster only when
// the server was started with --allow-control, and then only with its token and a JSON body
// (DESIGN: nothing controls a match otherwise; docs/security.md).
import type { FastifyInstance, FastifyReply, FastifyRequest } from 'fastify';
import { type FmsSource, stationNames } from '../sources/fms.js';
import { type Access, requireControl } from './guard.js';

type Request = FastifyRequest;

export async function fieldRoutes(
  app: FastifyInstance,
  options: { field: FmsSource | null; access: Access },
): Promise<void> {
  const { field } = options;
  const onRequest = requireControl(options.access);
  app.get('/api/field', async (_request, reply) =>
    field ? field.state() : reply.code(404).send({ error: 'no field: start with --field' }),
  );
  const control =
    (action: (f: FmsSource) => void) => async (_request: Request, reply: FastifyReply) => {
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      action(field);
      return field.state();
    };
  // Body {} or { "gameData": "LRL" }: this match's game data (sent at teleop start).
  app.post<{ Body: { gameData?: unknown } }>(
    '/api/field/start',
    { onRequest },
    async (request, reply) => {
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      const { gameData } = request.body ?? {};
      if (gameData !== undefined && (typeof gameData !== 'string' || gameData.length > 64))
        return reply.code(400).send({ error: 'gameData: text of at most 64 characters' });
      field.startMatch(gameData);
      return field.state();
    },
  );
  app.post(
    '/api/field/pause',
    { onRequest },
    control((f) => f.pauseMatch()),
  );
  app.post(
    '/api/field/stop',
    { onRequest },
    control((f) => f.stopMatch()),
  );
  const unknownStation = (station: string) =>
    !(stationNames as readonly string[]).includes(station)
      ? `no station ${station}: ${stationNames.join(', ')}`
      : null;
  /** A per-station action: 404 without a field, 400 for a station that is not one. */
  const perStation =
    (action: (f: FmsSource, station: string, body: Record<string, unknown>) => string | null) =>
    async (request: FastifyRequest<{ Params: { station: string } }>, reply: FastifyReply) => {
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      const { station } = request.params;
      const error =
        unknownStation(station) ??
        action(field, station, (request.body ?? {}) as Record<string, unknown>);
      if (error) return reply.code(400).send({ error });
      return field.state();
    };
  app.post<{ Params: { station: string } }>(
    '/api/field/estop/:station',
    { onRequest },
    perStation((f, station) => {
      f.estopStation(station);
      return null;
    }),
  );
  app.post<{ Params: { station: string } }>(
    '/api/field/astop/:station',
    { onRequest },
    perStation((f, station) => {
      f.astopStation(station);
      return null;
    }),
  );
  // Body { "bypass": true|false }.
  app.post<{ Params: { station: string } }>(
    '/api/field/bypass/:station',
    { onRequest },
    perStation((f, station, body) => {
      if (typeof body.bypass !== 'boolean') return 'send { "bypass": true } or { "bypass": false }';
      f.bypassStation(station, body.bypass);
      return null;
    }),
  );
  // The roster: GET it; POST { "team": 254, "station": "blue2", "address"?: "10.2.54.5" }
  // (station null takes it off; an address binds the team to the DS that claims from there).
  app.get('/api/field/roster', async (_request, reply) =>
    field ? field.roster() : reply.code(404).send({ error: 'no field: start with --field' }),
  );
  app.post<{ Body: { team?: unknown; station?: unknown; address?: unknown } }>(
    '/api/field/roster',
    { onRequest },
    async (request, reply) => {
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      const { team, station, address } = request.body ?? {};
      if (
        typeof team !== 'number' ||
        (station !== null && typeof station !== 'string') ||
        (address !== undefined && typeof address !== 'string')
      )
        return reply.code(400).send({
          error:
            'send { "team": 254, "station": "blue2", "address": "10.2.54.5" (optional) } (station null to take it off)',
        });
      const error = field.assignTeam(team, station, address);
      if (error) return reply.code(400).send({ error });
      return { roster: field.roster(), addresses: field.addresses(), field: field.state() };
    },
  );
}
