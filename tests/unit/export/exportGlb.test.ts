// The rigged-output round trip: hand-built rig -> buildSkinnedObject -> exportGlb -> Khronos
// validator -> GLTFLoader -> readSkeleton, and posed deformation before and after.
import { MeshPhongMaterial, Vector3, type Bone, type Object3D, type SkinnedMesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it, vi } from 'vitest';
import { buildSkinnedObject } from '../../../web/src/export/buildSkinnedObject.ts';
import { exportGlb } from '../../../web/src/export/exportGlb.ts';
import { motionTestClip } from '../../../web/src/export/motionTest.ts';
import { formatIssues, validateGlb } from '../../../web/src/export/validateGlb.ts';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { chainRig, cylinderModel, deformedPositions, maxDifference, pose, weightsByName } from './exportFixtures.ts';

async function reimport(glb: ArrayBuffer): Promise<Object3D> {
  const gltf = await new GLTFLoader().parseAsync(glb, '');
  gltf.scene.animations = gltf.animations;
  return gltf.scene;
}

function glbJson(glb: ArrayBuffer): Record<string, any> {
  const view = new DataView(glb);
  return JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, view.getUint32(12, true))));
}

async function expectValid(glb: ArrayBuffer): Promise<void> {
  const report = await validateGlb(glb);
  expect(report.errors, formatIssues(report.messages)).toBe(0);
  expect(report.warnings, formatIssues(report.messages)).toBe(0);
}

describe('buildSkinnedObject', () => {
  it('binds world-space meshes to bones at the joints, deforming nothing in the rest pose', () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 3, k: 3 });
    const { group, skeleton, bones, meshes } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });

    expect(group.children.filter((c) => (c as Bone).isBone)).toHaveLength(1);
    expect(bones.map((b) => b.name)).toEqual(['j0', 'j1', 'j2']);
    expect(skeleton.bones[0]).toBe(bones[0]);
    for (let j = 0; j < 3; j++) {
      const world = bones[j]!.getWorldPosition(new Vector3()).toArray();
      world.forEach((x, c) => expect(x).toBeCloseTo(rig.skeleton.joints[3 * j + c]!, 6));
      expect(bones[j]!.quaternion.w).toBe(1);
    }
    expect(meshes).toHaveLength(1);
    expect(meshes[0]!.matrixWorld.equals(group.matrixWorld)).toBe(true);
    expect(meshes[0]!.material).toBe((source.children[0] as SkinnedMesh).material);
    // Rest pose = the input mesh in world space.
    expect(maxDifference(deformedPositions(group), extractMesh(source).positions)).toBeLessThan(1e-6);
  });

  it('puts the root bone first whatever its index, and refuses a rig for another mesh', () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 3, k: 2, root: 1 });
    const { skeleton, bones } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });
    expect(skeleton.bones.map((b) => b.name)).toEqual(['j1', 'j0', 'j2']);
    expect(bones[0]!.parent).toBe(bones[1]);
    const wrong = { ...rig, vertexMap: rig.vertexMap.subarray(1) };
    expect(() => buildSkinnedObject(source, wrong, { extracted: extractMesh(source) })).toThrow(/maps \d+ input vertices but the model has \d+/);
  });
});

