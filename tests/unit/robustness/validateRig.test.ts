// The last line of defence: every rig passes validateSkeleton / validateInfluences before it is shown
// or written. Each broken result here must fail loudly, as a RigError of stage 'validate' (which the
// CLI maps to exit 1: a bug, not the user's input), with a message that names the fault.
import { describe, expect, it } from 'vitest';
import { RigError } from '../../../web/src/base/rigError.ts';
import type { Skeleton, SkinInfluences } from '../../../web/src/base/types.ts';
import { exitCodeFor } from '../../../web/src/cli/exitCode.ts';
import { validateInfluences, validateSkeleton } from '../../../web/src/rig/validateRig.ts';

/** A valid 4-joint chain 0 <- 1 <- 2 <- 3 (root 0). */
function chain(): Skeleton {
  return {
    joints: Float32Array.from([0, 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0]),
    parents: Int32Array.from([-1, 0, 1, 2]),
    names: ['hips', 'spine', 'neck', 'head'],
    root: 0,
  };
}

/** Valid weights for 3 vertices, k = 2: each row sums to 1, sorted, joints in range. */
function weights(): SkinInfluences {
  return { k: 2, joints: Uint16Array.from([0, 1, 1, 2, 3, 0]), weights: Float32Array.from([0.75, 0.25, 1, 0, 0.5, 0.5]) };
}

function failure(run: () => void): RigError {
  try {
    run();
  } catch (e) {
    expect(e).toBeInstanceOf(RigError);
    return e as RigError;
  }
  throw new Error('the validator accepted a broken result');
}

describe('validateSkeleton', () => {
  it('accepts a valid chain (so the failures below are about the fault alone)', () => {
    expect(() => validateSkeleton(chain())).not.toThrow();
  });

  it.each<[string, (s: Skeleton) => void, RegExp]>([
    ['a NaN joint', (s) => { s.joints[4] = NaN; }, /joint position is not finite/],
    ['an infinite joint', (s) => { s.joints[0] = Infinity; }, /joint position is not finite/],
    ['two roots', (s) => { s.parents[2] = -1; }, /2 roots/],
    ['no root (a cycle through every joint)', (s) => { s.parents[0] = 3; }, /0 roots/],
    ['a cycle beside the root', (s) => { s.parents[1] = 2; }, /joint 1 is on a cycle/],
    ['a joint that is its own parent', (s) => { s.parents[2] = 2; }, /joint 2 has parent 2/],
    ['a parent index out of range', (s) => { s.parents[3] = 9; }, /joint 3 has parent 9/],
    ['a root index that is not the root', (s) => { s.root = 2; }, /root index 2/],
    ['joint arrays of different lengths', (s) => { s.joints = s.joints.slice(0, 9); }, /different lengths/],
    ['duplicate joint names', (s) => { s.names[3] = 'hips'; }, /names are not unique/],
    ['no joints at all', (s) => { s.joints = new Float32Array(0); s.parents = new Int32Array(0); s.names = []; }, /no joints/],
  ])('refuses %s', (_, breakIt, message) => {
    const s = chain();
    breakIt(s);
    const e = failure(() => validateSkeleton(s));
    expect(e.stage).toBe('validate');
    expect(e.message).toMatch(/^internal check failed: /);
    expect(e.message).toMatch(message);
    expect(exitCodeFor(e)).toBe(1);
  });
});

describe('validateInfluences', () => {
  it('accepts valid weights', () => {
    expect(() => validateInfluences(weights(), 3, 4)).not.toThrow();
  });

  it.each<[string, (w: SkinInfluences) => void, RegExp]>([
    ['weights that do not sum to 1', (w) => { w.weights[0] = 0.5; }, /vertex 0 weights sum to 0\.75/],
    ['weights that sum to more than 1', (w) => { w.weights[5] = 0.75; }, /vertex 2 weights sum to 1\.25/],
    ['a negative weight', (w) => { w.weights[0] = 1.25; w.weights[1] = -0.25; }, /vertex 0 has weight -0\.25/],
    ['a NaN weight', (w) => { w.weights[2] = NaN; }, /vertex 1 has weight NaN/],
    ['an infinite weight', (w) => { w.weights[2] = Infinity; }, /vertex 1 has weight Infinity/],
    ['a joint index past the skeleton', (w) => { w.joints[4] = 4; }, /vertex 2 refers to joint 4 of 4/],
    ['arrays for the wrong vertex count', (w) => { w.weights = w.weights.slice(0, 4); }, /do not match the vertex count/],
  ])('refuses %s', (_, breakIt, message) => {
    const w = weights();
    breakIt(w);
    const e = failure(() => validateInfluences(w, 3, 4));
    expect(e.stage).toBe('validate');
    expect(e.message).toMatch(message);
    expect(exitCodeFor(e)).toBe(1);
  });

  it('checks every vertex, not only the first ones', () => {
    const nV = 10_000, w: SkinInfluences = { k: 1, joints: new Uint16Array(nV), weights: new Float32Array(nV).fill(1) };
    expect(() => validateInfluences(w, nV, 1)).not.toThrow();
    w.weights[nV - 1] = 0.5;
    expect(failure(() => validateInfluences(w, nV, 1)).message).toMatch(/vertex 9999 weights sum to 0\.5/);
  });
});
