// The roboRIO behind the sockets: the robot program's phases (booting, code starting, running,
// crashed), its 20 ms tick (the HAL feeding the FPGA watchdog, the model behind the pins), what a
// DS's control packet and tags change, and its console and fault frames (frcture 2.2; WIRE-NOTES
// "DS -> roboRIO"). No sockets: robot.ts binds them and calls in, on an injected clock.
import { EventEmitter } from 'node:events';
import { createRandom, Fpga, pwmFromSpeed, speedFromPwm, WatchdogFeeder } from '@frc-sim/fpga-sim';
import { type Clock, systemClock } from '@frc-sim/node';
import {
  allianceOf,
  type CanTag,
  type DateFields,
  type DsToRio,
  type DsToRioView,
  decodeDsToRio,
  decodeDsToRioFrame,
  dsToRioTags,
  idOfType,
  type JoystickDescriptorFrame,
  type JoystickTag,
  type MatchInfoFrame,
  type Mode,
  ports,
  type RioToDsFrame,
  requestBits,
} from '@frc-sim/proto';
import { RobotModel } from './model.js';
import type { RobotReadings } from './reply-packet.js';
import { motorCommands, robotUsage, robotVersions } from './robot-program.js';
import { type Scenario, type ScenarioName, scenarios } from './scenarios.js';
import type { TcpSessionLimits } from './tcp-sessions.js';

export interface RobotOptions {
  /** Address to bind; 127.0.0.1 by default, 0.0.0.0 to let a DS on another machine in. */
  host?: string;
  /** UDP port for DS packets (0 = any free port). */
  udpPort?: number;
  /** The second UDP port a DS uses on an FMS; false to leave it closed. */
  fmsUdpPort?: number | false;
  tcpPort?: number;
  /** Replies go to the sender's address at this port, whatever port the DS sent from. */
  replyPort?: number;
  teamNumber?: number;
  /** A scenario by name, or your own (e.g. `{ ...scenarios['code-crash'], crashAfterSeconds: 1 }`). */
  scenario?: ScenarioName | Scenario;
  seed?: number;
  /** How long robot code takes to start, ms. */
  codeStartMs?: number;
  /** How long a reboot leaves the roboRIO silent, ms. */
  rebootMs?: number;
  /** DS silence after which the robot disables, ms. */
  silenceMs?: number;
  /** The clock the 20 ms tick and every timing follow (tests give it Windows' 15.6 ms grain). */
  clock?: Clock;
  /** TCP 1740's connection count and the bytes queued for a DS that does not read. */
  tcpLimits?: TcpSessionLimits;
}

export type RobotPhase = 'booting' | 'codeStarting' | 'running' | 'crashed' | 'noCode';

export interface RobotState {
  phase: RobotPhase;
  enabled: boolean;
  mode: Mode;
  estop: boolean;
  brownout: boolean;
  battery: number;
  requestDate: boolean;
  dsLinkAlive: boolean;
  dsAddress: string | null;
  lastSequence: number | null;
  joysticks: JoystickTag[];
  descriptors: (JoystickDescriptorFrame | null)[];
  matchInfo: MatchInfoFrame | null;
  gameData: string;
  /** The station and FMS bit of the DS's last control packet (what robot code reads). */
  alliance: DsToRio['alliance'] | null;
  fmsConnected: boolean;
  date: DateFields | null;
  timezone: string | null;
  tcpClients: number;
  counts: {
    /** 20 ms ticks of the robot program run (50 a second, whatever the timer grain). */
    ticks: number;
    /** Times a UDP socket was bound again after a receive error (udp-port.ts). */
    udpReopens: number;
    packets: number;
    garbage: number;
    replies: number;
    repliesDropped: number;
    tcpFrames: number;
    tcpGarbage: number;
    /** TCP connections refused (too many) or dropped (not reading). */
    tcpDropped: number;
    /** Frames a DS missed because too much already waited for it (it reads, but fell behind). */
    tcpSkipped: number;
  };
  disableFaults: { comms: number; twelveVolt: number };
  railFaults: { sixVolt: number; fiveVolt: number; threeThreeVolt: number };
  /** The CAN figures last reported to the DS (about once a second), null before the first. */
  can: Omit<CanTag, 'type'> | null;
}

