// evaluateModel on the built-in sample, whose own rig is the reference: handed back as the
// prediction every figure is perfect; one joint moved by a known distance gives the CD-J2J the
// definition predicts. No networks needed: the predictions are injected.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Skeleton } from '../../../web/src/base/types';
import { loadCore } from '../../../web/src/core/loadCore';
import type { RignetCore } from '../../../web/src/core/rignetCore';
import { evaluateModel, type RiggingMethod } from '../../../web/src/eval/evaluateModel';
import { referenceRig, type ReferenceRig } from '../../../web/src/eval/referenceRig';
import { openModel } from '../../../web/src/pipeline/openModel';

const SAMPLE = fileURLToPath(new URL('../../../web/public/samples/humanoid.glb', import.meta.url));

let core: RignetCore;
let reference: ReferenceRig;

beforeAll(async () => {
  core = await loadCore();
  const b = readFileSync(SAMPLE);
  reference = referenceRig(await openModel([{ name: 'humanoid.glb', data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }]));
});

function given(skeleton: Skeleton, weights: Float32Array): RiggingMethod {
  return { skeleton: async () => skeleton, weights: async () => weights };
}

describe('evaluateModel', () => {
  it('scores the reference rig against itself as perfect', async () => {
    const e = await evaluateModel({ core }, 'humanoid', reference, { methods: ['rignet'], rignet: given(reference.skeleton, reference.weights) });
    const s = e.methods.rignet!.skeleton!.metrics;
    const w = e.methods.rignet!.skinning!.metrics;
    if (!s.valid || !w.valid) throw new Error('expected valid rows');
    expect(s.iou).toBe(1);
    expect(s.precision).toBe(1);
    expect(s.recall).toBe(1);
    expect(s.cdJ2J).toBe(0);
    expect(s.cdJ2B).toBe(0);
    expect(s.cdB2B).toBe(0);
    expect(w.precision).toBe(1);
    expect(w.recall).toBe(1);
    expect(w.avgL1).toBe(0);
    expect(w.maxDistance).toBe(0);
    expect(e.referenceJoints).toBe(reference.skeleton.parents.length);
    expect(e.vertices).toBe(reference.mesh.positions.length / 3);
  });

  it('gives CD-J2J = d / J for one of J joints moved by d (metric frame), IoU still 1', async () => {
    const { skeleton, scale } = reference;
    const nJ = skeleton.parents.length;
    const d = 0.004; // metric frame: well below the joint spacing and the shape diameters
    let spacing = Infinity;
    for (let i = 0; i < nJ; i++) {
      for (let j = i + 1; j < nJ; j++) {
        spacing = Math.min(spacing, scale * Math.hypot(...[0, 1, 2].map((c) => skeleton.joints[3 * i + c] - skeleton.joints[3 * j + c])));
      }
    }
    expect(spacing).toBeGreaterThan(2 * d);
    const moved = { ...skeleton, joints: Float32Array.from(skeleton.joints) };
    const leaf = [...Array(nJ).keys()].find((j) => !skeleton.parents.includes(j))!;
    moved.joints[3 * leaf] += d / scale;
    const e = await evaluateModel({ core }, 'humanoid', reference, { methods: ['rignet'], rignet: given(moved, reference.weights) });
    const s = e.methods.rignet!.skeleton!.metrics;
    if (!s.valid) throw new Error(s.reason);
    expect(s.cdJ2J).toBeCloseTo(d / nJ, 5);
    expect(s.iou).toBe(1);
    // The moved joint's bone samples move too: B2B is positive but below d.
    expect(s.cdB2B).toBeGreaterThan(0);
    expect(s.cdB2B).toBeLessThan(d);
  });

  it('makes a method that throws an invalid row with the reason, and keeps the others', async () => {
    const failing: RiggingMethod = {
      skeleton: async () => { throw new Error('no joint found'); },
      weights: async () => reference.weights,
    };
    const e = await evaluateModel({ core }, 'humanoid', reference, { methods: ['rignet', 'inverseDistance'], rignet: failing });
    expect(e.methods.rignet!.skeleton!.metrics).toEqual({ valid: false, reason: 'no joint found' });
    expect(e.methods.rignet!.skinning!.metrics.valid).toBe(true);
    const id = e.methods.inverseDistance!.skinning!.metrics;
    if (!id.valid) throw new Error(id.reason);
    expect(id.recall).toBeGreaterThan(0.5);
    expect(id.avgL1).toBeGreaterThan(0);
  });

  it('runs the geometric skeleton baseline to a valid, plausible row', async () => {
    const e = await evaluateModel({ core }, 'humanoid', reference, { methods: ['geometric'] });
    const s = e.methods.geometric!.skeleton!.metrics;
    if (!s.valid) throw new Error(s.reason);
    expect(s.predictedJoints).toBeGreaterThan(3);
    expect(s.cdJ2J).toBeLessThan(0.15);
  });
});
