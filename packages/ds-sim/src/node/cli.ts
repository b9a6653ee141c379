#!/usr/bin/env node
// frc-ds: a Driver Station on the command line (issue: ds-sim CLI).
import type { Alliance, Mode } from '@frc-sim/proto';
import { ports, teamToRobotAddress } from '@frc-sim/proto';
import { FlagError, type FlagSpec, flagHelp, parseFlags, withEnv } from '@frc-sim/proto/node';
import { DashboardMirror } from '../dashboard-mirror.js';
import { connect, type DriverStation } from '../driver-station.js';
import { FmsLink } from '../fms-link.js';

const modes = ['teleop', 'autonomous', 'test'] as const;
const flags: FlagSpec[] = withEnv('FRC_DS', [
  {
    name: 'robot',
    env: 'FRC_DS_ROBOT',
    kind: 'string',
    default: '127.0.0.1',
    help: "the robot's address; 'team' means 10.TE.AM.2 from --team",
  },
  {
    name: 'team',
    env: 'FRC_DS_TEAM',
    kind: 'integer',
    default: 9999,
    help: 'team number (FMS and usage)',
  },
  {
    name: 'station',
    env: 'FRC_DS_STATION',
    kind: 'string',
    default: 'red1',
    choices: ['red1', 'red2', 'red3', 'blue1', 'blue2', 'blue3'],
    help: 'alliance station',
  },
  {
    name: 'enable',
    kind: 'string',
    choices: modes,
    help: 'enable in this mode once the robot has code (never by default)',
  },
  {
    name: 'joystick',
    kind: 'string',
    default: 'none',
    choices: ['none', 'keyboard'],
    help: 'keyboard: w/s drive, a/d turn, e enable/disable, space e-stop, q quit',
  },
  { name: 'game-data', kind: 'string', help: 'game data to send' },
  {
    name: 'dashboard',
    env: 'FRC_DS_DASHBOARD',
    kind: 'string',
    default: '127.0.0.1',
    help: "dashboard host for the mirror, or 'none'",
  },
  { name: 'fms', env: 'FRC_DS_FMS', kind: 'string', help: "an FMS's address (none by default)" },
  {
    name: 'duration',
    kind: 'duration',
    help: 'stop after this long (runs until Ctrl-C by default)',
  },
  { name: 'robot-udp-port', kind: 'integer', default: ports.robotUdp, help: "robot's UDP port" },
  { name: 'robot-tcp-port', kind: 'integer', default: ports.robotTcp, help: "robot's TCP port" },
  {
    name: 'reply-port',
    kind: 'integer',
    default: ports.dsUdp,
    help: 'local UDP port for robot replies',
  },
  {
    name: 'dashboard-control-port',
    kind: 'integer',
    default: ports.dashboardControlUdp,
    help: 'mirror of control packets',
  },
  {
    name: 'dashboard-status-port',
    kind: 'integer',
    default: ports.dashboardStatusUdp,
    help: 'mirror of robot replies',
  },
  {
    name: 'dashboard-tcp-port',
    kind: 'integer',
    default: ports.dashboardTcp,
    help: "the dashboard's TCP port",
  },
  {
    name: 'status-port',
    kind: 'integer',
    default: ports.dsStatusTcp,
    help: 'where this DS serves the JSON status line',
  },
  { name: 'fms-tcp-port', kind: 'integer', default: ports.fmsTcp, help: "the FMS's TCP port" },
  {
    name: 'fms-udp-port',
    kind: 'integer',
    default: ports.fmsUdp,
    help: "the FMS's UDP port for DS status",
  },
  {
    name: 'fms-control-port',
    kind: 'integer',
    default: ports.dsFmsUdp,
    help: 'local UDP port for FMS control',
  },
  { name: 'quiet', kind: 'boolean', help: 'no status line' },
]);

const usage = `frc-ds: a Driver Station client for a roboRIO (real or frc-sim)

Usage: frc-ds [flags]

${flagHelp(flags)}

It sends control packets every 20 ms, answers the robot's date request, keeps TCP 1740 open,
mirrors everything to a dashboard (UDP 1164/1166, TCP 1741, JSON on 1742) and prints a status line
each second. Enabling needs --enable or the keyboard; losing the link disables.
Exit codes: 0 ok, 1 a port in use, 2 usage error.`;

function station(name: string): Alliance {
  return {
    color: name.startsWith('red') ? 'red' : 'blue',
    position: Number(name.at(-1)) as 1 | 2 | 3,
  };
}

function keyboard(ds: DriverStation, quit: () => void): void {
  if (!process.stdin.isTTY) throw new FlagError('--joystick keyboard needs a terminal');
  process.stdin.setRawMode(true);
  process.stdin.resume();
  const axes = [0, 0, 0, 0, 0, 0];
  let releaseAt = 0;
  ds.setJoystick(
    0,
    { axes, buttons: new Array(10).fill(false), povs: [-1] },
    { name: 'frc-ds keyboard', joystickType: 20 },
  );
  setInterval(() => {
    if (Date.now() > releaseAt && axes.some((a) => a !== 0)) {
      axes.fill(0);
      ds.setJoystick(0, { axes: [...axes], buttons: new Array(10).fill(false), povs: [-1] });
    }
  }, 50);
  process.stdin.on('data', (data: Buffer) => {
    const key = data.toString();
    if (key === 'q' || key === '\u0003') return quit();
    if (key === ' ') return ds.estop();
    if (key === 'e') {
      if (ds.state.enabled) ds.disable();
      else if (!ds.enable())
        console.log(
          'frc-ds: cannot enable (no comms, no robot code, e-stopped, or an FMS in charge)',
        );
      return;
    }
    const moves: Record<string, [number, number]> = {
      w: [1, -127],
      s: [1, 127],
      a: [4, -127],
      d: [4, 127],
    };
    const move = moves[key];
    if (!move) return;
    axes[move[0]] = move[1];
    releaseAt = Date.now() + 200;
    ds.setJoystick(0, { axes: [...axes], buttons: new Array(10).fill(false), povs: [-1] });
  });
}