export interface RobotEvents {
  enabled: [{ enabled: boolean; mode: Mode }];
  estop: [];
  joysticks: [JoystickTag[]];
  descriptor: [JoystickDescriptorFrame];
  matchInfo: [MatchInfoFrame];
  gameData: [string];
  date: [DateFields, string | null];
  reboot: [];
  booted: [];
  restartCode: [];
  codeStarted: [];
  crashed: [];
  link: [boolean];
  dsConnected: [string];
  dsDisconnected: [];
  garbage: [{ transport: 'udp' | 'tcp'; reason: string }];
  brownout: [boolean];
  console: [RioToDsFrame];
}

const VERSION_REQUEST_DEBOUNCE_MS = 1000;

export abstract class RoboRio extends EventEmitter<RobotEvents> {
  readonly state: RobotState;
  readonly fpga: Fpga;
  readonly model: RobotModel;
  protected readonly options: Required<Omit<RobotOptions, 'fmsUdpPort'>> & {
    fmsUdpPort: number | false;
  };
  protected readonly scenario: Scenario;
  protected readonly random: () => number;
  protected closed = false;
  private readonly feeder: WatchdogFeeder;
  private readonly timers = new Set<unknown>();
  private lastPacketMs = 0;
  protected lastTickMs = 0;
  private phaseSinceMs = 0;
  private enabledSinceMs = 0;
  private feeding = false;
  private consoleSequence = 0;
  private codeStartedMs = 0;
  private lastVersionsMs = Number.NEGATIVE_INFINITY;
  private lastOverrunMs = Number.NEGATIVE_INFINITY;
  private readonly joystickBytes = new JoystickBytes();
  /** The station byte of the last control packet (its alliance object is made on a change). */
  private station = -1;

  constructor(options: RobotOptions) {
    super();
    this.options = {
      host: options.host ?? '127.0.0.1',
      udpPort: options.udpPort ?? ports.robotUdp,
      fmsUdpPort: options.fmsUdpPort ?? ports.robotUdpFms,
      tcpPort: options.tcpPort ?? ports.robotTcp,
      replyPort: options.replyPort ?? ports.dsUdp,
      teamNumber: options.teamNumber ?? 9999,
      scenario: options.scenario ?? 'normal',
      seed: options.seed ?? 1,
      codeStartMs: options.codeStartMs ?? 2000,
      rebootMs: options.rebootMs ?? 5000,
      silenceMs: options.silenceMs ?? 100,
      clock: options.clock ?? systemClock,
      tcpLimits: options.tcpLimits ?? {},
    };
    const chosen = this.options.scenario;
    this.scenario = typeof chosen === 'string' ? scenarios[chosen] : chosen;
    this.random = createRandom(this.options.seed);
    this.fpga = new Fpga({ seed: this.options.seed });
    this.feeder = new WatchdogFeeder(this.fpga.registers, { seed: this.options.seed + 1 });
    this.model = new RobotModel(this.scenario, createRandom(this.options.seed + 2));
    this.state = {
      phase: 'booting',
      enabled: false,
      mode: 'teleop',
      estop: false,
      brownout: false,
      battery: this.model.battery,
      requestDate: true,
      dsLinkAlive: false,
      dsAddress: null,
      lastSequence: null,
      joysticks: [],
      descriptors: new Array(6).fill(null),
      matchInfo: null,
      gameData: '',
      alliance: null,
      fmsConnected: false,
      date: null,
      timezone: null,
      tcpClients: 0,
      counts: {
        ticks: 0,
        udpReopens: 0,
        packets: 0,
        garbage: 0,
        replies: 0,
        repliesDropped: 0,
        tcpFrames: 0,
        tcpGarbage: 0,
        tcpDropped: 0,
        tcpSkipped: 0,
      },
      disableFaults: { comms: 0, twelveVolt: 0 },
      railFaults: { sixVolt: 0, fiveVolt: 0, threeThreeVolt: 0 },
      can: null,
    };
  }

