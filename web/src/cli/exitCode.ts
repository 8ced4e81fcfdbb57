/**
 * Exit codes of the CLI: 0 success; 2 the input or the usage was refused (one line "error: ...");
 * 1 an internal failure (a bug: a failed internal check, a crash of a dependency).
 */
import { RigError } from '../base/rigError.ts';
import { LoadError } from '../load/loadError.ts';
import { UsageError } from './cliArgs.ts';

export function exitCodeFor(error: unknown): 1 | 2 {
  if (error instanceof UsageError || error instanceof LoadError) return 2;
  // A failed internal check, a core bug or a broken installation (networks missing) is ours, not the input's.
  if (error instanceof RigError) return ['validate'].includes(error.stage) || ['RN_ERR_INTERNAL', 'INTERNAL', 'MODEL_MISSING'].includes(error.code) ? 1 : 2;
  return 1;
}

/** One line, whatever the error carried (messages from loaders can span lines). */
export function errorLine(error: unknown): string {
  const message = error instanceof Error ? error.message : String(error);
  return `error: ${message.replace(/\s*\n\s*/g, '; ')}`;
}
