// Who may talk to the server (docs/security.md). Every HTTP route and the WebSocket: the Host
// header must name this server (loopback, or a name allowed with --host/--allow-host), which
// defeats DNS rebinding; an Origin, when a browser sends one, must be this server's own, which
// defeats cross-site pages. Anything that controls a robot or a match also needs the per-run
// token and a JSON body, so a form or a text/plain POST from any page is refused before it runs.
import { randomBytes, timingSafeEqual } from 'node:crypto';
import type { FastifyReply, FastifyRequest } from 'fastify';

const loopbackNames = ['127.0.0.1', 'localhost', '::1'];

/** The header that carries the control token (a custom header forces a CORS preflight). */
export const TOKEN_HEADER = 'x-frc-token';

export function newControlToken(): string {
  return randomBytes(24).toString('hex');
}

/** `host[:port]` or `[v6]:port` -> the host name, lowercased; undefined if malformed. */
export function hostName(header: string | undefined): string | undefined {
  if (!header) return undefined;
  const m = /^(?:\[([0-9a-f:.]+)\]|([^:[\]]+))(?::(\d{1,5}))?$/i.exec(header.trim());
  return (m?.[1] ?? m?.[2])?.toLowerCase();
}

export interface Access {
  /** Host names a request may name besides loopback (the --host address, --allow-host names). */
  hosts: readonly string[];
  /** The per-run control token; null when nothing may be controlled. */
  token: string | null;
}

export function hostAllowed(access: Access, header: string | undefined): boolean {
  const name = hostName(header);
  if (name === undefined) return false;
  if (loopbackNames.includes(name) || /^127\.\d+\.\d+\.\d+$/.test(name)) return true;
  return access.hosts.some((h) => h.toLowerCase() === name);
}

/** Same origin: the Origin's host:port is the Host the request was sent to, over http. */
export function originAllowed(origin: string | undefined, host: string | undefined): boolean {
  if (origin === undefined) return true; // not a browser, or a same-origin GET/HEAD
  try {
    const url = new URL(origin);
    return url.protocol === 'http:' && url.host === host?.toLowerCase();
  } catch {
    return false;
  }
}

function refuse(request: FastifyRequest, reply: FastifyReply, error: string) {
  // A refused WebSocket upgrade owns its raw socket: close it once the answer is out.
  if (request.headers.upgrade) {
    reply.header('connection', 'close');
    reply.raw.once('finish', () => request.raw.socket?.destroy());
  }
  return reply.code(403).send({ error });
}

/** onRequest hook for every route: Host, then Origin. */
export function guardRequest(access: Access) {
  return async (request: FastifyRequest, reply: FastifyReply) => {
    const host = request.headers.host;
    if (!hostAllowed(access, host))
      return refuse(
        request,
        reply,
        'host not allowed (see --allow-host): this server answers to its own names only',
      );
    if (!originAllowed(request.headers.origin, host))
      return refuse(request, reply, 'cross-origin request refused');
  };
}

function sameToken(given: string, token: string): boolean {
  const a = Buffer.from(given);
  const b = Buffer.from(token);
  return a.length === b.length && timingSafeEqual(a, b);
}

/** onRequest hook for a control route: the token and a JSON content type, before any body is read. */
export function requireControl(access: Access) {
  return async (request: FastifyRequest, reply: FastifyReply) => {
    if (access.token === null)
      return refuse(request, reply, 'control is off: start with --allow-control');
    const type = request.headers['content-type'] ?? '';
    if (!/^application\/json(;|$)/i.test(type))
      return refuse(
        request,
        reply,
        'a control request must be JSON (Content-Type: application/json)',
      );
    const given = request.headers[TOKEN_HEADER];
    if (typeof given !== 'string' || !sameToken(given, access.token))
      return refuse(request, reply, `missing or wrong control token (header ${TOKEN_HEADER})`);
  };
}
