// @frc-sim/proto as another JS tool uses it: packed with npm pack, installed from the tarball into
// an empty folder, imported from a plain .mjs script with no TypeScript and no monorepo around it.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const work = mkdtempSync(join(tmpdir(), 'frc-proto-pack-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('@frc-sim/proto package', () => {
  it('packs, installs from the tarball and decodes a packet from a plain .mjs script', () => {
    const npm = (args: string[], cwd: string) =>
      execFileSync('npm', args, { cwd, encoding: 'utf8', timeout: 120_000 });
    npm(['pack', '--pack-destination', work, '--silent'], join(root, 'packages/proto'));
    const tarball = readdirSync(work).find((f) => f.endsWith('.tgz'));
    expect(tarball).toBeDefined();
    const app = join(work, 'app');
    execFileSync('mkdir', [app]);
    writeFileSync(join(app, 'package.json'), '{"name":"app","private":true,"type":"module"}');
    npm(
      ['install', '--prefer-offline', '--no-audit', '--no-fund', join(work, tarball as string)],
      app,
    );
    writeFileSync(
      join(app, 'decode.mjs'),
      `import { decodeDsToRio, isDecodeError, decodeDsToRio as d } from '@frc-sim/proto';
const p = decodeDsToRio(Uint8Array.from([0x0c, 0x8c, 0x01, 0x04, 0x10, 0x04]));
let bad;
try { d(Uint8Array.of(1)); } catch (e) { bad = isDecodeError(e); }
console.log(JSON.stringify({ sequence: p.sequence, mode: p.control.mode, alliance: p.alliance, bad }));
`,
    );
    const out = execFileSync(process.execPath, ['decode.mjs'], { cwd: app, encoding: 'utf8' });
    expect(JSON.parse(out)).toEqual({
      sequence: 0x0c8c,
      mode: 'teleop',
      alliance: { color: 'blue', position: 2 },
      bad: true,
    });
    // The bin works from the installed package too.
    const bin = execFileSync(
      join(app, 'node_modules/.bin/frc-proto'),
      ['decode', 'rio-to-ds', '0b 51 01 00 31 0c 38 00'],
      { encoding: 'utf8' },
    );
    expect(JSON.parse(bin).battery).toBe(12.21875);
    // Types ship beside the JS.
    expect(readdirSync(join(app, 'node_modules/@frc-sim/proto/dist'))).toContain('index.d.ts');
  });
});
