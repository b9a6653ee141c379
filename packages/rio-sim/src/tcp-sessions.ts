// The roboRIO's TCP 1740 side: one session per DS connection, the DS's frames reassembled from
// any chunking (WIRE-NOTES "Framing"), and frames out to every connected DS. Bounded: at most
// `maxClients` connections (more are refused), and a DS that does not read what it is sent is
// disconnected once `maxQueuedBytes` wait for it (backpressure: memory never grows without it).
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
  /** A connection refused (too many) or dropped (not reading), with why. */
  dropped?(reason: string): void;
}

export interface TcpSessionLimits {
  /** Connections at once (default 8; a DS needs one). */
  maxClients?: number;
  /** Bytes queued for a DS that does not read before it is disconnected (default 1 MiB). */
  maxQueuedBytes?: number;
}

export class TcpSessions {
  private readonly sockets = new Set<Socket>();
  private readonly maxClients: number;
  private readonly maxQueuedBytes: number;
  /** Connections refused or dropped by the limits. */
  droppedCount = 0;

  constructor(
    private readonly handlers: TcpSessionHandlers,
    limits: TcpSessionLimits = {},
  ) {
    this.maxClients = limits.maxClients ?? 8;
    this.maxQueuedBytes = limits.maxQueuedBytes ?? 1 << 20;
  }

  private drop(socket: Socket, reason: string): void {
    this.droppedCount++;
    this.handlers.dropped?.(reason);
    socket.destroy();
  }

  /** Writes to one DS, or drops it when too much already waits for it. */
  private write(socket: Socket, bytes: Uint8Array): void {
    if (socket.destroyed) return;
    if (socket.writableLength + bytes.length > this.maxQueuedBytes) {
      this.drop(
        socket,
        `a DS that does not read (${socket.writableLength} bytes waiting) was disconnected`,
      );
      return;
    }
    socket.write(bytes);
  }

  get size(): number {
    return this.sockets.size;
  }

  accept(socket: Socket): void {
    if (this.sockets.size >= this.maxClients) {
      socket.on('error', () => {});
      this.drop(socket, `a TCP connection was refused: ${this.maxClients} are open already`);
      return;
    }
    const send = (frame: RioToDsFrame) => this.write(socket, encodeRioToDsFrame(frame));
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
    for (const s of this.sockets) this.write(s, bytes);
  }

  destroyAll(): void {
    for (const s of this.sockets) s.destroy();
  }
}
