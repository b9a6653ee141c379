// Who may talk to the server (docs/security.md). Every HTTP route and the WebSocket: the Host
// header must name this server (loopback, or a name allowed with --host/--allow-host), which
// defeats DNS rebinding; an Origin, when a browser sends one, must be this server's own, which
// defeats cross-site pages. Anything that controls a robot or a match also needs the per-run
// token in a header and a JSON body, so a form or a text/plain POST from any page is refused
// before it runs. The token reaches a browser the Jupyter way: the server prints a URL with
// ?token=, whose visit sets an HttpOnly, SameSite=Strict cookie; only a request with that cookie
// gets the token in its page. A server bound off loopback needs the token on every request.
import { randomBytes, timingSafeEqual } from 'node:crypto';
import type { FastifyReply, FastifyRequest } from 'fastify';

const loopbackNames = ['127.0.0.1', 'localhost', '::1'];

/** The header that carries the control token (a custom header forces a CORS preflight). */
export const TOKEN_HEADER = 'x-frc-token';
/** The cookie a visit of the printed ?token= URL sets (HttpOnly, SameSite=Strict). */
export const TOKEN_COOKIE = 'frc-token';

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
  /** The per-run token (with control on, or off loopback); null when there is none. */
  token: string | null;
  /** Control routes work (--allow-control), with the token in a header. */
  control: boolean;
  /** Every request needs the token, reads included (a server reachable from the network). */
  readsNeedToken: boolean;
}

/** A cookie's value from a Cookie header. */
function cookie(header: string | undefined, name: string): string | undefined {
  for (const part of (header ?? '').split(';')) {
    const at = part.indexOf('=');
    if (at > 0 && part.slice(0, at).trim() === name) return part.slice(at + 1).trim();
  }
  return undefined;
}

/** Whether `given` is this run's token (in constant time). */
export const isToken = (access: Access, given: string): boolean =>
  access.token !== null && sameToken(given, access.token);

/** How a request proves it has the token: its cookie (a browser), its header (a script), or not. */
export function tokenProof(access: Access, request: FastifyRequest): 'cookie' | 'header' | null {
  const given = request.headers[TOKEN_HEADER];
  if (typeof given === 'string' && isToken(access, given)) return 'header';
  const kept = cookie(request.headers.cookie, TOKEN_COOKIE);
  if (kept !== undefined && isToken(access, kept)) return 'cookie';
  return null;
}

/** The visit of the printed URL: GET / with ?token= (the one request that brings the token). */
export const isTokenVisit = (request: FastifyRequest): boolean =>
  request.method === 'GET' && /^\/(index\.html)?\?token=/.test(request.url);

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

function refuse(request: FastifyRequest, reply: FastifyReply, error: string, code = 403) {
  // A refused WebSocket upgrade owns its raw socket: close it once the answer is out.
  if (request.headers.upgrade) {
    reply.header('connection', 'close');
    reply.raw.once('finish', () => request.raw.socket?.destroy());
  }
  return reply.code(code).send({ error });
}

/**
 * onSend hook for every answer: no other site may frame a page of this server (its token and
 * buttons would be a click away), and a page runs only this server's scripts.
 */
export async function securityHeaders(_request: FastifyRequest, reply: FastifyReply) {
  reply.header('x-frame-options', 'DENY');
  reply.header(
    'content-security-policy',
    "default-src 'self'; img-src 'self' data:; frame-ancestors 'none'; base-uri 'none'; form-action 'none'",
  );
  reply.header('x-content-type-options', 'nosniff');
  reply.header('referrer-policy', 'no-referrer');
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
    if (access.readsNeedToken && !isTokenVisit(request) && tokenProof(access, request) === null)
      return refuse(
        request,
        reply,
        'this server is reachable from the network: open the address with ?token= that it printed',
        401,
      );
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
    if (!access.control || access.token === null)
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
