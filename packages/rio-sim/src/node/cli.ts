#!/usr/bin/env node
// frc-sim: a simulated roboRIO a Driver Station can drive (issue: rio-sim CLI).
import { ports } from '@frc-sim/proto';
import { FlagError, type FlagSpec, flagHelp, parseFlags, withEnv } from '@frc-sim/proto/node';
import { PortInUseError } from '../bind.js';
import { startRobot } from '../robot.js';
import { type ScenarioName, scenarioNames, scenarios } from '../scenarios.js';

const flags: FlagSpec[] = withEnv('FRC_SIM', [
  {
    name: 'team',
    env: 'FRC_SIM_TEAM',
    kind: 'integer',
    default: 9999,
    help: 'team number in the usage report',
  },
  {
    name: 'host',
    env: 'FRC_SIM_HOST',
    kind: 'string',
    default: '127.0.0.1',
    help: 'address to bind; 0.0.0.0 lets a DS on another machine in',
  },
  {
    name: 'udp-port',
    env: 'FRC_SIM_UDP_PORT',
    kind: 'integer',
    default: ports.robotUdp,
    help: 'UDP port for DS control packets',
  },
  {
    name: 'fms-udp-port',
    env: 'FRC_SIM_FMS_UDP_PORT',
    kind: 'integer',
    default: ports.robotUdpFms,
    help: 'UDP port a DS uses on a field',
  },
  {
    name: 'tcp-port',
    env: 'FRC_SIM_TCP_PORT',
    kind: 'integer',
    default: ports.robotTcp,
    help: 'TCP port for the DS',
  },
  {
    name: 'reply-port',
    env: 'FRC_SIM_REPLY_PORT',
    kind: 'integer',
    default: ports.dsUdp,
    help: "UDP port replies go to, at the DS's address",
  },
  {
    name: 'scenario',
    env: 'FRC_SIM_SCENARIO',
    kind: 'string',
    default: 'normal',
    choices: scenarioNames,
    help: 'a fault to replay (see below)',
  },
  {
    name: 'seed',
    env: 'FRC_SIM_SEED',
    kind: 'integer',
    default: 1,
    help: 'seed for the robot model',
  },
  { name: 'code-start', kind: 'duration', default: 2000, help: 'time robot code takes to start' },
  {
    name: 'reboot-time',
    kind: 'duration',
    default: 5000,
    help: 'time a reboot keeps the roboRIO silent',
  },
  { name: 'quiet', kind: 'boolean', help: 'no status line' },
]);

const usage = `frc-sim: a simulated roboRIO that a Driver Station (the NI DS, frc-ds, any DS library) can drive

Usage: frc-sim [flags]

${flagHelp(flags)}

Scenarios:
${scenarioNames.map((n) => `  ${n.padEnd(12)} ${scenarios[n].description}`).join('\n')}

It replies to DS packets, serves TCP 1740, runs a 4-motor drivetrain behind the FPGA watchdog and
prints a status line each second. Ctrl-C stops it. Exit codes: 0 ok, 1 a port in use, 2 usage error.`;

async function main(argv: string[]): Promise<number> {
  let values: ReturnType<typeof parseFlags>;
  try {
    values = parseFlags(flags, argv);
  } catch (error) {
    if (!(error instanceof FlagError)) throw error;
    process.stderr.write(`frc-sim: ${error.message} (see frc-sim --help)\n`);
    return 2;
  }
  if (values.help) {
    console.log(usage);
    return 0;
  }
  let robot: Awaited<ReturnType<typeof startRobot>>;
  try {
    robot = await startRobot({
      host: values.host as string,
      udpPort: values['udp-port'] as number,
      fmsUdpPort: values['fms-udp-port'] as number,
      tcpPort: values['tcp-port'] as number,
      replyPort: values['reply-port'] as number,
      teamNumber: values.team as number,
      scenario: values.scenario as ScenarioName,
      seed: values.seed as number,
      codeStartMs: values['code-start'] as number,
      rebootMs: values['reboot-time'] as number,
    });
  } catch (error) {
    if (error instanceof PortInUseError) {
      process.stderr.write(`frc-sim: ${error.message}\n`);
      return 1;
    }
    throw error;
  }
  const host = values.host as string;
  console.log(
    `frc-sim: roboRIO for team ${values.team} (${values.scenario}) on ${host}: UDP ${robot.ports.udp}${robot.ports.fmsUdp ? ` and ${robot.ports.fmsUdp}` : ''}, TCP ${robot.ports.tcp}; replies to port ${values['reply-port']}`,
  );
  robot.on('garbage', ({ transport, reason }) => {
    if (!values.quiet)
      process.stderr.write(`frc-sim: ignored a bad ${transport} message: ${reason}\n`);
  });
  const started = performance.now();
  let lastPackets = 0;
  const status = setInterval(() => {
    if (values.quiet) return;
    const s = robot.state;
    const rate = s.counts.packets - lastPackets;
    lastPackets = s.counts.packets;
    const t = ((performance.now() - started) / 1000).toFixed(0).padStart(4);
    const mode = s.estop ? 'E-STOPPED' : `${s.mode} ${s.enabled ? 'enabled' : 'disabled'}`;
    const link = s.dsLinkAlive ? `DS link up (${s.dsAddress}, ${rate} pkt/s)` : 'no DS';
    console.log(
      `${t}s ${s.phase.padEnd(12)} ${mode.padEnd(20)} battery ${s.battery.toFixed(2)} V${s.brownout ? ' BROWNOUT' : ''} | ${link} | TCP ${s.tcpClients}`,
    );
  }, 1000);
  const stop = async () => {
    clearInterval(status);
    await robot.close();
    process.exit(0);
  };
  process.once('SIGINT', stop);
  process.once('SIGTERM', stop);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    if (code !== 0) process.exit(code);
  },
  (error: Error) => {
    process.stderr.write(`frc-sim: ${error.message}\n`);
    process.exit(1);
  },
);
