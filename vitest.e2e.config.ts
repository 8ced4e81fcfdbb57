import { defineConfig } from 'vitest/config';

// Browser end-to-end tests: each file starts its own vite server and headless Chromium.
// One worker: two Chromiums with SwiftShader on two shared cores would time each other out.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/setup/nodePolyfills.ts'],
    testTimeout: 180_000,
    hookTimeout: 180_000,
    fileParallelism: false,
    maxWorkers: 1,
  },
});
