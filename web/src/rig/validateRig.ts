/**
 * Every rig is checked before it is shown or written: a violation here is a bug in the pipeline,
 * so it fails loudly (RigError 'validate') instead of handing out a silently wrong rig.
 */
import { RigError } from '../base/rigError';
import type { Skeleton, SkinInfluences } from '../base/types';

function fail(message: string): never {
  throw new RigError('validate', 'INVALID_RIG', `internal check failed: ${message}`);
}

export function validateSkeleton(s: Skeleton): void {
  const nJ = s.parents.length;
  if (nJ === 0) fail('no joints');
  if (s.joints.length !== 3 * nJ || s.names.length !== nJ) fail('joint arrays of different lengths');
  for (const x of s.joints) if (!Number.isFinite(x)) fail('a joint position is not finite');
  let roots = 0;
  for (let j = 0; j < nJ; j++) {
    const p = s.parents[j];
    if (p === -1) roots++;
    else if (p < 0 || p >= nJ || p === j) fail(`joint ${j} has parent ${p}`);
  }
  if (roots !== 1 || s.parents[s.root] !== -1) fail(`${roots} roots (root index ${s.root})`);
  for (let j = 0; j < nJ; j++) {  // every chain reaches the root: a single tree
    let k = j, steps = 0;
    while (s.parents[k] !== -1) { k = s.parents[k]; if (++steps > nJ) fail(`joint ${j} is on a cycle`); }
  }
  if (new Set(s.names).size !== nJ) fail('joint names are not unique');
}

export function validateInfluences(w: SkinInfluences, nV: number, nJ: number): void {
  if (w.joints.length !== nV * w.k || w.weights.length !== nV * w.k) fail('influence arrays do not match the vertex count');
  for (let v = 0; v < nV; v++) {
    let sum = 0;
    for (let s = 0; s < w.k; s++) {
      const x = w.weights[v * w.k + s], j = w.joints[v * w.k + s];
      if (!(x >= 0) || !Number.isFinite(x)) fail(`vertex ${v} has weight ${x}`);
      if (j >= nJ) fail(`vertex ${v} refers to joint ${j} of ${nJ}`);
      sum += x;
    }
    if (Math.abs(sum - 1) > 1e-3) fail(`vertex ${v} weights sum to ${sum}`);
  }
}
