// A read-only NetworkTables 4 client (allwpilib ntcore/doc/networktables4.adoc): one WebSocket to
// ws://HOST:PORT/nt/<name> with subprotocol v4.1 (or 4.0), JSON text frames for announce/
// subscribe, MessagePack binary frames of [topic id, server time µs, type id, value]. It never
// publishes: writes to the FIRST DS's 6767 are kept by its mirror and corrupt what every other
// reader sees. Every frame is bounded, every value checked against its topic's type.
import { randomBytes } from 'node:crypto';
import { EventEmitter } from 'node:events';
import { decodeMulti } from '@msgpack/msgpack';
import WebSocket from 'ws';

export const NT4_PROTOCOLS = ['v4.1.networktables.first.wpi.edu', 'networktables.first.wpi.edu'];

export interface Nt4Topic {
  id: number;
  name: string;
  /** The NT type string: double, int, boolean, string, float[], raw, proto:..., ... */
  type: string;
  properties: Record<string, unknown>;
}

export interface Nt4ClientEvents {
  open: [protocol: string];
  close: [reason: string];
  announce: [Nt4Topic];
  value: [topic: Nt4Topic, serverTimeUs: number, value: unknown];
  /** Something the server sent that is not NT4 (counted by the caller, never thrown). */
  garbage: [reason: string];
}

export interface Nt4ClientOptions {
  host: string;
  port: number;
  /** Topic prefixes to subscribe to (every value of each, duplicates kept). */
  prefixes: string[];
  /** The client name's start; a random suffix makes it unique (a server refuses a name twice). */
  name?: string;
  /** Largest WebSocket message accepted (default 4 MiB): a larger one closes the connection. */
  maxMessageBytes?: number;
  /** Topics kept at once (default 4096): more announcements are refused as garbage. */
  maxTopics?: number;
}

/** NT4 binary type ids -> the check a value of that id must pass (networktables4.adoc "Data Types"). */
const typeChecks: Record<number, (v: unknown) => boolean> = {
  0: (v) => typeof v === 'boolean',
  1: (v) => typeof v === 'number',
  2: (v) => (typeof v === 'number' && Number.isInteger(v)) || typeof v === 'bigint',
  3: (v) => typeof v === 'number',
  4: (v) => typeof v === 'string',
  5: (v) => v instanceof Uint8Array,
  16: (v) => Array.isArray(v) && v.every((x) => typeof x === 'boolean'),
  17: (v) => Array.isArray(v) && v.every((x) => typeof x === 'number'),
  18: (v) => Array.isArray(v) && v.every((x) => typeof x === 'number' || typeof x === 'bigint'),
  19: (v) => Array.isArray(v) && v.every((x) => typeof x === 'number'),
  20: (v) => Array.isArray(v) && v.every((x) => typeof x === 'string'),
};

/** The type id a topic's values carry: the named types, else binary (5). */
const typeIds: Record<string, number> = {
  boolean: 0,
  double: 1,
  int: 2,
  float: 3,
  string: 4,
  json: 4,
  'boolean[]': 16,
  'double[]': 17,
  'int[]': 18,
  'float[]': 19,
  'string[]': 20,
};
export const nt4TypeId = (type: string): number => typeIds[type] ?? 5;

const MIN_BACKOFF_MS = 250;
const MAX_BACKOFF_MS = 5000;
const PING_MS = 2000;

export class Nt4Client extends EventEmitter<Nt4ClientEvents> {
  connected = false;
  private socket: WebSocket | null = null;
  private timer: NodeJS.Timeout | null = null;
  private ping: NodeJS.Timeout | null = null;
  private backoffMs = MIN_BACKOFF_MS;
  private stopped = true;
  private readonly topics = new Map<number, Nt4Topic>();
  private readonly maxMessageBytes: number;
  private readonly maxTopics: number;

  constructor(private readonly options: Nt4ClientOptions) {
    super();
    this.maxMessageBytes = options.maxMessageBytes ?? 4 << 20;
    this.maxTopics = options.maxTopics ?? 4096;
  }

  get url(): string {
    return `ws://${this.options.host}:${this.options.port}/nt/`;
  }

  start(): void {
    this.stopped = false;
    this.dial();
  }

  stop(): void {
    this.stopped = true;
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    this.socket?.terminate();
    this.socket = null;
  }

