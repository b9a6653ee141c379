// Opening sockets as promises: bind a UDP socket or start a TCP server, rejecting with the OS
// error (EADDRINUSE, ...) so each caller can say in one line what holds the port and go on.
// Node only: exported as @frc-sim/proto/node.
import { createSocket, type Socket } from 'node:dgram';
import type { Server } from 'node:net';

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
