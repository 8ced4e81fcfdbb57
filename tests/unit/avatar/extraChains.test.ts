// Extra chains under the fitted humanoid body (web/src/avatar/extraChains.ts): the built-in humanoid
// sample given a tail (a box out of its back at the hips) and a predicted skeleton with tail joints
// keeps them as a Tail chain under Hips; the sample without a tail, or with one the prediction has
// no joints in, gets none. With the chain, the VRM export's VRMC_springBone is read by three-vrm
// (its joints in springBoneManager) and a few simulated frames bend the tail down under gravity,
// without NaN; the Mixamo export keeps the chain as extra bones. No networks: the weights are
// each vertex's nearest bone.
import { VRMLoaderPlugin, type VRM } from '@pixiv/three-vrm';
import { Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { exportAvatar } from '../../../web/src/avatar/avatarExport.ts';
import { findExtraChains, withExtraChains } from '../../../web/src/avatar/extraChains.ts';
import { fitHumanoid } from '../../../web/src/avatar/fitHumanoid.ts';
import { FIT_JOINTS } from '../../../web/src/avatar/fitJoints.ts';
import { readGlbJson } from '../../../web/src/avatar/glbJson.ts';
import type { RigResult, Skeleton, TriangleMesh } from '../../../web/src/base/types.ts';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { HUMANOID, loadRig, type LoadedRig } from './avatarFixtures.ts';

type P = [number, number, number];

let core: RignetCore;
let sample: LoadedRig;
beforeAll(async () => {
  core = await loadCore();
  sample = await loadRig(HUMANOID);
});

/** The sample's tail: a box 4 cm thick from inside the hips (z -0.03) out to z -0.45, drooping a little. */
const TAIL_FROM: P = [0, 0.5, -0.03];
const TAIL_TO: P = [0, 0.46, -0.45];

function withTail(mesh: TriangleMesh): TriangleMesh {
  const h = 0.02;
  const corners: P[] = [];
  for (const end of [TAIL_FROM, TAIL_TO]) for (const dy of [-h, h]) for (const dx of [-h, h]) corners.push([end[0] + dx, end[1] + dy, end[2]]);
  // Box faces (outward), corner index = 4 * end + 2 * (dy > 0) + (dx > 0).
  const quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
  const base = mesh.positions.length / 3;
  const faces = quads.flatMap(([a, b, c, d]) => [a!, b!, c!, a!, c!, d!].map((i) => base + i));
  return { ...mesh, positions: Float32Array.from([...mesh.positions, ...corners.flat()]), faces: Int32Array.from([...mesh.faces, ...faces]) };
}

/** The sample's own rig as the prediction, with `tail` joints hung from its hips. */
function predictedWith(tail: P[]): Skeleton {
  const s = sample.rig.skeleton;
  const first = s.parents.length;
  return {
    joints: Float32Array.from([...s.joints, ...tail.flat()]),
    parents: Int32Array.from([...s.parents, ...tail.map((_, i) => (i === 0 ? s.names.indexOf('hips') : first + i - 1))]),
    names: [...s.names, ...tail.map((_, i) => `tail_${i + 1}`)],
    root: s.root,
  };
}
const TAIL_JOINTS: P[] = [0.1, 0.2, 0.3, 0.43].map((z) => [0, 0.5 - 0.1 * z, -z] as P);

describe('findExtraChains', () => {
  it('keeps the predicted tail as a Tail chain under Hips, out to the tip', () => {
    const mesh = withTail(sample.rig.mesh);
    const fit = fitHumanoid(core, mesh);
    const chains = findExtraChains(fit, mesh.positions, predictedWith(TAIL_JOINTS));
    expect(chains.map((c) => c.kind)).toEqual(['Tail']);
    const [tail] = chains;
    expect(FIT_JOINTS[tail!.parent]!.name).toBe('Hips');
    expect(tail!.names[0]).toBe('Tail1');
    // The tail joints beyond the body, after an anchor between the hips and the first of them.
    expect(tail!.predicted.length).toBeGreaterThanOrEqual(3);
    expect(tail!.points.length).toBe(tail!.predicted.length + 1);
    const tip = tail!.points[tail!.points.length - 1]!;
    expect(tip[2]).toBeCloseTo(-0.43, 5);
    expect(tail!.points[0]![2]).toBeLessThan(0);
    expect(tail!.points[0]![2]).toBeGreaterThan(-0.2);

    const extended = withExtraChains(fit, chains);
    const n = fit.skeleton.parents.length;
    expect(extended.skeleton.parents.length).toBe(n + tail!.points.length);
    expect(extended.skeleton.names.slice(n)).toEqual(tail!.names.map((name) => `mixamorig:${name}`));
    expect(extended.skeleton.parents[n]).toBe(0);
    expect(extended.skeleton.parents[n + 1]).toBe(n);
  });

  it('adds nothing to a body without a tail, nor where the prediction has no joints in one', () => {
    const plain = fitHumanoid(core, sample.rig.mesh);
    expect(findExtraChains(plain, sample.rig.mesh.positions, sample.rig.skeleton)).toEqual([]);
    const tailed = withTail(sample.rig.mesh);
    expect(findExtraChains(fitHumanoid(core, tailed), tailed.positions, sample.rig.skeleton)).toEqual([]);
  });
});

/** The fitted body with a tail chain behind the hips, each vertex weighted to its nearest bone. */
function tailedRig(): RigResult {
  const mesh = withTail(sample.rig.mesh);
  const fit = fitHumanoid(core, mesh);
  const extended = withExtraChains(fit, findExtraChains(fit, mesh.positions, predictedWith(TAIL_JOINTS)));
  const s = extended.skeleton;
  const at = (j: number): P => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
  const bones = [...s.parents.keys()].filter((j) => s.parents[j]! >= 0).map((j) => ({ owner: s.parents[j]!, a: at(s.parents[j]!), b: at(j) }));
  // The sample's own mesh (the export binds the sample file's meshes); the tail's joints get no weight.
  const positions = sample.rig.mesh.positions;
  const count = positions.length / 3;
  const joints = new Uint16Array(4 * count);
  const weights = new Float32Array(4 * count);
  for (let v = 0; v < count; v++) {
    const x: P = [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];
    let best = { owner: 0, d: Infinity };
    for (const { owner, a, b } of bones) {
      const ab = b.map((c, k) => c - a[k]!);
      const t = Math.min(1, Math.max(0, ab.reduce((sum, c, k) => sum + c * (x[k]! - a[k]!), 0) / Math.max(1e-12, ab.reduce((sum, c) => sum + c * c, 0))));
      const d = Math.hypot(...x.map((c, k) => c - (a[k]! + t * ab[k]!)));
      if (d < best.d) best = { owner, d };
    }
    joints[4 * v] = best.owner;
    weights[4 * v] = 1;
  }
  return { ...sample.rig, skeleton: s, influences: { k: 4, joints, weights } };
}

describe('extra chains in the exports', () => {
  it('VRM: the tail is a spring three-vrm reads, and gravity bends it down without NaN', async () => {
    const made = await exportAvatar(sample.object, tailedRig(), sample.extracted, { profile: 'vrm', meta: { name: 'Tailed', authors: ['RigNet Web tests'] } });
    const json = readGlbJson(made.bytes);
    expect(json.extensionsUsed).toContain('VRMC_springBone');
    const ext = json.extensions!.VRMC_springBone as { springs: { name: string; joints: unknown[] }[]; colliders: { shape: Record<string, { radius: number }> }[] };
    expect(ext.springs.map((s) => s.name)).toEqual(['Tail']);
    expect(ext.colliders.length).toBe(4); // head sphere, chest capsule, two upper-leg capsules
    for (const c of ext.colliders) expect(Object.values(c.shape)[0]!.radius).toBeGreaterThan(0.01);

    const loader = new GLTFLoader();
    loader.register((parser) => new VRMLoaderPlugin(parser));
    const vrm = (await loader.parseAsync(made.bytes, '')).userData.vrm as VRM;
    const springJoints = [...vrm.springBoneManager!.joints];
    expect(springJoints.length).toBe(ext.springs[0]!.joints.length - 1); // one per bone: the last joint is the tip
    expect(springJoints.map((j) => j.bone.name)).toContain('Tail1');
    expect(vrm.springBoneManager!.colliderGroups.length).toBe(3);

    const tipName = `Tail${ext.springs[0]!.joints.length}`;
    const tip = vrm.scene.getObjectByName(tipName)!;
    expect(tip).toBeTruthy();
    vrm.scene.updateMatrixWorld(true);
    const before = tip.getWorldPosition(new Vector3());
    for (let frame = 0; frame < 60; frame++) vrm.update(1 / 60);
    vrm.scene.updateMatrixWorld(true);
    const after = tip.getWorldPosition(new Vector3());
    expect([after.x, after.y, after.z].every(Number.isFinite)).toBe(true);
    expect(after.y).toBeLessThan(before.y - 0.01);
    expect(Math.abs(after.x - before.x)).toBeLessThan(0.01); // straight down: the tail is central
  });

  it('Mixamo: the tail is kept as extra bones beside Mixamo\'s names', async () => {
    const made = await exportAvatar(sample.object, tailedRig(), sample.extracted, { profile: 'mixamo' });
    const names = (readGlbJson(made.bytes).nodes ?? []).map((n) => n.name);
    expect(names).toContain('mixamorig:Hips');
    expect(names).toContain('mixamorig:Tail1');
    expect(names).toContain('mixamorig:Tail2');
  });
});
