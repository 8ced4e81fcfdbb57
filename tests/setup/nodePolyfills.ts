// Vitest setup for Node tests: the same polyfills the CLI installs.
import { installNodePolyfills } from '../../web/src/load/nodePolyfills.ts';

installNodePolyfills();
