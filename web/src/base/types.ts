/**
 * The data the pipeline hands from stage to stage and to the viewer and exporters.
 * Positions are flat #N x 3 Float32Arrays in the input's world units unless a name says
 * "normalized" (RigNet's frame: longest side 1, feet at y = 0, centred on x and z).
 */
import type { Finding } from './finding.ts';

/** A triangle mesh: positions #V x 3, faces #F x 3 vertex indices. */
export interface TriangleMesh {
  positions: Float32Array;
  faces: Int32Array;
}

/** A joint hierarchy. joints #J x 3; parents #J with -1 at the root only. */
export interface Skeleton {
  joints: Float32Array;
  parents: Int32Array;
  names: string[];
  root: number;
}

/** Sparse skinning weights: the k largest influences per vertex, sorted by weight descending,
 * summing to 1. joints/weights: #V x k (unused slots: joint 0 with weight 0). */
export interface SkinInfluences {
  k: number;
  joints: Uint16Array;
  weights: Float32Array;
}

export type StageName = 'preprocess' | 'joints' | 'connectivity' | 'skinning';

export interface RigResult {
  /** The mesh the weights belong to: the input mesh after repair (welded, cleaned), full resolution. */
  mesh: TriangleMesh;
  /** For each input vertex, its vertex in `mesh` (-1 when it was dropped as unreferenced). */
  vertexMap: Int32Array;
  skeleton: Skeleton;
  influences: SkinInfluences;
  /** Seconds per stage. */
  seconds: Record<StageName, number>;
  /** Things the user should know (mesh repaired, orientation guessed, ...). */
  warnings: string[];
  /** What is structurally wrong with the skeleton (web/src/check), worst first; empty when nothing is. */
  findings: Finding[];
}
