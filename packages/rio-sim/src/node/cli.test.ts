// frc-sim as users run it (the built bin): where it listens, --help, a port in use.
import { spawn, spawnSync } from 'node:child_process';
import { createSocket } from 'node:dgram';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const bin = join(import.meta.dirname, '../../dist/node/cli.js');

describe('frc-sim', () => {
  it('prints where it listens, then a status line each second, and stops on SIGINT', async () => {
    const child = spawn(
      process.execPath,
      [bin, '--udp-port', '0', '--fms-udp-port', '0', '--tcp-port', '0', '--code-start', '100ms'],
      { stdio: ['ignore', 'pipe', 'pipe'] },
    );
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
    });
    const deadline = Date.now() + 5000;
    while (!/\d+s running/.test(out) && Date.now() < deadline)
      await new Promise((r) => setTimeout(r, 20));
    child.kill('SIGINT');
    const code = await new Promise((r) => child.once('exit', r));
    expect(out).toMatch(
      /^frc-sim: roboRIO for team 9999 \(normal\) on 127\.0\.0\.1: UDP \d+ and \d+, TCP \d+; replies to port 1150/,
    );
    expect(out).toMatch(/1s running +teleop disabled +battery 12\.\d\d V \| no DS \| TCP 0/);
    expect(code).toBe(0);
  });

  it('a UDP port in use is one line naming likely holders and the flag, exit 1', async () => {
    const holder = createSocket('udp4');
    await new Promise<void>((r) => holder.bind(0, '127.0.0.1', () => r()));
    const port = holder.address().port;
    const r = spawnSync(
      process.execPath,
      [bin, '--udp-port', String(port), '--fms-udp-port', '0', '--tcp-port', '0'],
      { encoding: 'utf8', timeout: 10_000 },
    );
    holder.close();
    expect(r.status).toBe(1);
    expect(r.stderr.trim().split('\n')).toEqual([
      `frc-sim: UDP port ${port} on 127.0.0.1 is in use (another frc-sim, a WPILib simulated robot or a real roboRIO tool may hold it); pick another with --udp-port`,
    ]);
  });

  it('--help lists every flag and scenario; a bad flag exits 2', () => {
    const help = spawnSync(process.execPath, [bin, '--help'], { encoding: 'utf8' });
    for (const text of [
      '--udp-port',
      '--reply-port',
      '--scenario',
      'brownout',
      'code-crash',
      'flaky-link',
      'can-faults',
      'no-code',
      'FRC_SIM_UDP_PORT',
    ]) {
      expect(help.stdout).toContain(text);
    }
    const bad = spawnSync(process.execPath, [bin, '--udp-port', 'x'], { encoding: 'utf8' });
    expect(bad.status).toBe(2);
    expect(bad.stderr).toContain("--udp-port: 'x' is not a port, 0-65535 (0 picks a free one)");
  });
});
