/**
 * The words the rigging workspace shows users: a RigError as one line naming where it happened and
 * what went wrong, warnings as a sentence.
 */
import type { RigError } from '../base/rigError.ts';

const STAGE_LABEL: Record<string, string> = {
  load: 'Loading', preprocess: 'Preparing the mesh', joints: 'Finding joints', connectivity: 'Connecting bones',
  skinning: 'Skinning', export: 'Export', validate: 'Checking the rig', core: 'Rigging',
};

/** A RigError as one line for the user: where it happened, then what. A lost worker (rig/rigClient.ts)
 * takes nothing on the page with it, and the line says so. */
export function userMessage(e: RigError): string {
  const where = STAGE_LABEL[e.stage] ?? 'Rigging';
  const kept = 'Your model and edits are kept; rigging starts afresh on the next try.';
  if (e.code === 'OUT_OF_MEMORY') return `${where} ran out of memory (${e.message}): the model is too large for this device at this level of detail. ${kept}`;
  if (e.code === 'WORKER_CRASHED' || e.code === 'TIMEOUT') return `${where} stopped: ${e.message}. ${kept}`;
  if (e.code === 'INTERNAL' && /\.onnx|HTTP 404/.test(e.message)) return `The rigging networks could not be loaded (${e.message}).`;
  return `${where} failed: ${e.message}`;
}

export function warningText(warnings: string[]): string {
  return warnings.length ? ` ${capitalise(warnings.join('; '))}.` : '';
}

export function capitalise(text: string): string {
  return text.charAt(0).toUpperCase() + text.slice(1);
}
