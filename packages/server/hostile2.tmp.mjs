import { create, toBinary } from '@bufbuild/protobuf';
import { FileDescriptorProtoSchema } from '@bufbuild/protobuf/wkt';
import { encode } from '@msgpack/msgpack';
import { WebSocketServer } from 'ws';

const fields = Number(process.argv[2] ?? 500);
const schema = toBinary(
  FileDescriptorProtoSchema,
  create(FileDescriptorProtoSchema, {
    name: 'w.proto',
    package: 'x',
    messageType: [
      {
        name: 'W',
        field: Array.from({ length: fields }, (_, i) => ({
          name: `f${i}`,
          number: i + 1,
          type: 1,
          label: 1,
          jsonName: `f${i}`,
        })),
      },
    ],
  }),
);
const one = encode([2, 0, 5, new Uint8Array(0)]);
const frame = new Uint8Array(100_000 * one.length);
for (let i = 0; i < 100_000; i++) frame.set(one, i * one.length);
const server = new WebSocketServer({
  host: '127.0.0.1',
  port: 47123,
  maxPayload: 64 << 20,
  handleProtocols: (o) => [...o][0],
});
const announce = (id, name, type) =>
  JSON.stringify([{ method: 'announce', params: { id, name, type, properties: {} } }]);
server.on('connection', async (ws) => {
  const send = (d) => new Promise((r) => ws.send(d, () => r()));
  await send(announce(1, '/.schema/proto:w.proto', 'proto:FileDescriptorProto'));
  await send(encode([1, 0, 5, schema]));
  await send(announce(2, '/Dscomm/Control/Robot/MatchInfo', 'proto:x.W'));
  const until = Date.now() + 4000;
  for (let i = 0; Date.now() < until && i < 40; i++) await send(frame);
  console.log('sent');
});
