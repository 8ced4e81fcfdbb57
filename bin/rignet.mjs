#!/usr/bin/env node
// The `rignet` command. Installed from the package, it runs the built CLI (lib/node/cli.js, made
// by `npm run build:lib`, which `npm pack` runs). In a checkout of the repository it runs the
// TypeScript sources through tsx's loader, so it never runs a stale build; RIGNET_CLI=built runs
// the built one there too (its start-up is what `rignet bench cli` measures).
import { existsSync } from 'node:fs';

const sources = new URL('../web/src/cli/main.ts', import.meta.url);
const built = new URL('../lib/node/cli.js', import.meta.url);
let entry = built;
if (existsSync(sources) && process.env.RIGNET_CLI !== 'built') {
  const { register } = await import('tsx/esm/api');
  register();
  entry = sources;
}
const { main } = await import(entry.href);
process.exitCode = await main(process.argv.slice(2));
