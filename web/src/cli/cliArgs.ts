/**
 * Argument parsing for the `rignet` CLI: a subcommand, then its options (node:util parseArgs,
 * strict, so a misspelt option is an error, never silently ignored). Bad usage throws UsageError;
 * main() prints it as one "error: ..." line and exits 2.
 */
import { parseArgs, type ParseArgsConfig } from 'node:util';

export class UsageError extends Error {
  override readonly name = 'UsageError';
}

export type OptionSpec = NonNullable<ParseArgsConfig['options']>;

export interface ParsedCommand {
  values: Record<string, string | boolean | (string | boolean)[] | undefined>;
  positionals: string[];
}

export function parseCommandArgs(command: string, argv: string[], options: OptionSpec): ParsedCommand {
  try {
    const { values, positionals } = parseArgs({ args: argv, options, allowPositionals: true, strict: true });
    return { values, positionals };
  } catch (error) {
    // parseArgs messages end with advice ("To specify a positional argument starting with a '-'...").
    const message = (error as Error).message.split('\n')[0]!.replace(/\.? To specify.*$/, '');
    throw new UsageError(`${command}: ${lowerFirst(message)}`);
  }
}

function lowerFirst(s: string): string {
  return s.charAt(0).toLowerCase() + s.slice(1);
}

/** Reads a number option, rejecting anything that is not a finite number in range. */
export function numberOption(command: string, name: string, value: unknown, fallback: number, min = -Infinity, max = Infinity): number {
  if (value === undefined) return fallback;
  const n = Number(value);
  if (typeof value !== 'string' || value.trim() === '' || !Number.isFinite(n) || n < min || n > max) {
    throw new UsageError(`${command}: --${name} must be a number${Number.isFinite(min) ? ` >= ${min}` : ''}${Number.isFinite(max) ? ` and <= ${max}` : ''}, not "${String(value)}"`);
  }
  return n;
}
