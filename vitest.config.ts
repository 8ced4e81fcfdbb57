import { defineConfig } from 'vitest/config';

// Unit tests: Node only, no browser. Polyfills give three's loaders/exporters what Node lacks.
// They live in tests/unit/<folder of web/src they test>/; the data-dependent ones find the shared
// data through tests/fixtures/sharedData.ts (RIGNET_DATA).
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/setup/nodePolyfills.ts'],
    testTimeout: 30_000,
  },
});
