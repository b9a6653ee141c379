// The roboRIO's TCP 1740 side: one session per DS connection, the DS's frames reassembled from
// any chunking (WIRE-NOTES "Framing"), and frames out to every connected DS.
import type { Socket } from 'node:net';
import { encodeRioToDsFrame, FrameSplitter, type RioToDsFrame } from '@frc-sim/proto';

export interface TcpSessionHandlers {
  /** A new DS connection: false refuses it; `send` delivers its welcome frames. */
  open(send: (frame: RioToDsFrame) => void, remoteAddress: string): boolean;
  /** One whole DS -> roboRIO frame (its length prefix included). */
  frame(bytes: Uint8Array): void;
  /** A stream that cannot be split any more; that connection is dropped. */
  garbage(reason: string): void;
  /** Connections after one opened or closed. */
  count(connections: number): void;
}

export class TcpSessions {
  private readonly sockets = new Set<Socket>();

  constructor(private readonly handlers: TcpSessionHandlers) {}

  get size(): number {
    return this.sockets.size;
  }

  accept(socket: Socket): void {
    const send = (frame: RioToDsFrame) => {
      if (!socket.destroyed) socket.write(encodeRioToDsFrame(frame));
    };
    if (!this.handlers.open(send, socket.remoteAddress ?? '')) {
      socket.destroy();
      return;
    }
    socket.setNoDelay(true);
    this.sockets.add(socket);
    this.handlers.count(this.sockets.size);
    const splitter = new FrameSplitter('ds-to-rio-tcp');
    socket.on('data', (chunk) => {
      try {
        splitter.push(chunk, (frame) => this.handlers.frame(frame));
      } catch (error) {
        // A frame over the limit: the stream cannot resync, so drop the connection.
        this.handlers.garbage((error as Error).message);
        socket.destroy();
      }
    });
    socket.on('error', () => socket.destroy());
    socket.on('close', () => {
      this.sockets.delete(socket);
      this.handlers.count(this.sockets.size);
    });
  }

  broadcast(frame: RioToDsFrame): void {
    const bytes = encodeRioToDsFrame(frame);
    for (const s of this.sockets) if (!s.destroyed) s.write(bytes);
  }

  destroyAll(): void {
    for (const s of this.sockets) s.destroy();
  }
}
