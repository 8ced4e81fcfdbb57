#!/usr/bin/env node
// The `rignet` command: the TypeScript CLI in web/src/cli, run through tsx's ESM loader
// (Node 20 cannot load .ts on its own), so the CLI shares the app's modules unbuilt.
import { register } from 'tsx/esm/api';

register();
const { main } = await import(new URL('../web/src/cli/main.ts', import.meta.url).href);
process.exitCode = await main(process.argv.slice(2));