  private dial(): void {
    if (this.stopped) return;
    const name = `${this.options.name ?? 'frc-dashboard'}-${randomBytes(3).toString('hex')}`;
    const socket = new WebSocket(`${this.url}${name}`, NT4_PROTOCOLS, {
      maxPayload: this.maxMessageBytes,
      handshakeTimeout: 3000,
      perMessageDeflate: false,
    });
    this.socket = socket;
    let alive = true;
    socket.on('open', () => {
      this.connected = true;
      this.backoffMs = MIN_BACKOFF_MS;
      // all: every value, not the latest per period; periodic 20 ms keeps a 50 Hz topic live.
      socket.send(
        JSON.stringify([
          {
            method: 'subscribe',
            params: {
              topics: this.options.prefixes,
              subuid: 1,
              options: { prefix: true, all: true, periodic: 0.02 },
            },
          },
        ]),
      );
      this.ping = setInterval(() => {
        if (!alive) return socket.terminate(); // no pong in a whole period: the server is gone
        alive = false;
        socket.ping();
      }, PING_MS);
      this.emit('open', socket.protocol);
    });
    socket.on('pong', () => {
      alive = true;
    });
    socket.on('message', (data, isBinary) => {
      alive = true;
      const bytes = data as Buffer;
      if (isBinary) this.binary(bytes);
      else this.text(bytes.toString('utf8'));
    });
    socket.on('error', (error) => {
      // A refused dial or a frame over maxPayload: close follows, and the redial.
      if (/max payload/i.test(error.message))
        this.emit('garbage', `a message over ${this.maxMessageBytes} bytes`);
    });
    socket.on('close', (code) => {
      if (this.ping) clearInterval(this.ping);
      this.ping = null;
      this.topics.clear(); // ids are per connection (networktables4.adoc "Client Behavior")
      if (this.socket === socket) this.socket = null;
      if (this.connected) this.emit('close', `closed (${code})`);
      this.connected = false;
      if (this.stopped) return;
      this.timer = setTimeout(() => this.dial(), this.backoffMs);
      this.backoffMs = Math.min(this.backoffMs * 2, MAX_BACKOFF_MS);
    });
  }

  private text(text: string): void {
    let messages: unknown;
    try {
      messages = JSON.parse(text);
    } catch {
      return void this.emit('garbage', 'a text frame that is not JSON');
    }
    if (!Array.isArray(messages))
      return void this.emit('garbage', 'a text frame that is not a list');
    for (const m of messages) {
      const { method, params } = (m ?? {}) as {
        method?: unknown;
        params?: Record<string, unknown>;
      };
      if (typeof params !== 'object' || params === null) continue; // the spec: ignore it
      if (method === 'announce') this.announce(params);
      else if (method === 'unannounce' && typeof params.id === 'number')
        this.topics.delete(params.id);
      else if (method === 'properties') {
        const topic = [...this.topics.values()].find((t) => t.name === params.name);
        if (topic && typeof params.update === 'object' && params.update)
          Object.assign(topic.properties, params.update);
      }
    }
  }

  private announce(p: Record<string, unknown>): void {
    const { id, name, type } = p;
    if (typeof id !== 'number' || typeof name !== 'string' || typeof type !== 'string')
      return void this.emit('garbage', 'an announce without id, name and type');
    if (!this.topics.has(id) && this.topics.size >= this.maxTopics)
      return void this.emit('garbage', `more than ${this.maxTopics} topics; ${name} is ignored`);
    const properties =
      typeof p.properties === 'object' && p.properties !== null
        ? { ...(p.properties as Record<string, unknown>) }
        : {};
    const topic = { id, name, type, properties };
    this.topics.set(id, topic);
    this.emit('announce', topic);
  }

  private binary(bytes: Uint8Array): void {
    try {
      for (const m of decodeMulti(bytes, { useBigInt64: true })) {
        if (!Array.isArray(m) || m.length !== 4) {
          this.emit('garbage', 'a binary message that is not [id, time, type, value]');
          continue;
        }
        const [id, time, typeId, value] = m as [unknown, unknown, unknown, unknown];
        if (id === -1 || id === -1n) continue; // a time-sync answer; this client does not ask
        const topic = typeof id === 'number' ? this.topics.get(id) : undefined;
        if (!topic) continue; // a value for a topic not (or no longer) announced
        const check = typeChecks[typeId as number];
        if (typeId !== nt4TypeId(topic.type) || !check?.(value)) {
          this.emit('garbage', `${topic.name}: a value that is not its type ${topic.type}`);
          continue;
        }
        // Bytes as a plain Uint8Array (MessagePack hands out views of Node's Buffer).
        const plain =
          value instanceof Uint8Array
            ? new Uint8Array(value.buffer, value.byteOffset, value.byteLength)
            : value;
        this.emit('value', topic, Number(time), plain);
      }
    } catch (error) {
      this.emit('garbage', `a binary frame that is not MessagePack (${(error as Error).message})`);
    }
  }
}