describe('exportGlb', () => {
  for (const root of [0, 1]) {
    it(`round-trips joints, names, parents and weights through a valid GLB (root ${root})`, async () => {
      const source = cylinderModel();
      const rig = chainRig(source, { joints: 3, k: 3, root });
      const built = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });
      const glb = await exportGlb(built.group);
      await expectValid(glb);
      const json = glbJson(glb);
      expect(json.scenes[0].nodes).toHaveLength(2); // the root bone and the skinned mesh
      expect(json.skins).toHaveLength(1);

      const back = await reimport(glb);
      const read = readSkeleton(back);
      expect([...read.skeleton.names].sort()).toEqual(['j0', 'j1', 'j2']);
      expect(read.skeleton.names[read.skeleton.root]).toBe(`j${root}`);
      read.skeleton.names.forEach((name, i) => {
        const j = rig.skeleton.names.indexOf(name);
        for (let c = 0; c < 3; c++) expect(Math.abs(read.skeleton.joints[3 * i + c]! - rig.skeleton.joints[3 * j + c]!)).toBeLessThan(1e-5);
        const parent = read.skeleton.parents[i]!;
        expect(parent < 0 ? null : read.skeleton.names[parent]).toBe(rig.skeleton.parents[j]! < 0 ? null : rig.skeleton.names[rig.skeleton.parents[j]!]);
      });
      expect(read.warnings).toEqual([]);

      // Same merged vertex order before and after (one indexed mesh), so weights compare 1:1.
      const merged = [...rig.vertexMap.keys()];
      const expected = weightsByName(rig.influences, rig.skeleton.names, Array.from(merged, (m) => rig.vertexMap[m]!));
      const actual = weightsByName(read.influences, read.skeleton.names, merged);
      let worst = 0;
      expected.forEach((e, v) => {
        for (const name of new Set([...e.keys(), ...actual[v]!.keys()])) worst = Math.max(worst, Math.abs((e.get(name) ?? 0) - (actual[v]!.get(name) ?? 0)));
      });
      expect(worst).toBeLessThan(1e-3);
    });
  }

  it("keeps GLTFExporter's notes off the console: what it does by itself is dropped, the rest become warnings", async () => {
    const source = cylinderModel();
    const built = buildSkinnedObject(source, chainRig(source, { joints: 3, k: 3 }), { extracted: extractMesh(source) });
    const mesh = built.meshes[0]!;
    const normal = mesh.geometry.getAttribute('normal');
    for (let i = 0; i < normal.count; i++) normal.setXYZ(i, 3 * normal.getX(i), 3 * normal.getY(i), 3 * normal.getZ(i)); // it renormalises these
    mesh.material = new MeshPhongMaterial(); // it writes this one as PBR (OBJ and FBX give Phong)
    mesh.userData = { id: 1n }; // it cannot serialise this: data lost, worth a warning
    const warn = vi.spyOn(console, 'warn'), error = vi.spyOn(console, 'error');
    const warnings: string[] = [];
    try {
      await expectValid(await exportGlb(built.group, { warnings }));
      expect(warn).not.toHaveBeenCalled();
      expect(error).not.toHaveBeenCalled();
    } finally {
      warn.mockRestore();
      error.mockRestore();
    }
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/^GLB export: userData of 'body' won't be serialized because of JSON.stringify error - .*BigInt/);
    expect(console.warn).not.toBe(warn); // the console is given back
  });

  it('deforms the re-imported mesh exactly as the original under the same pose', async () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 3, k: 3 });
    const { group } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });
    const back = await reimport(await exportGlb(group));
    const rotations = { j0: [new Vector3(1, 0, 0), 0.3], j1: [new Vector3(0, 0, 1), 0.9], j2: [new Vector3(1, 1, 0), -0.6] } as const;
    const rest = deformedPositions(group);
    pose(group, rotations as unknown as Record<string, [Vector3, number]>);
    pose(back, rotations as unknown as Record<string, [Vector3, number]>);
    const original = deformedPositions(group);
    expect(maxDifference(original, rest)).toBeGreaterThan(0.5); // the pose does move the mesh
    expect(maxDifference(deformedPositions(back), original)).toBeLessThan(1e-4);
  });

  it('writes 8 influences as JOINTS_0/1 and WEIGHTS_0/1, and 4 renormalised ones', async () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 10, k: 8, spread: 3 });
    const { group } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });

    const glb8 = await exportGlb(group, { influences: 8 });
    await expectValid(glb8);
    expect(Object.keys(glbJson(glb8).meshes[0].primitives[0].attributes)).toEqual(expect.arrayContaining(['JOINTS_0', 'WEIGHTS_0', 'JOINTS_1', 'WEIGHTS_1']));
    const read8 = readSkeleton(await reimport(glb8));
    expect(read8.influences.k).toBe(8);

    const glb4 = await exportGlb(group);
    await expectValid(glb4);
    expect(Object.keys(glbJson(glb4).meshes[0].primitives[0].attributes)).not.toContain('JOINTS_1');
    const read4 = readSkeleton(await reimport(glb4));
    expect(read4.influences.k).toBe(4);
    for (let v = 0; v < 50; v++) {
      const sum = [0, 1, 2, 3].reduce((s, c) => s + read4.influences.weights[v * 4 + c]!, 0);
      expect(sum).toBeCloseTo(1, 6);
    }
    // The export left the object as it was: four drawn influences, nothing else.
    const geometry = (group.children.find((c) => (c as SkinnedMesh).isSkinnedMesh) as SkinnedMesh).geometry;
    expect(Object.keys(geometry.attributes).sort()).toEqual(['normal', 'position', 'skinIndex', 'skinWeight', 'uv']);
  });

  it('bakes an animation clip that plays back on the re-imported bones', async () => {
    const source = cylinderModel();
    const rig = chainRig(source, { joints: 4, k: 3 });
    const { group } = buildSkinnedObject(source, rig, { extracted: extractMesh(source) });
    const clip = motionTestClip(rig.skeleton);
    const glb = await exportGlb(group, { animation: clip });
    await expectValid(glb);
    const json = glbJson(glb);
    expect(json.animations).toHaveLength(1);
    expect(json.animations[0].channels).toHaveLength(3);
    const back = await reimport(glb);
    expect(back.animations[0]!.tracks.map((t) => t.name).sort()).toEqual(clip.tracks.map((t) => t.name).sort());
  });
});
