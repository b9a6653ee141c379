// The NT4 client against a server that misbehaves on purpose (ws + @msgpack/msgpack here, on a
// free loopback port): values reach it checked against their topic's type, junk of every kind is
// one `garbage` event and never a throw, an oversized message drops the connection and it
// redials, and it never publishes (only `subscribe` ever leaves it).
import { encode } from '@msgpack/msgpack';
import { afterEach, describe, expect, it } from 'vitest';
import { type WebSocket, WebSocketServer } from 'ws';
import { NT4_PROTOCOLS, Nt4Client, type Nt4Topic } from './nt4-client.js';

interface Fake {
  server: WebSocketServer;
  port: number;
  /** Text frames the client sent. */
  fromClient: string[];
  connections: WebSocket[];
}

async function fakeServer(onConnect: (ws: WebSocket) => void): Promise<Fake> {
  const server = new WebSocketServer({
    host: '127.0.0.1',
    port: 0,
    handleProtocols: (offered) => (offered.has(NT4_PROTOCOLS[0]) ? NT4_PROTOCOLS[0] : false),
  });
  await new Promise((r) => server.once('listening', r));
  const fake: Fake = {
    server,
    port: (server.address() as { port: number }).port,
    fromClient: [],
    connections: [],
  };
  server.on('connection', (ws) => {
    fake.connections.push(ws);
    ws.on('message', (data, binary) => {
      if (!binary) fake.fromClient.push(String(data));
    });
    onConnect(ws);
  });
  return fake;
}

const announce = (id: number, name: string, type: string) =>
  JSON.stringify([{ method: 'announce', params: { id, name, type, properties: {} } }]);

/** Resolves when `count` events of the name have come (or fails after 3 s). */
function collect<T extends unknown[]>(
  client: Nt4Client,
  event: 'value' | 'garbage' | 'open' | 'close' | 'dropped' | 'stuck',
  count: number,
): Promise<T[]> {
  const got: T[] = [];
  return new Promise((resolve, reject) => {
    const timer = setTimeout(
      () => reject(new Error(`${got.length}/${count} ${event} events`)),
      3000,
    );
    client.on(event, (...args: unknown[]) => {
      got.push(args as T);
      if (got.length === count) {
        clearTimeout(timer);
        resolve(got);
      }
    });
  });
}

let cleanup: (() => void)[] = [];
afterEach(() => {
  for (const c of cleanup) c();
  cleanup = [];
});

function start(
  fake: Fake,
  options: Partial<ConstructorParameters<typeof Nt4Client>[0]> = {},
): Nt4Client {
  const client = new Nt4Client({
    host: '127.0.0.1',
    port: fake.port,
    prefixes: ['/Dscomm/'],
    ...options,
  });
  client.start();
  cleanup.push(() => {
    client.stop();
    fake.server.close();
  });
  return client;
}

