/**
 * Files shared with scripts/baseline_bbw.py, so the BBW baseline is solved in Python (libigl) but
 * scored by the same TypeScript metric code on exactly the same vertices and joints:
 *   `rignet eval --dump DIR` writes, per model, <id>.mesh.json (counts, parents, joint positions),
 *   <id>.vertices.f32 (#V x 3) and <id>.faces.i32 (#F x 3), little-endian, in the metric frame
 *   (reference mesh scaled to longest side 1; the mesh `rignet eval` scores, vertex for vertex);
 *   baseline_bbw.py writes <id>.bbw.f32 (#V x #J weights) and <id>.bbw.json ({status, reason, seconds});
 *   `rignet eval --bbw DIR` reads them back.
 * These files are derived from the data set: they belong under /work/cache, never in the repo.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { scaled } from '../eval/normalisation.ts';
import type { ReferenceRig } from '../eval/referenceRig.ts';
import type { InvalidModel } from '../eval/skeletonMetrics.ts';

export interface MeshDumpHeader {
  name: string;
  vertices: number;
  faces: number;
  joints: number;
  parents: number[];
  /** #J x 3, metric frame. */
  jointPositions: number[];
  /** The factor input units were multiplied by. */
  scale: number;
}

export function writeMeshDump(dir: string, name: string, reference: ReferenceRig): void {
  mkdirSync(dir, { recursive: true });
  const s = reference.scale;
  const header: MeshDumpHeader = {
    name,
    vertices: reference.mesh.positions.length / 3,
    faces: reference.mesh.faces.length / 3,
    joints: reference.skeleton.parents.length,
    parents: [...reference.skeleton.parents],
    jointPositions: [...scaled(reference.skeleton.joints, s)],
    scale: s,
  };
  writeFileSync(join(dir, `${name}.mesh.json`), JSON.stringify(header) + '\n');
  writeFileSync(join(dir, `${name}.vertices.f32`), bytes(scaled(reference.mesh.positions, s)));
  writeFileSync(join(dir, `${name}.faces.i32`), bytes(reference.mesh.faces));
}

export interface ExternalWeights {
  weights: Float32Array | InvalidModel;
  seconds: number;
}

/** The BBW weights of a model, or undefined when the script did not run on it. */
export function readBbwWeights(dir: string, name: string): ExternalWeights | undefined {
  const meta = join(dir, `${name}.bbw.json`);
  if (!existsSync(meta)) return undefined;
  const m = JSON.parse(readFileSync(meta, 'utf8')) as { status: string; reason?: string; seconds?: number };
  const seconds = m.seconds ?? Number.NaN;
  if (m.status !== 'ok') return { weights: { valid: false, reason: `${m.status}: ${m.reason ?? 'no reason given'}` }, seconds };
  const data = readFileSync(join(dir, `${name}.bbw.f32`));
  const weights = new Float32Array(data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength));
  return { weights, seconds };
}

function bytes(a: Float32Array | Int32Array): Uint8Array {
  return new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
}
