// Opening sockets as promises: bind a UDP socket or start a TCP server, rejecting with the OS
// error (EADDRINUSE, ...); port-in-use.ts turns that into the one line a user reads.
import { createSocket, type Socket, type SocketOptions } from 'node:dgram';
import { lookup } from 'node:dns';
import { createServer, isIPv4, type Server } from 'node:net';
import { networkInterfaces } from 'node:os';
import { FlagError } from './flags.js';

/**
 * A udp4 socket bound to host:port (0 = any free port). On failure it is closed and the error
 * rejected; once bound, later errors (an ICMP "port unreachable" after a send) are ignored, as a
 * peer's absence must never crash a simulator or the server.
 */
export function bindUdp(port: number, host: string, plan: BindPlan = {}): Promise<Socket> {
  return withWildcardHeld(port, host, 'udp', plan, () => bindUdpNow(port, host));
}

/**
 * A socket's address lookup that answers an IPv4 literal at once (every reply goes to a
 * datagram's sender, always one) and gives a name to dns.lookup. Node's own answers a literal on
 * the next tick, and that tick, the first after 20 ms asleep, cost a 50 Hz reply 20-40 us
 * before its datagram left (issue 25; the bare echo of bench/rio-sim pays it still).
 */
export const literalFirstLookup: NonNullable<SocketOptions['lookup']> = (host, options, done) => {
  if (isIPv4(host)) done(null, host, 4);
  else lookup(host, options, done);
};

/** A udp4 socket on literalFirstLookup, as every UDP socket of the project is. */
export const createUdpSocket = (): Socket =>
  createSocket({ type: 'udp4', lookup: literalFirstLookup });

function bindUdpNow(port: number, host: string): Promise<Socket> {
  const socket = createUdpSocket();
  return new Promise((resolve, reject) => {
    socket.once('error', (error) => {
      socket.close();
      reject(error);
    });
    socket.bind(port, host, () => {
      socket.removeAllListeners('error');
      socket.on('error', () => {});
      resolve(socket);
    });
  });
}

/** Starts a TCP server on host:port; resolves once it listens, rejects with the OS error. */
export async function listen(
  server: Server,
  port: number,
  host: string,
  plan: BindPlan = {},
): Promise<void> {
  return withWildcardHeld(port, host, 'tcp', plan, () => listenNow(server, port, host));
}

function listenNow(server: Server, port: number, host: string): Promise<void> {
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.removeListener('error', reject);
      resolve();
    });
  });
}

/**
 * How a bind checks the port first. On Windows a bind to 127.0.0.1:P succeeds while another
 * program (the NI DS, a dashboard it launched) holds 0.0.0.0:P, and the traffic silently splits
 * (Winsock lets a specific address share a port with the wildcard when neither socket asks for
 * SO_EXCLUSIVEADDRUSE, which the NI DS does not and Node cannot: its `exclusive` option is about
 * cluster workers). So there a specific address's port is first taken on the wildcard address,
 * and held until our own bind is done: a program that starts meanwhile cannot slip in between.
 * One that binds the wildcard after we let go still can; nothing Node exposes prevents that.
 * Platform and probe are injectable so the logic is tested on any OS.
 */
export interface BindPlan {
  platform?: NodeJS.Platform;
  /** Takes port on 0.0.0.0 (null when another program holds it); the real probe by default. */
  probe?: (port: number, transport: 'udp' | 'tcp') => Promise<WildcardHold | null>;
}

/** The wildcard port, held until let go. */
export interface WildcardHold {
  release(): Promise<void>;
}

async function holdWildcard(port: number, transport: 'udp' | 'tcp'): Promise<WildcardHold | null> {
  if (transport === 'udp') {
    const socket = createSocket({ type: 'udp4', reuseAddr: false });
    return new Promise((resolve) => {
      socket.once('error', () => {
        socket.close();
        resolve(null);
      });
      socket.bind({ port, address: '0.0.0.0' }, () =>
        resolve({ release: () => new Promise<void>((done) => socket.close(() => done())) }),
      );
    });
  }
  const probe = createServer();
  return new Promise((resolve) => {
    probe.once('error', () => resolve(null));
    probe.listen({ port, host: '0.0.0.0' }, () =>
      resolve({ release: () => new Promise<void>((done) => probe.close(() => done())) }),
    );
  });
}

/**
 * Runs `bind` (any bind of host:port, an HTTP server's listen too) with the Windows check of
 * BindPlan: the wildcard port held around it, or an EADDRINUSE if another program holds it.
 */
export async function withWildcardHeld<T>(
  port: number,
  host: string,
  transport: 'udp' | 'tcp',
  plan: BindPlan,
  bind: () => Promise<T>,
): Promise<T> {
  const platform = plan.platform ?? process.platform;
  if (platform !== 'win32' || port === 0 || host === '0.0.0.0' || host === '::') return bind();
  const hold = await (plan.probe ?? holdWildcard)(port, transport);
  if (!hold)
    throw Object.assign(
      new Error(
        `${transport.toUpperCase()} port ${port} is held on all addresses by another program`,
      ),
      { code: 'EADDRINUSE', port, address: host },
    );
  try {
    return await bind();
  } finally {
    await hold.release();
  }
}

export function isAddressInUse(error: unknown): boolean {
  return (error as NodeJS.ErrnoException | null)?.code === 'EADDRINUSE';
}

/**
 * A FlagError unless `host` can be bound here: a wildcard, a loopback name or one of this
 * machine's addresses. Checked before any socket so `--host 10.1.2.3` is one line, not EADDRNOTAVAIL.
 */
export function checkBindHost(host: string, flag = '--host'): void {
  if (['0.0.0.0', '::', 'localhost', '127.0.0.1', '::1'].includes(host)) return;
  if (/^127\.\d+\.\d+\.\d+$/.test(host) && process.platform === 'linux') return; // all of 127/8 is loopback on Linux
  const mine = Object.values(networkInterfaces())
    .flat()
    .map((i) => i?.address);
  if (mine.includes(host)) return;
  throw new FlagError(
    `${flag}: ${host} is not an address of this machine (use 127.0.0.1, 0.0.0.0 for every interface, or one of ${mine.filter(Boolean).join(', ')})`,
  );
}