  /** Sends a frame to every DS on TCP 1740. */
  protected abstract broadcast(frame: RioToDsFrame): void;
  /** Drops every TCP session (a reboot). */
  protected abstract dropSessions(): void;

  /** A reboot request: silent for rebootMs, then boots again and asks for the date. */
  reboot(): void {
    if (this.state.phase === 'booting') return;
    this.emit('reboot');
    this.setPhase('booting');
    this.disable();
    this.dropSessions();
    this.later(this.options.rebootMs, () => this.boot());
  }

  /** A restart-code request: the robot program starts again. */
  restartCode(): void {
    if (this.state.phase === 'booting' || this.scenario.noCode) return;
    this.emit('restartCode');
    this.disable();
    this.setPhase('codeStarting');
  }

  /** Prints to the DS console as the robot program would (TCP 0x0c). */
  printStdout(message: string): void {
    this.console({
      type: 'stdout',
      timestamp: this.codeSeconds(),
      sequence: this.nextSequence(),
      message,
    });
  }

  /** Reports an error or warning to the DS (TCP 0x0b). */
  reportError(
    details: string,
    options: { isError?: boolean; code?: number; location?: string; callStack?: string } = {},
  ): void {
    this.console({
      type: 'error',
      timestamp: this.codeSeconds(),
      sequence: this.nextSequence(),
      occurrences: 1,
      code: options.code ?? 0,
      isError: options.isError ?? true,
      isLVCode: false,
      details,
      location: options.location ?? '',
      callStack: options.callStack ?? '',
    });
  }

  /** Cancels every pending timer (a closing robot). */
  protected stopTimers(): void {
    for (const t of this.timers) this.options.clock.clearTimeout(t);
    this.timers.clear();
  }

  // ---- lifecycle ----

  protected boot(): void {
    this.state.estop = false;
    this.state.requestDate = true;
    this.state.date = null;
    this.emit('booted');
    this.setPhase(this.scenario.noCode ? 'noCode' : 'codeStarting');
  }

  private setPhase(phase: RobotPhase): void {
    this.state.phase = phase;
    this.phaseSinceMs = this.options.clock.now();
    if (phase === 'codeStarting') this.consoleSequence = 0;
  }

  protected later(ms: number, fn: () => void): void {
    const t = this.options.clock.setTimeout(() => {
      this.timers.delete(t);
      if (!this.closed) fn();
    }, ms);
    this.timers.add(t);
  }

