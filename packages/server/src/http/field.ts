// The field API: GET /api/field (stations, phase) always; POST start/pause/stop/estop only when
// the server was started with --allow-control (DESIGN: nothing controls a match otherwise).
import type { FastifyInstance, FastifyReply, FastifyRequest } from 'fastify';
import type { FmsSource } from '../sources/fms.js';

type Request = FastifyRequest<{ Params: { station?: string } }>;

export async function fieldRoutes(
  app: FastifyInstance,
  options: { field: FmsSource | null; allowControl: boolean },
): Promise<void> {
  const { field } = options;
  app.get('/api/field', async (_request, reply) =>
    field ? field.state() : reply.code(404).send({ error: 'no field: start with --field' }),
  );
  const control =
    (action: (f: FmsSource, station?: string) => void) =>
    async (request: Request, reply: FastifyReply) => {
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      if (!options.allowControl)
        return reply.code(403).send({ error: 'match control is off: start with --allow-control' });
      action(field, request.params.station);
      return field.state();
    };
  app.post(
    '/api/field/start',
    control((f) => f.startMatch()),
  );
  app.post(
    '/api/field/pause',
    control((f) => f.pauseMatch()),
  );
  app.post(
    '/api/field/stop',
    control((f) => f.stopMatch()),
  );
  app.post(
    '/api/field/estop/:station',
    control((f, station) => f.estopStation(station ?? '')),
  );
}