describe('NT4 client', () => {
  it('subscribes to its prefixes (every value) and hands out values of announced topics', async () => {
    const fake = await fakeServer((ws) => {
      ws.send(announce(1, '/Dscomm/Status/Power/Battery', 'double'));
      ws.send(announce(2, '/Dscomm/Status/Timing/Rtt', 'int'));
      ws.send(announce(3, '/Dscomm/Status/Resources/CanBusUtilizations', 'float[]'));
      ws.send(
        announce(4, '/Dscomm/Control/Robot/ControlData', 'proto:mrc.proto.ProtobufControlData'),
      );
      ws.send(
        Buffer.concat([
          encode([1, 100, 1, 12.5]),
          encode([2, 101, 2, 2n ** 64n - 1n], { useBigInt64: true }),
          encode([3, 102, 19, [41.5, 0]]),
          encode([4, 103, 5, new Uint8Array([0x28, 0x25])]),
          encode([-1, 104, 2, 5]), // a time-sync answer: not a value
        ]),
      );
    });
    const client = start(fake);
    const values = await collect<[Nt4Topic, number, unknown]>(client, 'value', 4);
    expect(values.map(([t, time, v]) => [t.name, time, v])).toEqual([
      ['/Dscomm/Status/Power/Battery', 100, 12.5],
      ['/Dscomm/Status/Timing/Rtt', 101, 2n ** 64n - 1n],
      ['/Dscomm/Status/Resources/CanBusUtilizations', 102, [41.5, 0]],
      ['/Dscomm/Control/Robot/ControlData', 103, new Uint8Array([0x28, 0x25])],
    ]);
    for (let i = 0; i < 100 && fake.fromClient.length === 0; i++)
      await new Promise((r) => setTimeout(r, 10));
    expect(fake.fromClient.map((f) => JSON.parse(f))).toEqual([
      [
        {
          method: 'subscribe',
          params: {
            topics: ['/Dscomm/'],
            subuid: 1,
            options: { prefix: true, all: true, periodic: 0.02 },
          },
        },
      ],
    ]);
  });

  it('junk of every kind is one garbage event each, and the connection stays', async () => {
    const fake = await fakeServer((ws) => {
      ws.send(announce(1, '/Dscomm/Status/Power/Battery', 'double'));
      ws.send('not json');
      ws.send('{"method":"announce"}');
      ws.send(JSON.stringify([{ method: 'announce', params: { id: 'x' } }]));
      ws.send(JSON.stringify([null, 7, { method: 'nope', params: {} }])); // ignored, as the spec says
      ws.send(Buffer.from([0xc1])); // never used in MessagePack
      ws.send(Buffer.from(encode({ not: 'an array' })));
      ws.send(Buffer.from(encode([1, 2, 4, 'a string for a double'])));
      ws.send(Buffer.from(encode([1, 2, 1, 'type id 1 with a string'])));
      ws.send(Buffer.from(encode([99, 2, 1, 1.5]))); // not announced: dropped silently
      ws.send(Buffer.from(encode([1, 3, 1, 7.25])));
    });
    const client = start(fake);
    const garbage = collect<[string]>(client, 'garbage', 7);
    const [[, , v]] = await collect<[Nt4Topic, number, unknown]>(client, 'value', 1);
    expect(v).toBe(7.25);
    expect((await garbage).map(([r]) => r.replace(/ \(.*\)$/, ''))).toEqual([
      'a text frame that is not JSON',
      'a text frame that is not a list',
      'an announce without id, name and type',
      'a binary frame that is not MessagePack',
      'a binary message that is not [id, time, type, value]',
      '/Dscomm/Status/Power/Battery: a value that is not its type double',
      '/Dscomm/Status/Power/Battery: a value that is not its type double',
    ]);
    expect(fake.connections).toHaveLength(1);
  });

  it('topics past the limit are refused; a message past the size limit drops the link, then it redials', async () => {
    let connects = 0;
    const fake = await fakeServer((ws) => {
      connects++;
      for (let id = 1; id <= 4; id++) ws.send(announce(id, `/Dscomm/t${id}`, 'double'));
      if (connects === 1) ws.send(Buffer.alloc(4096));
    });
    const client = start(fake, { limits: { maxTopics: 3, maxMessageBytes: 1024 } });
    const opens = collect(client, 'open', 2);
    const dropped = collect<[string, string]>(client, 'dropped', 1);
    const garbage = await collect<[string]>(client, 'garbage', 1);
    expect(garbage.map(([r]) => r)).toEqual(['a message over 1024 bytes']);
    expect(await dropped).toEqual([['maxTopics', '3 topics; /Dscomm/t4']]);
    await opens; // dialled again after the drop
    expect(connects).toBe(2);
  });

  it('a server that goes away: close, then it connects again when the server is back', async () => {
    const fake = await fakeServer(() => {});
    const client = start(fake);
    await collect(client, 'open', 1);
    const closed = collect<[string]>(client, 'close', 1);
    for (const ws of fake.connections) ws.terminate();
    expect((await closed)[0][0]).toMatch(/^closed/);
    await collect(client, 'open', 1);
    expect(client.connected).toBe(true);
  });

  it('what a peer may make it hold: text, topics and properties past their caps are dropped and said', async () => {
    const fake = await fakeServer((ws) => {
      ws.send(JSON.stringify([{ pad: 'x'.repeat(3000) }])); // a text frame over maxTextBytes
      ws.send(announce(1, '/Dscomm/a', 'double'));
      ws.send(
        JSON.stringify([
          {
            method: 'announce',
            params: {
              id: 2,
              name: '/Dscomm/b',
              type: 'double',
              properties: { p: 'y'.repeat(600) },
            },
          },
        ]),
      );
      // An update with more keys than 512 bytes could hold: refused before any merge.
      const keys = Object.fromEntries(Array.from({ length: 100 }, (_, k) => [`k${k}`, k]));
      ws.send(
        JSON.stringify([{ method: 'properties', params: { name: '/Dscomm/a', update: keys } }]),
      );
      ws.send(announce(3, `/Dscomm/${'c'.repeat(990)}`, 'double')); // past maxTopicBytes
      ws.send(Buffer.from(encode([1, 5, 1, 2.5])));
    });
    const client = start(fake, {
      limits: { maxTextBytes: 2048, maxPropertyBytes: 512, maxTopicBytes: 1000 },
    });
    const dropped = collect<[string, string]>(client, 'dropped', 4);
    const [[, , v]] = await collect<[Nt4Topic, number, unknown]>(client, 'value', 1);
    expect(v).toBe(2.5);
    expect((await dropped).map(([limit]) => limit)).toEqual([
      'maxTextBytes',
      'maxPropertyBytes',
      'maxPropertyBytes',
      'maxTopicBytes',
    ]);
  });

  it('decodes a large frame a slice per turn: timers run between its values', async () => {
    const one = encode([1, 0, 1, 1.5]);
    const frame = Buffer.alloc(one.length * 200_000);
    for (let i = 0; i < 200_000; i++) frame.set(one, i * one.length);
    const fake = await fakeServer((ws) => {
      ws.send(announce(1, '/Dscomm/Status/Power/Battery', 'double'));
      ws.send(frame);
    });
    const client = start(fake, { limits: { sliceMs: 1 } });
    let values = 0;
    let atFirstTimer = -1;
    client.on('value', () => {
      if (values++ === 0)
        setTimeout(() => {
          atFirstTimer = values;
        }, 0);
    });
    await waitForCount(() => values === 200_000, 20_000);
    expect(atFirstTimer).toBeGreaterThan(0);
    expect(atFirstTimer).toBeLessThan(200_000); // the timer ran before the frame was done
  });

  it('a server that drips its handshake is cut at the deadline and said to be stuck', async () => {
    const { createServer } = await import('node:net');
    const sockets: import('node:net').Socket[] = [];
    const tcp = createServer((socket) => {
      sockets.push(socket);
      socket.on('error', () => {});
      const answer = 'HTTP/1.1 101 Switching Protocols\r\n';
      let at = 0;
      const timer = setInterval(() => socket.write(answer[at++ % answer.length]), 50);
      socket.on('close', () => clearInterval(timer));
    });
    await new Promise<void>((r) => tcp.listen(0, '127.0.0.1', () => r()));
    const client = new Nt4Client({
      host: '127.0.0.1',
      port: (tcp.address() as { port: number }).port,
      prefixes: ['/Dscomm/'],
      limits: { handshakeMs: 300 },
    });
    client.start();
    cleanup.push(() => {
      client.stop();
      for (const s of sockets) s.destroy();
      tcp.close();
    });
    const [[reason]] = await collect<[string]>(client, 'stuck', 1);
    expect(reason).toBe('the handshake did not finish in 300 ms');
    expect(client.connected).toBe(false);
  });
});

/** Polls until `done` (bounded). */
async function waitForCount(done: () => boolean, timeoutMs: number): Promise<void> {
  const until = Date.now() + timeoutMs;
  while (!done() && Date.now() < until) await new Promise((r) => setTimeout(r, 10));
  expect(done()).toBe(true);
}
