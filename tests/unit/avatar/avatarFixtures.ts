// Shared by the avatar tests: characters read from files as rigs, transformed copies, and the
// statistics the motion tests compare with.
import { readFileSync } from 'node:fs';
import { Matrix4, type Object3D } from 'three';
import { rebindRig } from '../../../web/src/avatar/bindPose.ts';
import type { RigResult } from '../../../web/src/base/types.ts';
import { extractMesh, type ExtractedMesh } from '../../../web/src/load/extractMesh.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { dataPath, haveData, needsData } from '../../fixtures/sharedData.ts';

export const HUMANOID = 'web/public/samples/humanoid.glb';
export const QUADRUPED = 'web/public/samples/quadruped.glb';
export const QUATERNIUS = dataPath('quaternius-cc0');
export const BVH = dataPath('bvh');
export const haveShared = haveData('quaternius-cc0/Male_Casual.glb', 'bvh/01_01.bvh');
/** For the titles of the tests that need them. */
export const NEEDS_SHARED = `${needsData('quaternius-cc0')}, ${needsData('bvh')}`;

export interface LoadedRig {
  object: Object3D;
  extracted: ExtractedMesh;
  /** The file's own rig as the pipeline would hand it on (no repair: vertexMap is the identity). */
  rig: RigResult;
}

export function bytes(path: string): ArrayBuffer {
  const b = readFileSync(path);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
}

export async function loadRig(path: string): Promise<LoadedRig> {
  const model = await parseModel([{ name: path.split('/').pop()!, data: bytes(path) }]);
  return rigOf(model.object);
}

export function rigOf(object: Object3D): LoadedRig {
  const extracted = extractMesh(object);
  const reading = readSkeleton(object, { extracted });
  const vertexCount = extracted.positions.length / 3;
  return {
    object,
    extracted,
    rig: {
      mesh: extracted,
      vertexMap: Int32Array.from({ length: vertexCount }, (_, v) => v),
      skeleton: reading.skeleton,
      influences: reading.influences,
      seconds: { preprocess: 0, joints: 0, connectivity: 0, skinning: 0 },
      warnings: reading.warnings, findings: [],
    },
  };
}

/** The rig moved by one similarity (joints and mesh). */
export function transformedRig(rig: RigResult, m: Matrix4): RigResult {
  return rebindRig(rig, Array.from(rig.skeleton.parents, () => m.clone()));
}

export function correlation(x: number[], y: number[]): number {
  const mean = (a: number[]) => a.reduce((s, v) => s + v, 0) / a.length;
  const [mx, my] = [mean(x), mean(y)];
  let sxy = 0, sxx = 0, syy = 0;
  for (let i = 0; i < x.length; i++) {
    sxy += (x[i]! - mx) * (y[i]! - my);
    sxx += (x[i]! - mx) ** 2;
    syy += (y[i]! - my) ** 2;
  }
  return sxy / Math.sqrt(sxx * syy);
}

export function maxAbsDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i]! - b[i]!));
  return d;
}
