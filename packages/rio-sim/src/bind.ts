// Binding sockets with one clear error for a port already in use (DESIGN "Rules that hold everywhere").
import { createSocket, type Socket } from 'node:dgram';
import { createServer, type Server, type Socket as TcpSocket } from 'node:net';

/** A port another program holds; the message says which programs usually do and the flag to change it. */
export class PortInUseError extends Error {
  override readonly name = 'PortInUseError';
  readonly code = 'port-in-use';
  constructor(
    readonly port: number,
    readonly transport: 'udp' | 'tcp',
    readonly host: string,
    holders: string,
    flag: string,
  ) {
    super(
      `${transport.toUpperCase()} port ${port} on ${host} is in use (${holders} may hold it); pick another with ${flag}`,
    );
  }
}

export function bindUdp(
  host: string,
  port: number,
  holders: string,
  flag: string,
): Promise<Socket> {
  return new Promise((resolve, reject) => {
    const socket = createSocket({ type: 'udp4', reuseAddr: false });
    socket.once('error', (error: NodeJS.ErrnoException) => {
      socket.close();
      reject(
        error.code === 'EADDRINUSE' ? new PortInUseError(port, 'udp', host, holders, flag) : error,
      );
    });
    socket.bind(port, host, () => {
      socket.removeAllListeners('error');
      resolve(socket);
    });
  });
}

export function listenTcp(
  host: string,
  port: number,
  onConnection: (socket: TcpSocket) => void,
  holders: string,
  flag: string,
): Promise<Server> {
  return new Promise((resolve, reject) => {
    const server = createServer(onConnection);
    server.once('error', (error: NodeJS.ErrnoException) => {
      reject(
        error.code === 'EADDRINUSE' ? new PortInUseError(port, 'tcp', host, holders, flag) : error,
      );
    });
    server.listen(port, host, () => {
      server.removeAllListeners('error');
      resolve(server);
    });
  });
}
