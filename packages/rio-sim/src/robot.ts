// The simulated roboRIO on the network: answers DS control packets on UDP 1110 (and 1115) at
// the sender's address, port 1150, and serves TCP 1740 (WIRE-NOTES "DS -> roboRIO", "roboRIO ->
// DS"; frcture 1.1-1.2). The sockets and the 20 ms timer; the robot itself is roborio.ts, its
// reply reply-packet.ts.
import { createServer, type Server } from 'node:net';
import { listen, Metronome, portInUse, UdpPort } from '@frc-sim/node';
import { DsToRioView, isDecodeError, type RioToDsFrame } from '@frc-sim/proto';
import { PreparedTags, REPLY_BYTES } from './reply-packet.js';
import { RoboRio, type RobotOptions } from './roborio.js';
import { TcpSessions } from './tcp-sessions.js';

const TICK_MS = 20;

export class Robot extends RoboRio {
  readonly ports = { udp: 0, fmsUdp: null as number | null, tcp: 0 };
  private sockets: UdpPort[] = [];
  private server: Server | null = null;
  private readonly tcp: TcpSessions;
  private loop: Metronome | null = null;
  private replyCount = 0;
  /** Each control packet is read in place (issue 25), one view for all of them. */
  private readonly packet = new DsToRioView();
  private readonly replies = new ReplyBuffers();
  private readonly tags = new PreparedTags(this.readings);

  constructor(options: RobotOptions = {}) {
    super(options);
    this.tcp = new TcpSessions(
      {
        open: (send, address) => this.welcome(send, address),
        frame: (bytes) => this.onFrame(bytes),
        garbage: (reason) => {
          this.state.counts.tcpGarbage++;
          this.emit('garbage', { transport: 'tcp', reason });
        },
        count: (n) => {
          const was = this.state.tcpClients;
          this.state.tcpClients = n;
          if (n < was) this.emit('dsDisconnected');
        },
        dropped: (reason) => {
          this.state.counts.tcpDropped++;
          this.emit('garbage', { transport: 'tcp', reason });
        },
        skipped: () => this.state.counts.tcpSkipped++,
      },
      this.options.tcpLimits,
    );
  }

  /** Binds every port (one clear PortInUseError if one is taken), then boots. */
  async start(): Promise<void> {
    const { host } = this.options;
    const holders = 'another frc-sim, a WPILib simulated robot or a real roboRIO tool';
    const udpOn = async (port: number, flag: string) => {
      try {
        return await UdpPort.open(port, host);
      } catch (error) {
        throw portInUse(error, { transport: 'udp', port, host, holders, flag }) ?? error;
      }
    };
    try {
      const udp = await udpOn(this.options.udpPort, '--udp-port');
      this.sockets.push(udp);
      this.ports.udp = udp.address().port;
      if (this.options.fmsUdpPort !== false) {
        const fms = await udpOn(this.options.fmsUdpPort, '--fms-udp-port');
        this.sockets.push(fms);
        this.ports.fmsUdp = fms.address().port;
      }
      const server = createServer((s) => this.tcp.accept(s));
      const port = this.options.tcpPort;
      await listen(server, port, host).catch((error) => {
        throw (
          portInUse(error, { transport: 'tcp', port, host, holders, flag: '--tcp-port' }) ?? error
        );
      });
      this.server = server;
    } catch (error) {
      await this.close();
      throw error;
    }
    const address = this.server.address();
    this.ports.tcp = typeof address === 'object' && address ? address.port : 0;
    for (const socket of this.sockets) {
      socket.on('message', (msg, rinfo) => this.onPacket(msg, rinfo.address));
      socket.on('reopened', () => this.state.counts.udpReopens++);
    }
    // A fixed-deadline loop: setInterval(20) on Windows' 15.6 ms grain ticks about 32 times a
    // second, three ticks inside the 100 ms watchdog.
    this.lastTickMs = this.options.clock.now();
    // After each tick the next reply's tags are encoded from the moved model (reply-packet.ts).
    const tick = () => {
      this.tick();
      this.tags.prepare(this.replyCount);
    };
    this.loop = new Metronome(TICK_MS, tick, this.options.clock);
    this.loop.start();
    this.boot();
  }

  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    this.loop?.stop();
    this.stopTimers();
    this.tcp.destroyAll();
    await Promise.all(this.sockets.map((s) => s.close()));
    this.sockets = [];
    const server = this.server;
    this.server = null;
    if (server) await new Promise<void>((r) => server.close(() => r()));
    this.removeAllListeners();
  }

  protected broadcast(frame: RioToDsFrame): void {
    this.tcp.broadcast(frame);
  }

  protected dropSessions(): void {
    this.tcp.destroyAll();
  }

  private onPacket(msg: Buffer, address: string): void {
    const s = this.state;
    if (s.phase === 'booting') return; // a rebooting roboRIO answers nothing
    let packet: DsToRioView;
    try {
      packet = this.packet.wrap(msg);
    } catch (error) {
      if (!isDecodeError(error)) throw error;
      s.counts.garbage++;
      this.emit('garbage', { transport: 'udp', reason: error.message });
      return;
    }
    // The reply before the joysticks are compared and the requests acted on: its datagram leaves
    // first (issue 25: at 50 Hz each runs on a CPU just woken, microseconds apiece).
    this.takeControl(packet, address);
    this.reply(packet, address);
    this.takeJoysticks(packet);
    this.takeRequests(packet);
  }

  private reply(packet: DsToRioView, address: string): void {
    const s = this.state;
    const buf = this.replies.take();
    const bytes = buf.subarray(0, this.tags.write(buf, s, packet.sequence, this.replyCount++));
    const socket = this.sockets[0];
    const send = () => {
      if (this.closed) return this.replies.give(buf);
      socket.send(bytes, this.options.replyPort, address, () => this.replies.give(buf));
      s.counts.replies++;
    };
    const dropShare = this.scenario.dropShare ?? 0;
    const delayShare = this.scenario.delayShare ?? 0;
    const roll = this.random() / 0x100000000;
    if (roll < dropShare) {
      s.counts.repliesDropped++;
      this.replies.give(buf);
    } else if (roll < dropShare + delayShare) {
      this.later(20 + (this.random() % 60), send);
    } else {
      send();
    }
  }
}

/** Starts a simulated roboRIO; resolves once every port is bound. */
export async function startRobot(options: RobotOptions = {}): Promise<Robot> {
  const robot = new Robot(options);
  await robot.start();
  return robot;
}

/**
 * The reply buffers: a reply is encoded into one that no send still holds (a send keeps its bytes
 * until its callback, a delayed reply for up to 80 ms), so replies cost no allocation; past the
 * pool's size a send in flight gets a buffer of its own.
 */
class ReplyBuffers {
  private readonly free: Uint8Array[] = [];

  take(): Uint8Array {
    const buf = this.free.pop();
    if (buf) return buf;
    return new Uint8Array(REPLY_BYTES);
  }

  give(buf: Uint8Array): void {
    if (this.free.length < 16) this.free.push(buf);
  }
}
