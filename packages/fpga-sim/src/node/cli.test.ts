// frc-fpga as users run it (the built bin).
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const bin = join(import.meta.dirname, '../../dist/node/cli.js');
const run = (args: string[]) =>
  spawnSync(process.execPath, [bin, ...args], { encoding: 'utf8', timeout: 30_000 });

describe('frc-fpga', () => {
  it('lists all 269 registers, as text and as JSON', () => {
    const text = run(['registers']);
    expect(text.status).toBe(0);
    expect(text.stdout.trim().split('\n')).toHaveLength(269);
    expect(text.stdout).toContain('SysWatchdog.Command                0x1801c control   U32');
    const json = run(['registers', '--json'])
      .stdout.trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    expect(json[6]).toMatchObject({
      name: 'SysWatchdog.Status',
      offset: 0x18018,
      direction: 'indicator',
    });
  });

  it('feeds the watchdog for a while, then shows it expire and the outputs go off', () => {
    const r = run(['watchdog', '--feed-for', '1.2s', '--period', '10ms']);
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/1 s: active true, PWM.Hdr0 out 1750/);
    expect(r.stdout).toMatch(
      /expired [\d.]+ ms later; PWM.Hdr0 out 0; status \{"SystemActive":false/,
    );
  });

  it('exits 2 with one line for a bad flag or command', () => {
    const bad = run(['watchdog', '--feed-for', 'soon']);
    expect(bad.status).toBe(2);
    expect(bad.stderr.trim()).toBe(
      "frc-fpga: --feed-for: 'soon' is not a duration like 250ms, 2s or 5m (see frc-fpga --help)",
    );
    expect(run(['nope']).status).toBe(2);
    expect(run(['--help']).stdout).toContain('frc-fpga registers');
  });
});
