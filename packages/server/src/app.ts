// buildApp(options, hub): registers the plugins; never listens (fastify's testing split), so HTTP
// tests use app.inject() and need no port.
import websocket from '@fastify/websocket';
import Fastify, { type FastifyInstance } from 'fastify';
import { apiRoutes } from './http/api.js';
import { fieldRoutes } from './http/field.js';
import { pageRoutes } from './http/page.js';
import type { Hub } from './hub/hub.js';
import { websocketSink } from './sinks/websocket.js';
import type { FmsSource } from './sources/fms.js';

export interface AppOptions {
  hub: Hub;
  sources: () => { name: string; observer?: { recent: unknown } }[];
  logsDir?: string | null;
  dashboardDir?: string;
  allowedOrigins: Set<string> | null;
  field?: FmsSource | null;
  /** Without it, no endpoint controls a robot or a match. */
  allowControl?: boolean;
}

export async function buildApp(options: AppOptions): Promise<FastifyInstance> {
  const app = Fastify({ logger: false });
  await app.register(websocket, { options: { maxPayload: 64 * 1024 } });
  await app.register(websocketSink, { hub: options.hub, allowedOrigins: options.allowedOrigins });
  await app.register(apiRoutes, {
    hub: options.hub,
    sources: options.sources,
    logsDir: options.logsDir ?? null,
    startedAt: Date.now(),
  });
  await app.register(fieldRoutes, {
    field: options.field ?? null,
    allowControl: options.allowControl ?? false,
  });
  await app.register(pageRoutes, { dashboardDir: options.dashboardDir ?? '' });
  return app;
}
