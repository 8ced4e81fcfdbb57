/**
 * `rignet` command-line entry: `rignet <command> [options]`. Dispatches to the commands in
 * commands.ts. Usage errors print one "error: ..." line on stderr and exit 2.
 */
import { installNodeExportPolyfills } from '../export/nodeExportPolyfills.ts';
import { installNodePolyfills } from '../load/nodePolyfills.ts';
import { parseCommandArgs, UsageError } from './cliArgs.ts';
import { COMMANDS, type Command } from './commands.ts';
import { errorLine, exitCodeFor } from './exitCode.ts';

export function generalHelp(): string {
  const width = Math.max(...COMMANDS.map((c) => c.name.length));
  return [
    'rignet: automatic rigging (joints, bones, skinning weights) of 3D characters, after RigNet (SIGGRAPH 2020)',
    '',
    'usage: rignet <command> [options]',
    '',
    'commands:',
    ...COMMANDS.map((c) => `  ${c.name.padEnd(width)}  ${c.summary}`),
    '',
    'options:',
    '  -h, --help     show this help, or a command\'s with `rignet <command> --help`',
    '  -v, --version  print the version',
    '',
  ].join('\n');
}

export function commandHelp(command: Command): string {
  return [
    `usage: rignet ${command.name} ${command.usage}`,
    '',
    command.summary,
    '',
    'options:',
    ...command.details,
    '  -h, --help       show this help',
    '',
  ].join('\n');
}

/** Runs the CLI on argv (without node and script); resolves to the exit code. */
export async function main(argv: string[]): Promise<number> {
  try {
    return await dispatch(argv);
  } catch (error) {
    process.stderr.write(`${errorLine(error)}\n`);
    return exitCodeFor(error);
  }
}

async function dispatch(argv: string[]): Promise<number> {
  const [first, ...rest] = argv;
  if (first === undefined) throw new UsageError('no command given (try rignet --help)');
  if (first === '-h' || first === '--help' || first === 'help') {
    process.stdout.write(generalHelp());
    return 0;
  }
  if (first === '-v' || first === '--version') {
    process.stdout.write(`${await version()}\n`);
    return 0;
  }
  if (first.startsWith('-')) throw new UsageError(`unknown option ${first} (try rignet --help)`);
  const command = COMMANDS.find((c) => c.name === first);
  if (!command) throw new UsageError(`unknown command "${first}"; commands are ${COMMANDS.map((c) => c.name).join(', ')}`);
  const args = parseCommandArgs(command.name, rest, command.options);
  if (args.values.help) {
    process.stdout.write(commandHelp(command));
    return 0;
  }
  installNodePolyfills();
  installNodeExportPolyfills();
  return command.run(args);
}

async function version(): Promise<string> {
  const { readFile } = await import('node:fs/promises');
  const pkg = JSON.parse(await readFile(new URL('../../../package.json', import.meta.url), 'utf8')) as { version: string };
  return pkg.version;
}
