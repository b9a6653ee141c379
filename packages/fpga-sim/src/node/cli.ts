#!/usr/bin/env node
import { WatchdogFeeder } from '../feeder.js';
// frc-fpga: inspect the register table and run the system watchdog (frcture chapter 2).
import { Fpga } from '../fpga.js';
import { registerTable } from '../register-table.js';
import { typeText } from '../type-text.js';
import type { RegisterType } from '../types.js';

const help = `frc-fpga: the roboRIO FPGA register map and system watchdog, simulated

Usage:
  frc-fpga registers [--json] [--fields]   every register: index, name, offset, direction, type
  frc-fpga watchdog [--feed-for 5s] [--period 20ms] [--timeout 100ms] [--fault] [--zero-masks] [--seed N]
                                          feed the watchdog like the HAL, then stop and watch it expire
  frc-fpga --help

--fault turns on the 2019 zero-response fault; --zero-masks lets the feeder use a 0 mask as the
2019 HAL did (together they reproduce its 1-in-65,536 deaths). Exit codes: 0 ok, 2 usage error.`;

function duration(text: string | undefined, fallbackMs: number, flag: string): number {
  if (text === undefined) return fallbackMs;
  const m = /^(\d+(?:\.\d+)?)(ms|s|m)?$/.exec(text);
  if (!m) throw new Error(`${flag}: '${text}' is not a duration like 5s or 20ms`);
  return Number(m[1]) * (m[2] === 'ms' ? 1 : m[2] === 'm' ? 60_000 : 1000);
}

function flag(args: string[], name: string): string | undefined {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
}

function fieldLines(type: RegisterType, depth: number, out: string[]): void {
  const fields =
    type.kind === 'cluster'
      ? type.fields
      : type.kind === 'array' && type.element.kind === 'cluster'
        ? type.element.fields
        : [];
  for (const f of fields) {
    out.push(`${'  '.repeat(depth)}${f.index.padEnd(10)} ${f.name.padEnd(24)} ${typeText(f.type)}`);
    fieldLines(f.type, depth + 1, out);
  }
}

async function watchdog(args: string[]): Promise<void> {
  const feedMs = duration(flag(args, '--feed-for'), 5000, '--feed-for');
  const periodMs = duration(flag(args, '--period'), 20, '--period');
  const timeoutMs = duration(flag(args, '--timeout'), 100, '--timeout');
  const seed = Number(flag(args, '--seed') ?? 1);
  const fpga = new Fpga({ timeoutMs, zeroResponseFault: args.includes('--fault'), seed });
  const feeder = new WatchdogFeeder(fpga.registers, {
    mask: args.includes('--zero-masks') ? 'random-with-zero' : 'random',
    seed: seed + 1,
  });
  fpga.registers.write('PWM.Hdr0', 1750, 'hal');
  const start = performance.now();
  let lastReport = start;
  console.log(
    `feeding every ${periodMs} ms for ${feedMs / 1000} s (timeout ${timeoutMs} ms); PWM.Hdr0 is written 1750`,
  );
  while (performance.now() - start < feedMs) {
    feeder.feed();
    const now = performance.now();
    if (now - lastReport >= 1000) {
      lastReport = now;
      const c = fpga.watchdog.counts;
      console.log(
        `${((now - start) / 1000).toFixed(0)} s: active ${fpga.watchdog.outputsEnabled}, PWM.Hdr0 out ${fpga.output('PWM.Hdr0')}, feeds ${c.fed}, kills ${c.killed}, faults ${c.fault}`,
      );
    }
    await new Promise((r) => setTimeout(r, periodMs));
  }
  const stoppedAt = performance.now();
  console.log('stopped feeding');
  while (fpga.watchdog.outputsEnabled) await new Promise((r) => setTimeout(r, 1));
  const status = fpga.registers.read('SysWatchdog.Status');
  console.log(
    `expired ${(performance.now() - stoppedAt).toFixed(1)} ms later; PWM.Hdr0 out ${fpga.output('PWM.Hdr0')}; status ${JSON.stringify(status)}; forced kills ${fpga.registers.read('SysWatchdog.ForcedKills')}`,
  );
}

async function main(argv: string[]): Promise<number> {
  const [command, ...args] = argv;
  if (command === undefined || command === '--help' || command === '-h') {
    console.log(help);
    return command === undefined ? 2 : 0;
  }
  if (command === 'registers') {
    if (args.includes('--json')) {
      for (const r of registerTable) console.log(JSON.stringify(r));
      return 0;
    }
    for (const r of registerTable) {
      console.log(
        `${String(r.index).padStart(3)} ${r.name.padEnd(34)} 0x${r.offset.toString(16)} ${r.direction.padEnd(9)} ${typeText(r.type)}${r.note ? `   (note: ${r.note})` : ''}`,
      );
      if (args.includes('--fields')) {
        const lines: string[] = [];
        fieldLines(r.type, 1, lines);
        for (const l of lines) console.log(`      ${l}`);
      }
    }
    return 0;
  }
  if (command === 'watchdog') {
    await watchdog(args);
    return 0;
  }
  process.stderr.write(`frc-fpga: unknown command '${command}' (see frc-fpga --help)\n`);
  return 2;
}

main(process.argv.slice(2)).then(
  (code) => {
    process.exitCode = code;
  },
  (error: Error) => {
    process.stderr.write(`frc-fpga: ${error.message}\n`);
    process.exitCode = 2;
  },
);
