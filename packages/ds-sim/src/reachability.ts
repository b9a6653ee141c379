// The radio and roboRIO pings a DS reports to the FMS (DS -> FMS status bits 0x10/0x08), measured:
// a host counts as reachable when it answers a TCP connection at all (accepted, or refused with a
// reset), and not when the attempt times out or the network says it cannot reach it. No ICMP (a
// DS has no raw sockets without admin rights); each host has its own address, port and timeout.
import { connect } from 'node:net';

/** What the status packet reports: the latest result of each probe. */
export interface Reachability {
  radio(): boolean;
  rio(): boolean;
}

export interface ProbeTarget {
  host: string;
  port: number;
}

/** One attempt: true when the host answered (connected or refused), false on timeout or no route. */
export type Probe = (target: ProbeTarget, timeoutMs: number) => Promise<boolean>;

export const tcpProbe: Probe = (target, timeoutMs) =>
  new Promise((resolve) => {
    const socket = connect({ host: target.host, port: target.port });
    const done = (reachable: boolean) => {
      clearTimeout(timer);
      socket.destroy();
      resolve(reachable);
    };
    const timer = setTimeout(() => done(false), timeoutMs);
    socket.once('connect', () => done(true));
    socket.once('error', (error: NodeJS.ErrnoException) => done(error.code === 'ECONNREFUSED'));
  });

export interface ReachabilityOptions {
  /** The radio (10.TE.AM.1 port 80 on a robot network); null: not known, reported as 0. */
  radio: ProbeTarget | null;
  /** The roboRIO host; null: not known. */
  rio: ProbeTarget | null;
  timeoutMs?: number;
  everyMs?: number;
  probe?: Probe;
}

/** Probes both hosts every `everyMs` (one attempt each at a time) and keeps the last answers. */
export class ReachabilityProbe implements Reachability {
  private readonly last = { radio: false, rio: false };
  private timer: NodeJS.Timeout | null = null;
  private busy = false;
  private readonly options: Required<Omit<ReachabilityOptions, 'radio' | 'rio'>> &
    Pick<ReachabilityOptions, 'radio' | 'rio'>;

  constructor(options: ReachabilityOptions) {
    this.options = {
      timeoutMs: 500,
      everyMs: 1000,
      probe: tcpProbe,
      ...options,
    };
  }

  radio(): boolean {
    return this.last.radio;
  }
  rio(): boolean {
    return this.last.rio;
  }

  start(): void {
    void this.round();
    this.timer = setInterval(() => void this.round(), this.options.everyMs);
  }

  stop(): void {
    if (this.timer) clearInterval(this.timer);
    this.timer = null;
  }

  /** One probe of each host (skipped while the last round is still out). */
  async round(): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    const { probe, timeoutMs, radio, rio } = this.options;
    const [r, o] = await Promise.all([
      radio ? probe(radio, timeoutMs) : false,
      rio ? probe(rio, timeoutMs) : false,
    ]);
    this.last.radio = r;
    this.last.rio = o;
    this.busy = false;
  }
}
