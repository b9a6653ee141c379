// The library entry must run in a browser: no node:* imports and no Buffer outside src/node/.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import { describe, expect, it } from 'vitest';

const here = import.meta.dirname; // a path on every OS (URL.pathname is not one on Windows)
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
      .filter((f) => !['node', 'test-support'].includes(relative(here, f).split(sep)[0]))
      .filter((f) =>
        /from ['"]node:|require\(|\bBuffer\b|\bprocess\./.test(readFileSync(f, 'utf8')),
      );
    expect(offenders).toEqual([]);
  });
});
