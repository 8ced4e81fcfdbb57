/**
 * Per-stage timings of the whole pipeline on one mesh, the median of several runs: the four stages
 * as RigSession measures them, and inside each stage every core call (timedCore.ts), so the part
 * of a stage not spent in the core is the networks and the TypeScript around them. Runs the same in
 * Node and in a browser page (the caller measures memory, which each measures its own way).
 */
import { median } from '../base/median';
import type { StageName, TriangleMesh } from '../base/types';
import { RigSession, type RigEnvironment } from '../rig/rig';
import { timedCore } from './timedCore';

export const STAGES: StageName[] = ['preprocess', 'joints', 'connectivity', 'skinning'];

export interface PipelineTimings {
  vertices: number;
  faces: number;
  runs: number;
  /** Joints found (last run). */
  joints: number;
  /** Median milliseconds per stage, and of the whole rig. */
  stageMs: Record<StageName, number>;
  totalMs: number;
  /** Median milliseconds per "stage.coreFunction" (all calls of a run summed). */
  coreMs: Record<string, number>;
}

/**
 * Rigs the mesh `runs` times (fresh session each) and returns the medians. With `bones` (a fixed
 * skeleton, e.g. a synthetic scene's 40 joints), the joint stage still runs the networks and the
 * mean-shift on the mesh, but connectivity and skinning work on those bones: the pipeline's cost at
 * a known bone count, whatever the networks find.
 */
export async function benchPipeline(env: RigEnvironment, mesh: TriangleMesh, runs: number,
  bones?: { joints: Float32Array; parents: Int32Array }): Promise<PipelineTimings> {
  const stageRuns: Record<StageName, number[]> = { preprocess: [], joints: [], connectivity: [], skinning: [] };
  const totals: number[] = [];
  const coreRuns = new Map<string, number[]>();
  let joints = 0;
  for (let r = 0; r < runs; r++) {
    const { core, timings } = timedCore(env.core);
    const t0 = performance.now();
    const session = RigSession.create({ core, nets: env.nets }, mesh, (stage) => { timings.label = stage; });
    const found = await session.joints();
    const skeleton = await session.connect(bones ? bones.joints : found);
    await session.skin(bones ? { ...skeleton, parents: bones.parents, root: bones.parents.indexOf(-1) } : skeleton);
    totals.push(performance.now() - t0);
    joints = skeleton.parents.length;
    for (const s of STAGES) stageRuns[s].push(1000 * session.seconds[s]);
    for (const [key, { ms }] of timings.totals) {
      if (!coreRuns.has(key)) coreRuns.set(key, new Array<number>(r).fill(0));
      coreRuns.get(key)!.push(ms);
    }
    for (const list of coreRuns.values()) if (list.length < r + 1) list.push(0);
  }
  const stageMs = Object.fromEntries(STAGES.map((s) => [s, median(stageRuns[s])])) as Record<StageName, number>;
  const coreMs = Object.fromEntries([...coreRuns].map(([k, v]) => [k, median(v)]));
  return { vertices: mesh.positions.length / 3, faces: mesh.faces.length / 3, runs, joints, stageMs, totalMs: median(totals), coreMs };
}
