// Opening sockets as promises: bind a UDP socket or start a TCP server, rejecting with the OS
// error (EADDRINUSE, ...) so each caller can say in one line what holds the port and go on.
// Node only: exported as @frc-sim/proto/node.
import { createSocket, type Socket } from 'node:dgram';
import type { Server } from 'node:net';
import { networkInterfaces } from 'node:os';
import { FlagError } from './flags.js';

/**
 * A udp4 socket bound to host:port (0 = any free port). On failure it is closed and the error
 * rejected; once bound, later errors (an ICMP "port unreachable" after a send) are ignored, as a
 * peer's absence must never crash a simulator or the server.
 */
export function bindUdp(port: number, host: string): Promise<Socket> {
  const socket = createSocket('udp4');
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
export function listen(server: Server, port: number, host: string): Promise<void> {
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.removeListener('error', reject);
      resolve();
    });
  });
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
