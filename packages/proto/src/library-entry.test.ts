// The library entry must run in a browser: no node:* imports and no Buffer outside src/node/.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const here = new URL('.', import.meta.url).pathname;
function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : [path];
  });
}

describe('library entry', () => {
  it('imports no Node built-ins and uses no Buffer outside src/node and tests', () => {
    const offenders = files(here)
      .filter((f) => f.endsWith('.ts') && !f.endsWith('.test.ts'))
      .filter(
        (f) =>
          !relative(here, f).startsWith('node/') && !relative(here, f).startsWith('test-support/'),
      )
      .filter((f) =>
        /from ['"]node:|require\(|\bBuffer\b|\bprocess\./.test(readFileSync(f, 'utf8')),
      );
    expect(offenders).toEqual([]);
  });
});
