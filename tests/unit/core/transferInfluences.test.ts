// RignetCore.transferInfluences (the skinning stage's last step, all inside the core's heap) gives
// exactly what the three calls it stands for give one after the other: interpolate the network
// mesh's weights to every full-resolution vertex, threshold and renormalise, keep the k largest.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import type { TriangleMesh } from '../../../web/src/base/types';
import { loadCore } from '../../../web/src/core/loadCore';
import type { RignetCore } from '../../../web/src/core/rignetCore';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';

let core: RignetCore;
let full: TriangleMesh;

beforeAll(async () => {
  core = await loadCore();
  const b = readFileSync(fileURLToPath(new URL('../../../web/public/samples/humanoid.glb', import.meta.url)));
  const model = await parseModel([{ name: 'humanoid.glb', data: b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer }]);
  const e = extractMesh(model.object, { weld: 'all' });
  full = e;
});

/** Deterministic rows summing to 1 over nJ joints, peaked at a joint that varies with height. */
function weightsFor(positions: Float32Array, nJ: number): Float32Array {
  const nV = positions.length / 3, w = new Float32Array(nV * nJ);
  for (let v = 0; v < nV; v++) {
    let sum = 0;
    for (let j = 0; j < nJ; j++) {
      const x = Math.exp(-(((positions[3 * v + 1]! * nJ) - j) ** 2)) + 0.01 * ((v * 7 + j * 3) % 5);
      w[v * nJ + j] = x;
      sum += x;
    }
    for (let j = 0; j < nJ; j++) w[v * nJ + j]! /= sum;
  }
  return w;
}

describe('transferInfluences', () => {
  it('equals interpolateAttributes, skinPostprocess and topInfluences in a row', () => {
    const net = core.simplify(full.positions, full.faces, 800);
    const cp = core.closestPoints(net.positions, net.faces, full.positions);
    const transfer = { face: cp.face, bary: cp.bary };
    const nJ = 9, k = 4, nV = full.positions.length / 3;
    const weights = weightsFor(net.positions, nJ);
    const carried = core.interpolateAttributes(net.faces, weights, nJ, transfer.face, transfer.bary);
    const expected = core.topInfluences(core.skinPostprocess(full.faces, nV, carried, nJ, 0.35, 0), nV, nJ, k);
    const got = core.transferInfluences(net.faces, weights, nJ, transfer, full.faces, nV, 0.35, k);
    expect(got.joints).toEqual(expected.joints);
    expect(got.weights).toEqual(expected.weights);
  });

  it('takes the weights as they are when the network mesh is the full mesh', () => {
    const nJ = 5, k = 3, nV = full.positions.length / 3;
    const weights = weightsFor(full.positions, nJ);
    const before = weights.slice();
    const expected = core.topInfluences(core.skinPostprocess(full.faces, nV, weights, nJ, 0.35, 0), nV, nJ, k);
    const got = core.transferInfluences(full.faces, weights, nJ, null, full.faces, nV, 0.35, k);
    expect(got.joints).toEqual(expected.joints);
    expect(got.weights).toEqual(expected.weights);
    expect(weights).toEqual(before); // the caller's array is not the one thresholded in place
  });

  it('refuses a transfer that does not cover the mesh', () => {
    const nV = full.positions.length / 3;
    const weights = new Float32Array(10 * 2).fill(0.5);
    expect(() => core.transferInfluences(full.faces, weights, 2, null, full.faces, nV, 0.35, 2)).toThrow(/transferInfluences/);
  });
});
