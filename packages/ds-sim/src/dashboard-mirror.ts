// The DS's dashboard mirror, as the NI DS does for dashboards (frcture 1.5, WIRE-NOTES
// "Dashboard ports"): every control packet copied to UDP 1164 and every reply to UDP 1166 of the
// dashboard host, byte for byte; a client to the dashboard's TCP 1741 with error messages, disable
// counts, rail faults, match info, robot IP and DB mode; the JSON status line on TCP 1742.

import type { Socket } from 'node:dgram';
import { createServer, type Server, type Socket as TcpSocket } from 'node:net';
import { createUdpSocket, listen, ReconnectingTcpClient } from '@frc-sim/node';
import {
  type DsStatus,
  type DsToDashboardFrame,
  encodeDsToDashboardFrame,
  formatDsStatus,
  ipToU32,
  ports,
} from '@frc-sim/proto';
import type { DriverStation } from './driver-station.js';
import type { DsEvents } from './ds-core.js';

export interface MirrorOptions {
  /** Where dashboards run; 127.0.0.1 by default. */
  dashboard?: string;
  controlPort?: number;
  statusPort?: number;
  tcpPort?: number;
  /** Where this DS listens for the JSON status line (1742); false to leave it closed. */
  jsonPort?: number | false;
  jsonHost?: string;
}

const isIpv4 = (s: string) => /^\d+\.\d+\.\d+\.\d+$/.test(s);

export class DashboardMirror {
  private udp: Socket | null = null;
  private readonly tcp: ReconnectingTcpClient;
  private server: Server | null = null;
  private readonly jsonClients = new Set<TcpSocket>();
  /** What was last sent, so each goes out only when it changes. */
  private lastStatus = '';
  private lastMatchInfo = '';
  private lastFaults = '';
  private readonly options: Required<MirrorOptions>;
  private readonly detach: (() => void)[] = [];

  constructor(
    private readonly ds: DriverStation,
    options: MirrorOptions = {},
  ) {
    this.options = {
      dashboard: options.dashboard ?? '127.0.0.1',
      controlPort: options.controlPort ?? ports.dashboardControlUdp,
      statusPort: options.statusPort ?? ports.dashboardStatusUdp,
      tcpPort: options.tcpPort ?? ports.dashboardTcp,
      jsonPort: options.jsonPort ?? ports.dsStatusTcp,
      jsonHost: options.jsonHost ?? '127.0.0.1',
    };
    this.tcp = new ReconnectingTcpClient(
      this.options.dashboard,
      this.options.tcpPort,
      'ds-to-dashboard-tcp',
    );
  }

  /** The port the JSON status line is served on (when bound to 0). */
  get jsonPort(): number {
    const a = this.server?.address();
    return typeof a === 'object' && a ? a.port : 0;
  }

  async start(): Promise<void> {
    this.udp = createUdpSocket(); // sends as soon as asked (sockets.ts)
    this.udp.on('error', () => {});
    const { dashboard, controlPort, statusPort } = this.options;
    this.on('sent', (bytes) => this.udp?.send(bytes, controlPort, dashboard));
    this.on('reply', (_reply, bytes) => this.udp?.send(bytes, statusPort, dashboard));
    this.on('console', (frame) => {
      if (frame.type === 'error')
        this.sendTcp({
          type: 'errorMessage',
          message:
            `${frame.isError ? 'ERROR' : 'Warning'} ${frame.code} ${frame.details} ${frame.location}`.trim(),
        });
      else if (frame.type === 'message')
        this.sendTcp({ type: 'errorMessage', message: frame.message });
    });
    this.on('change', () => {
      this.sendMatchInfo();
      this.sendFaults();
      this.publishStatus();
    });
    this.tcp.on('connect', () => this.onDashboardConnect());
    this.tcp.start();
    if (this.options.jsonPort !== false) {
      const server = createServer((socket) => {
        this.jsonClients.add(socket);
        socket.on('error', () => socket.destroy());
        socket.on('close', () => this.jsonClients.delete(socket));
        socket.write(`${this.statusLine()}\n`);
      });
      await listen(server, this.options.jsonPort as number, this.options.jsonHost);
      this.server = server;
    }
  }

  async close(): Promise<void> {
    for (const off of this.detach.splice(0)) off();
    this.tcp.stop();
    for (const c of this.jsonClients) c.destroy();
    const server = this.server;
    this.server = null;
    if (server) await new Promise<void>((r) => server.close(() => r()));
    const udp = this.udp;
    this.udp = null;
    if (udp) await new Promise<void>((r) => udp.close(() => r()));
  }

  /** Subscribes to a DS event and remembers how to unsubscribe. */
  private on<K extends keyof DsEvents>(event: K, fn: (...args: DsEvents[K]) => void): void {
    type Subscribe = (e: K, f: (...args: DsEvents[K]) => void) => unknown;
    (this.ds.on as Subscribe).call(this.ds, event, fn);
    this.detach.push(() => (this.ds.off as Subscribe).call(this.ds, event, fn));
  }

  private sendTcp(frame: DsToDashboardFrame): void {
    this.tcp.write(encodeDsToDashboardFrame(frame));
  }

  private onDashboardConnect(): void {
    this.lastMatchInfo = '';
    this.sendMatchInfo();
    const robot = this.ds.options.robot;
    if (isIpv4(robot)) this.sendTcp({ type: 'robotIp', robotIp: robot });
    this.sendTcp({ type: 'dbMode', docked: false, simulated: robot.startsWith('127.') });
    this.lastFaults = '';
    this.sendFaults();
  }

  private sendMatchInfo(): void {
    const key = JSON.stringify(this.ds.state.matchInfo);
    if (key === this.lastMatchInfo || !this.tcp.connected) return;
    this.lastMatchInfo = key;
    this.sendTcp({ type: 'matchInfo', ...this.ds.state.matchInfo });
  }

  private sendFaults(): void {
    const { disableFaults, railFaults } = this.ds.state;
    const key = JSON.stringify([disableFaults, railFaults]);
    if (key === this.lastFaults || !this.tcp.connected) return;
    this.lastFaults = key;
    if (disableFaults) this.sendTcp({ type: 'disableCounts', ...disableFaults });
    if (railFaults) this.sendTcp({ type: 'railFaults', ...railFaults });
  }

  private status(): DsStatus {
    const s = this.ds.state;
    const robot = this.ds.options.robot;
    return {
      robotIp: isIpv4(robot) ? ipToU32(robot) : 0,
      dashboardIp: isIpv4(this.options.dashboard) ? ipToU32(this.options.dashboard) : 0,
      fmsConnected: s.fmsConnected,
      robotConnected: s.comms,
      robotCode: s.robotCode,
    };
  }

  private statusLine(): string {
    return formatDsStatus(this.status());
  }

  /** The JSON line goes out whenever one of its values changes (frcture 1.5.4). */
  private publishStatus(): void {
    const line = this.statusLine();
    if (line === this.lastStatus) return;
    this.lastStatus = line;
    for (const c of this.jsonClients) c.write(`${line}\n`);
  }
}