  protected tick(): void {
    const now = this.options.clock.now();
    this.state.counts.ticks++;
    const dt = Math.min(200, now - this.lastTickMs);
    this.lastTickMs = now;
    const s = this.state;
    if (s.phase === 'codeStarting' && now - this.phaseSinceMs >= this.options.codeStartMs) {
      this.setPhase('running');
      this.codeStartedMs = now;
      this.emit('codeStarted');
      this.printStdout('********** Robot program starting **********\n');
    }
    if (
      s.phase === 'running' &&
      this.scenario.crashAfterSeconds !== undefined &&
      now - this.codeStartedMs > this.scenario.crashAfterSeconds * 1000
    ) {
      this.crash();
    }
    if (s.dsLinkAlive && now - this.lastPacketMs > this.options.silenceMs) {
      s.dsLinkAlive = false;
      this.emit('link', false);
      if (s.enabled) s.disableFaults.comms++;
      this.disable();
      this.sendFaults();
    }
    // The HAL feeds the watchdog only while enabled with a live DS link (frcture 2.2).
    if (s.enabled && s.dsLinkAlive) {
      this.feeder.feed();
      this.feeding = true;
    } else if (this.feeding) {
      this.feeder.stop();
      this.feeding = false;
    }
    const enabledSeconds = s.enabled ? (now - this.enabledSinceMs) / 1000 : 0;
    const wanted = s.enabled
      ? motorCommands(s.mode, s.joysticks, this.scenario, enabledSeconds)
      : [0, 0, 0, 0];
    // Disabled robot code sends no pulse (raw 0); enabled, the speed as a pulse width.
    for (let i = 0; i < wanted.length; i++) {
      this.fpga.registers.write(`PWM.Hdr${i}`, s.enabled ? pwmFromSpeed(wanted[i]) : 0, 'hal');
    }
    const atPins = [0, 1, 2, 3].map((i) => speedFromPwm(this.fpga.output(`PWM.Hdr${i}`) as number));
    this.model.step(dt, atPins);
    s.battery = this.model.battery;
    if (this.model.brownout !== s.brownout) {
      s.brownout = this.model.brownout;
      this.fpga.watchdog.setPowerAlive(!s.brownout);
      if (s.brownout) {
        s.disableFaults.twelveVolt++;
        s.railFaults.sixVolt++;
        this.sendFaults();
      }
      this.emit('brownout', s.brownout);
    }
    if (this.model.loadedSeconds > 1 && now - this.lastOverrunMs > 2000 && s.phase === 'running') {
      this.lastOverrunMs = now;
      this.reportError('Loop time of 0.02s overrun\n', {
        isError: false,
        code: 1,
        location:
          'edu.wpi.first.wpilibj.IterativeRobotBase.printLoopOverrunMessage(IterativeRobotBase.java:412)',
      });
    }
  }

  private crash(): void {
    this.reportError(
      'Unhandled exception: java.lang.NullPointerException: Cannot invoke "Shooter.spinUp()" because "shooter" is null',
      {
        code: 1,
        location: 'frc.robot.Robot.teleopPeriodic(Robot.java:87)',
        callStack:
          'Error at frc.robot.Robot.teleopPeriodic(Robot.java:87): Unhandled exception\n\tat frc.robot.Robot.teleopPeriodic(Robot.java:87)\n\tat edu.wpi.first.wpilibj.IterativeRobotBase.loopFunc(IterativeRobotBase.java:412)\n\tat edu.wpi.first.wpilibj.TimedRobot.startCompetition(TimedRobot.java:131)\n',
      },
    );
    this.printStdout('Robots should not quit, but yours did!\n');
    this.disable();
    this.setPhase('crashed');
    this.emit('crashed');
    this.later((this.scenario.restartSeconds ?? 4) * 1000, () => {
      if (this.state.phase === 'crashed') this.setPhase('codeStarting');
    });
  }

  private disable(): void {
    if (this.state.enabled) {
      this.state.enabled = false;
      this.emit('enabled', { enabled: false, mode: this.state.mode });
    }
  }

  // ---- what the DS sends ----

  /** A control packet from `address`, read in place: the link is alive, and enable, mode,
   * e-stop and a date are taken (its reply is built from the state after this). */
  protected takeControl(packet: DsToRioView, address: string): void {
    const s = this.state;
    s.counts.packets++;
    this.lastPacketMs = this.options.clock.now();
    s.lastSequence = packet.sequence;
    if (s.dsAddress !== address) s.dsAddress = address;
    if (!s.dsLinkAlive) {
      s.dsLinkAlive = true;
      this.emit('link', true);
    }
    this.applyControl(packet);
    this.applyDate(packet);
  }

