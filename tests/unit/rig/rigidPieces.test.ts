// Separate rigid pieces move with one bone (web/src/rig/rigidPieces.ts), on an arm (shoulder 0 ->
// elbow 1 -> wrist 2 -> hand tip 3) made of a sleeve and the pieces strapped to it: a plate round
// the upper arm, one round the forearm (one bone inside each) and a sword held beside the hand
// (none inside) each move with the bone that has most of their weight; a pad over the elbow (it
// holds the joint) and the arm itself keep blended weights. First on hand-made weights, then with
// the skin network.
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as ort from 'onnxruntime-web';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Skeleton, SkinInfluences, TriangleMesh } from '../../../web/src/base/types';
import { loadCore } from '../../../web/src/core/loadCore';
import type { RignetCore } from '../../../web/src/core/rignetCore';
import { loadNets } from '../../../web/src/nets/loadNets';
import type { OrtModule } from '../../../web/src/nets/netSession';
import { skin, type RigEnvironment } from '../../../web/src/rig/rig';
import { makePiecesRigid, rigidPieceBones } from '../../../web/src/rig/rigidPieces';
import { tube } from '../../fixtures/tube';

const root = new URL('../../../', import.meta.url);
const haveModels = ['skin'].every((n) => existsSync(fileURLToPath(new URL(`models/onnx/${n}.onnx`, root))));

/** Axis-aligned box [lo, hi], outward-facing. */
function box(lo: [number, number, number], hi: [number, number, number]): { positions: number[]; faces: number[] } {
  const positions: number[] = [];
  for (let i = 0; i < 8; i++) positions.push(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  const quads = [[0, 4, 6, 2], [1, 3, 7, 5], [0, 1, 5, 4], [2, 6, 7, 3], [0, 2, 3, 1], [4, 5, 7, 6]];
  return { positions, faces: quads.flatMap(([a, b, c, d]) => [a!, b!, c!, a!, c!, d!]) };
}

const PIECES = {
  arm: tube(0.08, 0, 1),
  upperPlate: tube(0.11, 0.12, 0.4),
  forearmPlate: tube(0.11, 0.6, 0.82),
  elbowPad: tube(0.11, 0.44, 0.56, 24, 2),
  sword: box([0.1, 0.93, -0.01], [0.6, 0.97, 0.01]),
};
type PieceName = keyof typeof PIECES;

/** The pieces in one mesh, and the range of vertices each holds. */
function armMesh(): { mesh: TriangleMesh; range: Record<PieceName, [number, number]> } {
  const positions: number[] = [], faces: number[] = [];
  const range = {} as Record<PieceName, [number, number]>;
  for (const [name, p] of Object.entries(PIECES) as [PieceName, { positions: number[]; faces: number[] }][]) {
    const base = positions.length / 3;
    positions.push(...p.positions);
    faces.push(...p.faces.map((i) => i + base));
    range[name] = [base, positions.length / 3];
  }
  return { mesh: { positions: Float32Array.from(positions), faces: Int32Array.from(faces) }, range };
}

const skeleton: Skeleton = {
  joints: Float32Array.from([0, 0.02, 0, 0, 0.5, 0, 0, 0.9, 0, 0, 1, 0]),
  parents: Int32Array.from([-1, 0, 1, 2]),
  root: 0,
  names: ['shoulder', 'elbow', 'wrist', 'tip'],
};

/** The joints with weight on the vertices of [from, to). */
function bonesOf(w: SkinInfluences, [from, to]: [number, number]): Set<number> {
  const bones = new Set<number>();
  for (let v = from; v < to; v++) for (let s = 0; s < w.k; s++) if (w.weights[v * w.k + s]! > 0) bones.add(w.joints[v * w.k + s]!);
  return bones;
}

/** Some vertex of [from, to) has weight on two bones or more. */
function blended(w: SkinInfluences, [from, to]: [number, number]): boolean {
  for (let v = from; v < to; v++) {
    let n = 0;
    for (let s = 0; s < w.k; s++) n += w.weights[v * w.k + s]! > 0 ? 1 : 0;
    if (n > 1) return true;
  }
  return false;
}

describe('rigidPieces', () => {
  let core: RignetCore;
  const { mesh, range } = armMesh();
  beforeAll(async () => {
    core = await loadCore();
  });

  it('binds a piece with at most one bone and no joint inside to its heaviest bone', () => {
    // Every vertex weighted 0.3 / 0.3 / 0.4 on the shoulder, the elbow and the wrist; the upper
    // arm's plate 0.7 / 0.3 on the shoulder and the elbow.
    const nV = mesh.positions.length / 3, k = 4;
    const joints = new Uint16Array(nV * k), weights = new Float32Array(nV * k);
    for (let v = 0; v < nV; v++) {
      joints.set([0, 1, 2, 3], v * k);
      const upper = v >= range.upperPlate[0] && v < range.upperPlate[1];
      weights.set(upper ? [0.7, 0.3, 0, 0] : [0.3, 0.3, 0.4, 0], v * k);
    }
    const w: SkinInfluences = { k, joints, weights };
    const { component, bone } = rigidPieceBones(core, mesh, skeleton.joints, skeleton.parents, w);
    const boneOf = (name: PieceName) => bone[component[range[name][0]]!];
    expect(boneOf('arm')).toBe(-1);
    expect(boneOf('elbowPad')).toBe(-1);
    expect(boneOf('upperPlate')).toBe(0);
    expect(boneOf('forearmPlate')).toBe(2);
    expect(boneOf('sword')).toBe(2);
    const rigid = makePiecesRigid(core, mesh, skeleton.joints, skeleton.parents, w);
    expect([...bonesOf(rigid, range.forearmPlate)]).toEqual([2]);
    expect(blended(rigid, range.arm)).toBe(true);
    expect(blended(rigid, range.forearmPlate)).toBe(false);
    expect(w.weights[range.forearmPlate[0] * k]).toBeCloseTo(0.3, 6); // the input is not changed
  });

  it('leaves a mesh of one piece as it is', () => {
    const one: TriangleMesh = { positions: Float32Array.from(PIECES.arm.positions), faces: Int32Array.from(PIECES.arm.faces) };
    const nV = one.positions.length / 3;
    const w: SkinInfluences = { k: 1, joints: new Uint16Array(nV).fill(2), weights: new Float32Array(nV).fill(1) };
    expect(makePiecesRigid(core, one, skeleton.joints, skeleton.parents, w)).toBe(w);
  });

  describe.skipIf(!haveModels)('with the skin network (needs models/onnx)', () => {
    let env: RigEnvironment;
    beforeAll(async () => {
      env = { core, nets: await loadNets(ort as unknown as OrtModule) };
    });

    it('moves each plate and the sword with one bone, and bends the arm', async () => {
      const r = await skin(env, mesh, skeleton);
      // The repaired mesh keeps the pieces' vertices in order (nothing to weld or drop here).
      expect(r.mesh.positions.length).toBe(mesh.positions.length);
      for (const piece of ['upperPlate', 'forearmPlate', 'sword'] as const) expect(bonesOf(r.influences, range[piece]).size, piece).toBe(1);
      expect(blended(r.influences, range.arm)).toBe(true);
    });
  });
});
