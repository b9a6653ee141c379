// A read-only NetworkTables 4 client (allwpilib ntcore/doc/networktables4.adoc): one WebSocket to
// ws://HOST:PORT/nt/<name> with subprotocol v4.1 (or 4.0), JSON text frames for announce/
// subscribe, MessagePack binary frames of [topic id, server time µs, type id, value]. It never
// publishes: writes to the FIRST DS's 6767 are kept by its mirror and corrupt what every other
// reader sees. Every frame is bounded, every value checked against its topic's type, and the work
// a peer chooses is bounded in CPU too (docs/security.md): frames wait in a byte-capped queue and
// are decoded a few milliseconds per turn of the event loop, nesting is checked by a counter
// before any parser runs, topics and their properties have byte caps, and the handshake has a
// total deadline.
import { randomBytes } from 'node:crypto';
import { EventEmitter } from 'node:events';
import { decodeMulti } from '@msgpack/msgpack';
import WebSocket from 'ws';
import { jsonDepth, msgpackDepth } from './nesting.js';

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
  /** Something a limit turned away (the limit's name, as its flag, and what went). */
  dropped: [limit: keyof Nt4Limits, detail: string];
  /** The server took the connection but did not finish the handshake in time. */
  stuck: [reason: string];
}

/** What a server may make this client hold or do (each a frc-dashboard flag). */
export interface Nt4Limits {
  /** Largest WebSocket message: a larger one closes the connection. */
  maxMessageBytes: number;
  /**
   * Largest text (JSON) message decoded: parsing is one step that cannot yield, so its size
   * bounds the longest pause (512 KiB: ~20 ms; a real DS announces its few hundred topics in
   * tens of KB).
   */
  maxTextBytes: number;
  /** Topics kept at once: more announcements are turned away. */
  maxTopics: number;
  /** Names, types and properties of every topic kept, bytes. */
  maxTopicBytes: number;
  /** One topic's properties (as JSON), bytes: larger ones (or updates past it) are dropped. */
  maxPropertyBytes: number;
  /** Frames received and not yet decoded, bytes: past it a frame is dropped. */
  maxQueueBytes: number;
  /** Nesting of a JSON or MessagePack message. */
  maxDepth: number;
  /** The whole handshake (TCP, HTTP upgrade), ms: a server that drips it is cut off. */
  handshakeMs: number;
  /** Decoding per turn of the event loop, ms: the rest waits for the next turn. */
  sliceMs: number;
}

export const defaultNt4Limits: Nt4Limits = {
  maxMessageBytes: 4 << 20,
  maxTextBytes: 512 << 10,
  maxTopics: 4096,
  maxTopicBytes: 4 << 20,
  maxPropertyBytes: 4 << 10,
  maxQueueBytes: 8 << 20,
  maxDepth: 32,
  handshakeMs: 3000,
  sliceMs: 5,
};

export interface Nt4ClientOptions {
  host: string;
  port: number;
  /** Topic prefixes to subscribe to (every value of each, duplicates kept). */
  prefixes: string[];
  /** The client name's start; a random suffix makes it unique (a server refuses a name twice). */
  name?: string;
  limits?: Partial<Nt4Limits>;
}

/** A topic name longer than this is not a FIRST DS one (its longest are under 100). */
const MAX_NAME_CHARS = 1024;

