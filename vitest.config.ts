import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const src = (pkg: string): string =>
  fileURLToPath(new URL(`./packages/${pkg}/src/index.ts`, import.meta.url));

export default defineConfig({
  resolve: {
    // The monorepo runs each package's src/ unbuilt; published packages use dist/.
    alias: {
      '@frc-sim/proto': src('proto'),
      '@frc-sim/fpga-sim': src('fpga-sim'),
      '@frc-sim/rio-sim': src('rio-sim'),
    },
  },
  test: {
    include: ['packages/*/src/**/*.test.ts', 'e2e/**/*.test.ts'],
    reporters: ['default', 'json'],
    outputFile: { json: '.test-results/vitest.json' },
    testTimeout: 60_000,
    hookTimeout: 60_000,
  },
});
