/**
 * "Retry with less detail": after the rigging worker ran out of memory, crashed or did not finish,
 * the failed request runs again with the networks' mesh simplified to half as many vertices
 * (RigOptions.vertexBudget), down to the fewest the pipeline accepts. The networks' memory and time
 * grow with that mesh; the weights still come back for every vertex of the model.
 */
import type { RigError } from '../base/rigError.ts';
import { DEFAULT_FEATURES } from '../nets/netSession.ts';
import { MIN_VERTEX_BUDGET } from '../rig/preprocess.ts';

/** The failures a smaller mesh for the networks may avoid. */
const HELPS: ReadonlySet<string> = new Set(['OUT_OF_MEMORY', 'WORKER_CRASHED', 'TIMEOUT']);

/** The budget to retry `error` with: half the one used (the networks' own when none was set, the
 * model's vertex count when smaller); null when less detail would not help or is not accepted. */
export function lowerVertexBudget(error: RigError, used: number | undefined, modelVertices: number): number | null {
  if (!HELPS.has(error.code)) return null;
  const half = Math.floor(Math.min(used ?? DEFAULT_FEATURES.vertex_budget, modelVertices) / 2);
  return half >= MIN_VERTEX_BUDGET ? half : null;
}

/** How the page says a request runs at a lowered budget. */
export function lessDetailNote(budget: number): string {
  return `with less detail: the networks see at most ${budget.toLocaleString('en')} vertices of the mesh`;
}
