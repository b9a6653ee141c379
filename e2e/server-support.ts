// A server on free ports for e2e stories, and a WebSocket client that keeps every message.
import {
  buildApp,
  DsPortsSource,
  Hub,
  type HubEvent,
  type ServerMessage,
  type Source,
  serverMessageSchema,
} from '@frc-sim/server';
import WebSocket from 'ws';

export async function startServer(
  extra: Source[] = [],
  hubOptions: ConstructorParameters<typeof Hub>[0] = {},
) {
  const hub = new Hub(hubOptions);
  const dsPorts = new DsPortsSource({
    controlPort: 0,
    statusPort: 0,
    tcpPort: 0,
    dsStatusPort: false,
  });
  const sources: Source[] = [dsPorts, ...extra];
  for (const s of sources) await s.start(hub);
  const app = await buildApp({
    hub,
    sources: () => sources,
    allowedOrigins: new Set(['http://127.0.0.1']),
  });
  await app.listen({ host: '127.0.0.1', port: 0 });
  const port = (app.server.address() as { port: number }).port;
  return {
    hub,
    dsPorts,
    app,
    url: `ws://127.0.0.1:${port}/ws`,
    http: `http://127.0.0.1:${port}`,
    async close() {
      await app.close();
      for (const s of sources) await s.stop();
    },
  };
}

/** A WebSocket client that validates every message against the wire schema. */
export async function wsClient(url: string, headers: Record<string, string> = {}) {
  const messages: ServerMessage[] = [];
  const events: HubEvent[] = [];
  const ws = new WebSocket(url, { headers });
  ws.on('message', (data) => {
    const message = serverMessageSchema.parse(JSON.parse(String(data)));
    messages.push(message);
    if (message.type === 'events') events.push(...message.events);
  });
  await new Promise<void>((resolve, reject) => {
    ws.once('open', () => resolve());
    ws.once('error', reject);
  });
  return { ws, messages, events, close: () => ws.close() };
}