async function main(argv: string[]): Promise<number> {
  let v: ReturnType<typeof parseFlags>;
  try {
    v = parseFlags(flags, argv);
  } catch (error) {
    if (!(error instanceof FlagError)) throw error;
    process.stderr.write(`frc-ds: ${error.message} (see frc-ds --help)\n`);
    return 2;
  }
  if (v.help) {
    console.log(usage);
    return 0;
  }
  // Only a user naming it sends anywhere but loopback: 'team' is the radio network's robot address.
  if (v.robot === 'team') v.robot = teamToRobotAddress(v.team as number);
  let ds: DriverStation;
  try {
    ds = await connect({
      robot: v.robot as string,
      robotUdpPort: v['robot-udp-port'] as number,
      robotTcpPort: v['robot-tcp-port'] as number,
      replyPort: v['reply-port'] as number,
      teamNumber: v.team as number,
      alliance: station(v.station as string),
    });
  } catch (error) {
    if ((error as NodeJS.ErrnoException).code === 'EADDRINUSE') {
      process.stderr.write(
        `frc-ds: UDP port ${v['reply-port']} is in use (the NI Driver Station or another frc-ds may hold it); pick another with --reply-port\n`,
      );
      return 1;
    }
    throw error;
  }
  const closers: (() => Promise<void>)[] = [() => ds.close()];
  if (v.dashboard !== 'none') {
    const mirror = new DashboardMirror(ds, {
      dashboard: v.dashboard as string,
      controlPort: v['dashboard-control-port'] as number,
      statusPort: v['dashboard-status-port'] as number,
      tcpPort: v['dashboard-tcp-port'] as number,
      jsonPort: v['status-port'] as number,
    });
    try {
      await mirror.start();
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code !== 'EADDRINUSE') throw error;
      process.stderr.write(
        `frc-ds: TCP port ${v['status-port']} is in use (the NI Driver Station may hold it); the JSON status line is off, see --status-port\n`,
      );
      const copiesOnly = new DashboardMirror(ds, {
        dashboard: v.dashboard as string,
        controlPort: v['dashboard-control-port'] as number,
        statusPort: v['dashboard-status-port'] as number,
        tcpPort: v['dashboard-tcp-port'] as number,
        jsonPort: false,
      });
      await copiesOnly.start();
      closers.push(() => copiesOnly.close());
    }
    closers.push(() => mirror.close());
  }
  if (v.fms) {
    const fms = new FmsLink(ds, {
      fms: v.fms as string,
      tcpPort: v['fms-tcp-port'] as number,
      udpPort: v['fms-udp-port'] as number,
      controlPort: v['fms-control-port'] as number,
    });
    await fms.start();
    closers.push(() => fms.close());
  }
  if (v['game-data']) ds.setGameData(v['game-data'] as string);
  console.log(
    `frc-ds: driving ${v.robot} (UDP ${v['robot-udp-port']}, TCP ${v['robot-tcp-port']}), replies on ${ds.replyPort}${v.dashboard !== 'none' ? `, mirror to ${v.dashboard}` : ''}${v.fms ? `, FMS ${v.fms}` : ''}`,
  );
  ds.on('console', (f) => {
    if (v.quiet) return;
    if (f.type === 'stdout')
      process.stdout.write(`[robot] ${f.message.endsWith('\n') ? f.message : `${f.message}\n`}`);
    else if (f.type === 'error')
      console.log(
        `[robot ${f.isError ? 'ERROR' : 'warning'} ${f.code}] ${f.details.trim()} ${f.location}`,
      );
  });
  const wanted = v.enable as Mode | undefined;
  let enabledOnce = false;
  const started = Date.now();
  const status = setInterval(() => {
    const s = ds.state;
    if (wanted && !enabledOnce && s.comms && s.robotCode) enabledOnce = ds.enable(wanted);
    if (v.quiet) return;
    const t = `${Math.round((Date.now() - started) / 1000)}s`.padStart(5);
    const mode = s.estop ? 'E-STOP' : `${s.mode} ${s.enabled ? 'enabled' : 'disabled'}`;
    const link = s.comms
      ? `trip ${s.tripMs.toFixed(1)} ms, lost ${s.lostPercent.toFixed(0)} %`
      : 'no comms';
    console.log(
      `${t} ${mode.padEnd(20)} code ${s.robotCode ? 'yes' : 'no '} | battery ${s.comms ? `${s.battery.toFixed(2)} V` : '-'}${s.brownout ? ' BROWNOUT' : ''} | ${link} | TCP ${s.tcpConnected ? 'up' : 'down'}${s.fmsConnected ? ' | FMS' : ''}`,
    );
  }, 1000);
  const stop = async () => {
    clearInterval(status);
    ds.disable();
    for (const close of closers.reverse()) await close();
    process.exit(0);
  };
  if (v.joystick === 'keyboard') keyboard(ds, () => void stop());
  process.once('SIGINT', () => void stop());
  process.once('SIGTERM', () => void stop());
  if (v.duration) setTimeout(() => void stop(), v.duration as number);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    if (code !== 0) process.exit(code);
  },
  (error: Error) => {
    process.stderr.write(`frc-ds: ${error.message}\n`);
    process.exit(error instanceof FlagError ? 2 : 1);
  },
);
