// A source turns sockets or files into hub events. It knows the hub, never a sink.
import type { Hub } from '../hub/hub.js';
import type { LinkObserver } from './link-observer.js';

export interface Source {
  /** The metrics label: 'ds-ports' | 'robot' | 'demo' | 'fms' | 'replay'. */
  readonly name: string;
  /** A busy port is reported (one line) and counted, not thrown. */
  start(hub: Hub): Promise<void>;
  stop(): Promise<void>;
  /** The decode path of a source of DS traffic (its recent packets feed GET /api/packets). */
  readonly observer?: LinkObserver;
}