  /** The packet's requests, after its reply: reboot, restart code, versions (debounced). */
  protected takeRequests(packet: DsToRioView): void {
    const request = packet.requestByte;
    if (request & requestBits.rebootRoborio) this.reboot();
    else if (request & requestBits.restartCode && this.state.phase !== 'codeStarting')
      this.restartCode();
    if (
      request & requestBits.versionInfo &&
      this.options.clock.now() - this.lastVersionsMs > VERSION_REQUEST_DEBOUNCE_MS
    ) {
      this.lastVersionsMs = this.options.clock.now();
      for (const v of robotVersions) this.broadcast(v);
    }
  }

  private applyControl(packet: DsToRioView): void {
    const s = this.state;
    if (packet.station !== this.station) {
      this.station = packet.station;
      s.alliance = allianceOf(packet.station);
    }
    s.fmsConnected = packet.fmsConnected;
    if (packet.estop && !s.estop) {
      s.estop = true; // latched until reboot
      this.emit('estop');
    }
    // WPILib's robot will not enable unless the DS says it is present (WIRE-NOTES: request 0x10).
    const canEnable =
      !s.estop && s.phase === 'running' && (packet.requestByte & requestBits.dsPresent) !== 0;
    const enabled = packet.enabled && canEnable;
    const modeChanged = packet.mode !== s.mode;
    s.mode = packet.mode;
    if (enabled !== s.enabled || (enabled && modeChanged)) {
      s.enabled = enabled;
      if (enabled) this.enabledSinceMs = this.options.clock.now();
      this.emit('enabled', { enabled, mode: s.mode });
      if (s.phase === 'running')
        this.printStdout(
          enabled ? `${s.mode[0].toUpperCase()}${s.mode.slice(1)} enabled\n` : 'Robot disabled\n',
        );
    }
  }

  /** A date and time zone (once a connection; the reply to their packet asks no more). */
  private applyDate(packet: DsToRioView): void {
    const s = this.state;
    // Those packets are decoded whole; the others are only walked for the two ids.
    let rare = false;
    for (let i = 0; i < packet.tagCount; i++)
      if (packet.tagId(i) === DATE_TAG || packet.tagId(i) === TIMEZONE_TAG) rare = true;
    if (!rare) return;
    const tags = decodeDsToRio(packet.bytes).tags;
    const date = tags.find((t) => t.type === 'date');
    const timezone = tags.find((t) => t.type === 'timezone');
    if (timezone?.type === 'timezone') s.timezone = timezone.timezone;
    if (date?.type === 'date') {
      const { type: _type, ...fields } = date;
      s.date = fields;
      s.requestDate = false;
      this.emit('date', fields, s.timezone);
    }
  }

  /** The packet's joysticks, after its reply (nothing in the reply waits on them). */
  protected takeJoysticks(packet: DsToRioView): void {
    // They change by their bytes (a copy of the last packet's, no objects until they differ).
    if (!this.joystickBytes.changed(packet)) return;
    this.state.joysticks = joysticksOf(packet);
    this.emit('joysticks', this.state.joysticks);
  }

  /** The model's figures for the reply's diagnostic tags (reply-packet.ts says when each is due). */
  protected readonly readings: RobotReadings = {
    cpus: () => this.model.cpus(),
    ramFreeBytes: () => this.model.ramFreeBytes(),
    diskFreeBytes: () => 139_214_848,
    can: () => {
      this.state.can = this.model.can();
      return this.state.can;
    },
    currents: () => [...this.model.currents],
    battery: () => this.state.battery,
  };

  // ---- TCP frames ----

  protected onFrame(frame: Uint8Array): void {
    const s = this.state;
    let decoded: ReturnType<typeof decodeDsToRioFrame>;
    try {
      decoded = decodeDsToRioFrame(frame);
    } catch (error) {
      s.counts.tcpGarbage++;
      this.emit('garbage', { transport: 'tcp', reason: (error as Error).message });
      return;
    }
    s.counts.tcpFrames++;
    if (decoded.type === 'joystickDescriptor') {
      if (decoded.index < s.descriptors.length) s.descriptors[decoded.index] = decoded;
      this.emit('descriptor', decoded);
    } else if (decoded.type === 'matchInfo') {
      s.matchInfo = decoded;
      this.emit('matchInfo', decoded);
    } else if (decoded.type === 'gameData') {
      s.gameData = decoded.gameData;
      this.emit('gameData', decoded.gameData);
    }
  }

