// The field API: GET /api/field (stations, phase) always; POST start/pause/stop/estop only when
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
  app.post(
    '/api/field/start',
    { onRequest },
    control((f) => f.startMatch()),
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
  app.post<{ Params: { station: string } }>(
    '/api/field/estop/:station',
    { onRequest },
    async (request, reply) => {
      const { station } = request.params;
      if (!field) return reply.code(404).send({ error: 'no field: start with --field' });
      if (!(stationNames as readonly string[]).includes(station))
        return reply.code(404).send({ error: `no station ${station}: ${stationNames.join(', ')}` });
      field.estopStation(station);
      return field.state();
    },
  );
}
