// buildApp(options, hub): registers the plugins; never listens (fastify's testing split), so HTTP
// tests use app.inject() and need no port.
import websocket from '@fastify/websocket';
import { MAX_PROBLEMS_KEPT } from '@frc-sim/proto';
import Fastify, { type FastifyInstance } from 'fastify';
import { apiRoutes } from './http/api.js';
import { fieldRoutes } from './http/field.js';
import { type Access, guardRequest, securityHeaders } from './http/guard.js';
import { MAX_LOG_BYTES } from './http/log-folder.js';
import { pageRoutes } from './http/page.js';
import { seasonRoutes } from './http/season.js';
import type { Hub } from './hub/hub.js';
import type { SeasonService } from './season/season-service.js';
import { websocketSink } from './sinks/websocket.js';
import type { FmsSource } from './sources/fms.js';

export interface AppOptions {
  hub: Hub;
  sources: () => { name: string; observer?: { recent: unknown } }[];
  logsDir?: string | null;
  dashboardDir?: string;
  /** Host names a request may name besides loopback (docs/security.md). */
  allowedHosts?: readonly string[];
  /** WebSocket clients at once (default 64), and bytes queued for one before it is dropped. */
  maxWsClients?: number;
  maxWsBufferBytes?: number;
  /** The limits in force (flag name -> value), shown in /api/metrics. */
  limits?: Record<string, number>;
  /** The largest log the server reads (one limit for every kind and route), and problems kept. */
  maxLogBytes?: number;
  logProblems?: number;
  field?: FmsSource | null;
  /** The season index of the log folder (issue 21; null: none). */
  season?: SeasonService | null;
  /**
   * The per-run secret that control routes need (with a JSON body); without one, no endpoint
   * controls a robot or a match.
   */
  controlToken?: string | null;
  /**
   * The per-run secret every request needs, reads included (a server bound off loopback); the
   * same as controlToken when both are set.
   */
  readToken?: string | null;
}

export async function buildApp(options: AppOptions): Promise<FastifyInstance> {
  const app = Fastify({ logger: false });
  const control = options.controlToken ?? null;
  const read = options.readToken ?? null;
  if (control && read && control !== read)
    throw new Error('buildApp: one token per run (controlToken and readToken differ)');
  const access: Access = {
    hosts: options.allowedHosts ?? [],
    token: control ?? read,
    control: control !== null,
    readsNeedToken: read !== null,
  };
  // Before every route and the WebSocket upgrade: Host, Origin and, off loopback, the token
  // (docs/security.md); on every answer, the headers that keep pages out of other sites' frames.
  app.addHook('onRequest', guardRequest(access));
  app.addHook('onSend', securityHeaders);
  await app.register(websocket, { options: { maxPayload: 64 * 1024 } });
  await app.register(websocketSink, {
    hub: options.hub,
    maxClients: options.maxWsClients,
    hardLimitBytes: options.maxWsBufferBytes,
  });
  await app.register(apiRoutes, {
    hub: options.hub,
    sources: options.sources,
    logsDir: options.logsDir ?? null,
    startedAt: Date.now(),
    limits: options.limits ?? {},
    maxLogBytes: options.maxLogBytes ?? MAX_LOG_BYTES,
    logProblems: options.logProblems ?? MAX_PROBLEMS_KEPT,
    season: options.season ?? null,
  });
  await app.register(seasonRoutes, { season: options.season ?? null });
  await app.register(fieldRoutes, { field: options.field ?? null, access });
  await app.register(pageRoutes, { dashboardDir: options.dashboardDir ?? '', access });
  return app;
}
