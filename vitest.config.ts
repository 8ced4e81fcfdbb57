import { defineConfig } from 'vitest/config';

// Unit tests: Node only, no browser. Polyfills give three's loaders/exporters what Node lacks.
export default defineConfig({
  test: {
    include: ['web/src/**/*.test.ts', 'tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/setup/nodePolyfills.ts'],
    testTimeout: 30_000,
  },
});
