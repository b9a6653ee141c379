// The one WebSocket to frc-dashboard: every message checked against the server's zod schema,
// reconnecting with backoff (0.5 s doubling to 5 s).
import { serverMessageSchema } from '@frc-sim/server/wire';
import type { Store } from './store.js';

export function connect(store: Store, url = defaultUrl()): () => void {
  let socket: WebSocket | null = null;
  let backoff = 500;
  let stopped = false;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const open = () => {
    if (stopped) return;
    store.setConnection('connecting');
    socket = new WebSocket(url);
    socket.onopen = () => {
      backoff = 500;
      store.setConnection('open');
    };
    socket.onmessage = (event) => {
      if (store.replaying) return; // a log is open: live data waits until the user goes back
      const parsed = serverMessageSchema.safeParse(JSON.parse(String(event.data)));
      if (!parsed.success) {
        console.warn(
          'frc-dashboard: a message that does not match the wire schema',
          parsed.error.issues[0],
        );
        return;
      }
      if (parsed.data.type === 'snapshot') store.applySnapshot(parsed.data);
      else store.applyEvents(parsed.data.events);
    };
    socket.onclose = () => {
      if (stopped) return;
      store.setConnection('closed');
      timer = setTimeout(open, backoff);
      backoff = Math.min(5000, backoff * 2);
    };
  };
  open();
  return () => {
    stopped = true;
    if (timer) clearTimeout(timer);
    socket?.close();
  };
}

function defaultUrl(): string {
  return `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
}
