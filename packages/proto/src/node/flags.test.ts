// The CLIs' flag table: argv over env over defaults; every flag gets an env var.
import { describe, expect, it } from 'vitest';
import { FlagError, flagHelp, parseDuration, parseFlags, withEnv } from './flags.js';

const specs = withEnv('FRC_TEST', [
  { name: 'udp-port', kind: 'integer', default: 1110, help: 'port' },
  {
    name: 'scenario',
    kind: 'string',
    default: 'normal',
    choices: ['normal', 'brownout'],
    help: 'fault',
  },
  { name: 'quiet', kind: 'boolean', help: 'hush' },
  { name: 'duration', kind: 'duration', help: 'how long' },
]);

describe('flags', () => {
  it('derives an env var per flag and takes argv over env over the default', () => {
    expect(specs.map((s) => s.env)).toEqual([
      'FRC_TEST_UDP_PORT',
      'FRC_TEST_SCENARIO',
      'FRC_TEST_QUIET',
      'FRC_TEST_DURATION',
    ]);
    expect(parseFlags(specs, [], {})).toMatchObject({
      'udp-port': 1110,
      scenario: 'normal',
      help: false,
    });
    expect(parseFlags(specs, [], { FRC_TEST_UDP_PORT: '2000' })['udp-port']).toBe(2000);
    expect(
      parseFlags(specs, ['--udp-port', '3000'], { FRC_TEST_UDP_PORT: '2000' })['udp-port'],
    ).toBe(3000);
    expect(parseFlags(specs, ['--udp-port=4000', '--quiet', '--duration', '2m'], {})).toMatchObject(
      { 'udp-port': 4000, quiet: true, duration: 120_000 },
    );
    expect(flagHelp(specs)).toContain('(default 1110, env FRC_TEST_UDP_PORT)');
  });

  it('reports bad input as one FlagError naming the flag', () => {
    expect(() => parseFlags(specs, ['--udp-port', 'x'], {})).toThrow(
      "--udp-port: 'x' is not a whole number",
    );
    expect(() => parseFlags(specs, ['--scenario', 'storm'], {})).toThrow(FlagError);
    expect(() => parseFlags(specs, ['--nope'], {})).toThrow('unknown flag --nope');
    expect(() => parseFlags(specs, ['--udp-port'], {})).toThrow('--udp-port needs a value');
    expect(() => parseDuration('soon', 'duration')).toThrow(FlagError);
    expect(parseDuration('250ms', 'd')).toBe(250);
  });
});