  private sendFaults(send: (frame: RioToDsFrame) => void = (f) => this.broadcast(f)): void {
    const { disableFaults, railFaults } = this.state;
    send({ type: 'disableFaults', ...disableFaults });
    send({ type: 'railFaults', ...railFaults });
  }

  private console(frame: RioToDsFrame): void {
    this.emit('console', frame);
    this.broadcast(frame);
  }

  /** A fresh session: versions, the usage report, the 0x0d frame seen on real robots, faults. */
  protected welcome(send: (frame: RioToDsFrame) => void, remoteAddress: string): boolean {
    if (this.state.phase === 'booting' || this.closed) return false;
    this.emit('dsConnected', remoteAddress);
    for (const v of robotVersions) send(v);
    send({ type: 'usageReport', teamNumber: this.options.teamNumber, entries: robotUsage() });
    send({ type: 'unknown', id: 0x0d, data: '0000040404' });
    this.sendFaults(send);
    return true;
  }

  /** Stdout and error frames share one sequence counter (WIRE-NOTES). */
  private nextSequence(): number {
    this.consoleSequence = (this.consoleSequence + 1) & 0xffff;
    return this.consoleSequence;
  }

  private codeSeconds(): number {
    return this.state.phase === 'running' || this.state.phase === 'crashed'
      ? (this.options.clock.now() - this.codeStartedMs) / 1000
      : 0;
  }
}

/** DS -> roboRIO tag ids of the date and the time zone (proto's tag table). */
const DATE_TAG = idOfType(dsToRioTags, 'date');
const TIMEZONE_TAG = idOfType(dsToRioTags, 'timezone');

/** The joystick tags of a packet as objects (only when they changed). */
function joysticksOf(v: DsToRioView): JoystickTag[] {
  const out: JoystickTag[] = [];
  for (let i = 0; i < v.tagCount; i++) {
    if (!v.isJoystick(i)) continue;
    const tag: JoystickTag = {
      type: 'joystick',
      axes: Array.from({ length: v.axisCount(i) }, (_, k) => v.axis(i, k)),
      buttons: Array.from({ length: v.buttonCount(i) }, (_, k) => v.button(i, k)),
      povs: Array.from({ length: v.povCount(i) }, (_, k) => v.pov(i, k)),
    };
    if (v.isEmptyJoystick(i)) tag.empty = true;
    out.push(tag);
  }
  return out;
}

/** The last packet's joystick tags' bytes, to tell a change without decoding (issue 25). */
class JoystickBytes {
  private last = new Uint8Array(256);
  private length = -1;

  /** Whether this packet's joystick tags differ from the last one's (and keeps them). */
  changed(v: DsToRioView): boolean {
    const b = v.bytes;
    let n = 0;
    let differs = false;
    for (let i = 0; i < v.tagCount; i++) {
      if (!v.isJoystick(i)) continue;
      // The size byte too: an empty slot and the next slot's bytes stay told apart.
      const from = v.tagStart(i) - 2;
      const to = v.tagEnd(i);
      if (n + to - from > this.last.length) {
        const grown = new Uint8Array(2 * (n + to - from));
        grown.set(this.last.subarray(0, n));
        this.last = grown;
      }
      for (let k = from; k < to; k++, n++) {
        if (this.last[n] !== b[k]) {
          differs = true;
          this.last[n] = b[k];
        }
      }
    }
    differs ||= n !== this.length;
    this.length = n;
    return differs;
  }
}
