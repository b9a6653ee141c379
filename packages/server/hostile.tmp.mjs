import { encode } from '@msgpack/msgpack';
import { WebSocketServer } from 'ws';

const mode = process.argv[2];
const server = new WebSocketServer({
  host: '127.0.0.1',
  port: 47123,
  maxPayload: 64 << 20,
  handleProtocols: (o) => [...o][0],
});
const announce = (id, name, type, properties = {}) =>
  JSON.stringify([{ method: 'announce', params: { id, name, type, properties } }]);
server.on('connection', async (ws) => {
  const send = (d) => new Promise((r) => ws.send(d, () => r()));
  if (mode === 'props') {
    const big = announce(100, `/Dscomm/junk/0`, 'double', { blob: 'p'.repeat(3_500_000) });
    for (let i = 0; i < 100; i++) await send(big);
    const keys = Object.fromEntries(Array.from({ length: 60_000 }, (_, k) => [`k${k}`, k]));
    const upd = JSON.stringify([
      { method: 'properties', params: { name: '/Dscomm/junk/0', update: keys } },
    ]);
    for (let i = 0; i < 100; i++) await send(upd);
  } else if (mode === 'alerts') {
    const text = encode([0, 0, 4, 'A'.repeat(1 << 20)]);
    for (let i = 0; i < 300; i++) {
      await send(announce(1000 + i, `/Dscomm/Alerts/g/0/alert${i}/text`, 'string'));
      text[1] = 0xcd;
      await send(encode([1000 + i, 0, 4, 'A'.repeat(1 << 20)]));
    }
  }
  console.log('sent');
});