/** Bytes a topic costs: its name, type and properties as JSON. */
const topicBytes = (t: Nt4Topic, propertiesJson: string): number =>
  t.name.length + t.type.length + propertiesJson.length;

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
  /** Topics by name (property updates name a topic), and the bytes each costs. */
  private readonly byName = new Map<string, { topic: Nt4Topic; bytes: number }>();
  private topicBytes = 0;
  /** Frames in arrival order, decoded a slice at a time; a binary frame's values as they come. */
  private readonly queue: { data: Buffer; binary: boolean; values?: Iterator<unknown> }[] = [];
  private queuedBytes = 0;
  private draining = false;
  readonly limits: Nt4Limits;

  constructor(private readonly options: Nt4ClientOptions) {
    super();
    this.limits = { ...defaultNt4Limits, ...options.limits };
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
      maxPayload: this.limits.maxMessageBytes,
      handshakeTimeout: this.limits.handshakeMs,
      perMessageDeflate: false,
    });
    this.socket = socket;
    let alive = true;
    // ws's handshakeTimeout is an idle timeout: a server that sends a byte a second never trips
    // it. This is the whole handshake's.
    const deadline = setTimeout(() => {
      if (socket.readyState !== WebSocket.CONNECTING) return;
      this.emit('stuck', `the handshake did not finish in ${this.limits.handshakeMs} ms`);
      socket.terminate();
    }, this.limits.handshakeMs);
    socket.on('open', () => {
      clearTimeout(deadline);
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
      if (this.socket === socket) this.enqueue(data as Buffer, isBinary);
    });
    socket.on('error', (error) => {
      // A refused dial or a frame over maxPayload: close follows, and the redial.
      if (/max payload/i.test(error.message))
        this.emit('garbage', `a message over ${this.limits.maxMessageBytes} bytes`);
    });
    socket.on('close', (code) => {
      clearTimeout(deadline);
      if (this.ping) clearInterval(this.ping);
      this.ping = null;
      // Ids are per connection (networktables4.adoc "Client Behavior"): what was announced and
      // what waits to be decoded go with it.
      this.topics.clear();
      this.byName.clear();
      this.topicBytes = 0;
      this.queue.length = 0;
      this.queuedBytes = 0;
      if (this.socket === socket) this.socket = null;
      if (this.connected) this.emit('close', `closed (${code})`);
      this.connected = false;
      if (this.stopped) return;
      this.timer = setTimeout(() => this.dial(), this.backoffMs);
      this.backoffMs = Math.min(this.backoffMs * 2, MAX_BACKOFF_MS);
    });
  }

  /** A frame joins the queue (in order: an announce must come before its values), or is dropped. */
  private enqueue(data: Buffer, isBinary: boolean): void {
    if (this.queuedBytes + data.length > this.limits.maxQueueBytes)
      return void this.emit(
        'dropped',
        'maxQueueBytes',
        `a ${data.length}-byte frame (${this.queuedBytes} bytes wait to be decoded)`,
      );
    if (!isBinary && data.length > this.limits.maxTextBytes)
      return void this.emit('dropped', 'maxTextBytes', `a ${data.length}-byte text frame`);
    this.queue.push({ data, binary: isBinary });
    this.queuedBytes += data.length;
    if (!this.draining) {
      this.draining = true;
      setImmediate(this.drain);
    }
  }

  /** Decodes for sliceMs, then yields the event loop to everything else until the next turn. */
  private readonly drain = (): void => {
    const until = performance.now() + this.limits.sliceMs;
    while (this.queue.length > 0 && performance.now() < until) {
      const head = this.queue[0];
      if (!head.binary) {
        this.text(head.data.toString('utf8'));
        this.done();
        continue;
      }
      if (!head.values) {
        // Nesting first, by a counter: the decoder then never meets a 1.9M-deep list.
        const depth = msgpackDepth(head.data, this.limits.maxDepth);
        if (depth < 0 || depth > this.limits.maxDepth) {
          this.emit(
            'garbage',
            depth < 0
              ? 'a binary frame that is not MessagePack'
              : `a binary frame nested over ${this.limits.maxDepth} deep`,
          );
          this.done();
          continue;
        }
        head.values = decodeMulti(head.data, { useBigInt64: true });
      }
      let step: IteratorResult<unknown>;
      try {
        step = head.values.next();
      } catch (error) {
        this.emit(
          'garbage',
          `a binary frame that is not MessagePack (${(error as Error).message})`,
        );
        step = { done: true, value: undefined };
      }
      if (step.done) this.done();
      else this.binaryMessage(step.value);
    }
    if (this.queue.length > 0) setImmediate(this.drain);
    else this.draining = false;
  };

  private done(): void {
    this.queuedBytes -= (this.queue.shift() as { data: Buffer }).data.length;
  }

  private text(text: string): void {
    if (jsonDepth(text, this.limits.maxDepth) > this.limits.maxDepth)
      return void this.emit('garbage', `a text frame nested over ${this.limits.maxDepth} deep`);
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
      else if (method === 'unannounce' && typeof params.id === 'number') this.forget(params.id);
      else if (method === 'properties' && typeof params.name === 'string')
        this.properties(params.name, params.update);
    }
  }

  private announce(p: Record<string, unknown>): void {
    const { id, name, type } = p;
    if (typeof id !== 'number' || typeof name !== 'string' || typeof type !== 'string')
      return void this.emit('garbage', 'an announce without id, name and type');
    if (name.length > MAX_NAME_CHARS || type.length > MAX_NAME_CHARS)
      return void this.emit('garbage', `an announce of a ${name.length}-character name`);
    this.forget(id); // a new announce of an id replaces the old topic whole
    if (this.topics.size >= this.limits.maxTopics)
      return void this.emit('dropped', 'maxTopics', `${this.topics.size} topics; ${clip(name)}`);
    const topic: Nt4Topic = { id, name, type, properties: {} };
    let json = '{}';
    if (typeof p.properties === 'object' && p.properties !== null) {
      const given = JSON.stringify(p.properties);
      if (given.length <= this.limits.maxPropertyBytes) {
        topic.properties = p.properties as Record<string, unknown>;
        json = given;
      } else
        this.emit(
          'dropped',
          'maxPropertyBytes',
          `${given.length} bytes of properties of ${clip(name)}`,
        );
    }
    const bytes = topicBytes(topic, json);
    if (this.topicBytes + bytes > this.limits.maxTopicBytes)
      return void this.emit(
        'dropped',
        'maxTopicBytes',
        `${clip(name)} (${bytes} bytes; topics hold ${this.topicBytes})`,
      );
    this.forgetName(name);
    this.topics.set(id, topic);
    this.byName.set(name, { topic, bytes });
    this.topicBytes += bytes;
    this.emit('announce', topic);
  }

  /** A property update (null deletes a key: networktables4.adoc "properties"), within its cap. */
  private properties(name: string, update: unknown): void {
    const held = this.byName.get(name);
    if (!held || typeof update !== 'object' || update === null) return;
    // More keys than the cap could hold ("k":0, is 6 bytes) is over it: no merge to find out.
    let keys = 0;
    for (const _ in update)
      if (++keys > this.limits.maxPropertyBytes / 6)
        return void this.emit(
          'dropped',
          'maxPropertyBytes',
          `an update of ${clip(name)}: ${keys}+ keys`,
        );
    const next: Record<string, unknown> = { ...held.topic.properties };
    for (const [k, v] of Object.entries(update)) {
      if (v === null) delete next[k];
      else next[k] = v;
    }
    const json = JSON.stringify(next);
    const bytes = topicBytes(held.topic, json);
    if (
      json.length > this.limits.maxPropertyBytes ||
      this.topicBytes - held.bytes + bytes > this.limits.maxTopicBytes
    )
      return void this.emit(
        'dropped',
        'maxPropertyBytes',
        `an update of ${clip(name)} to ${json.length} bytes`,
      );
    held.topic.properties = next;
    this.topicBytes += bytes - held.bytes;
    held.bytes = bytes;
  }

  private forget(id: number): void {
    const topic = this.topics.get(id);
    if (!topic) return;
    this.topics.delete(id);
    this.forgetName(topic.name);
  }

  private forgetName(name: string): void {
    const held = this.byName.get(name);
    if (!held) return;
    this.byName.delete(name);
    this.topicBytes -= held.bytes;
    if (this.topics.get(held.topic.id) === held.topic) this.topics.delete(held.topic.id);
  }

  /** One [id, time, type, value] message of a binary frame. */
  private binaryMessage(m: unknown): void {
    if (!Array.isArray(m) || m.length !== 4)
      return void this.emit('garbage', 'a binary message that is not [id, time, type, value]');
    const [id, time, typeId, value] = m as [unknown, unknown, unknown, unknown];
    if (id === -1 || id === -1n) return; // a time-sync answer; this client does not ask
    const topic = typeof id === 'number' ? this.topics.get(id) : undefined;
    if (!topic) return; // a value for a topic not (or no longer) announced
    const check = typeChecks[typeId as number];
    if (typeId !== nt4TypeId(topic.type) || !check?.(value))
      return void this.emit(
        'garbage',
        `${clip(topic.name)}: a value that is not its type ${topic.type}`,
      );
    // Bytes as a plain Uint8Array (MessagePack hands out views of Node's Buffer).
    const plain =
      value instanceof Uint8Array
        ? new Uint8Array(value.buffer, value.byteOffset, value.byteLength)
        : value;
    this.emit('value', topic, Number(time), plain);
  }
}

/** A peer's name as a log line may show it: at most 80 characters. */
const clip = (name: string): string => (name.length > 80 ? `${name.slice(0, 80)}...` : name);
