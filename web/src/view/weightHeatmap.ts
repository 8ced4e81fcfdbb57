/**
 * Colours a rigged model by its skinning: the weights of one joint (blue 0 -> red 1), or the
 * vertices findWeightProblems flagged, or back to its own look.
 *
 * Each mesh gets a copy of its material with vertex colours on and textures off (the weights must
 * not be tinted by the albedo) and a colour attribute; the originals are kept and put back by
 * showShaded() and withOriginalLook() (which export uses, so no heat map colour lands in a file).
 * Vertices are the rendered meshes' own; `rigVertex[m][v]` says which vertex of the RigResult's mesh
 * vertex v of mesh m is (-1: dropped by repair, drawn neutral).
 */
import {
  BufferAttribute, Color, MeshStandardMaterial, SRGBColorSpace, type BufferGeometry, type Material, type Mesh,
} from 'three';
import type { SkinInfluences } from '../base/types.ts';
import { PROBLEM_FAR, PROBLEM_SPREAD, PROBLEM_UNWEIGHTED } from './weightProblems.ts';

export type HeatmapMode = 'shaded' | 'weights' | 'problems';

/** The weight ramp, in sRGB: dark blue, light blue, green, yellow, red. */
const RAMP_STOPS: [number, number, number][] = [
  [0.13, 0.2, 0.6], [0.16, 0.56, 0.96], [0.25, 0.82, 0.42], [1.0, 0.83, 0.15], [0.93, 0.17, 0.12],
];
const RAMP_SIZE = 256;
/** RAMP_SIZE x 3 linear RGB, built once. */
const RAMP = buildRamp();

const NEUTRAL = new Color().setRGB(0.5, 0.53, 0.58, SRGBColorSpace);
const UNWEIGHTED = new Color().setRGB(0.95, 0.2, 0.95, SRGBColorSpace);
const FAR = new Color().setRGB(0.95, 0.18, 0.14, SRGBColorSpace);
const SPREAD = new Color().setRGB(1.0, 0.6, 0.1, SRGBColorSpace);

interface Painted {
  mesh: Mesh;
  original: Material | Material[];
  painted: Material | Material[];
  /** The geometry's own colour attribute, if it had one. */
  ownColor: BufferAttribute | undefined;
  /** The heat map's colours, made at the first paint (a rig looked at only shaded never needs them). */
  color: BufferAttribute | null;
  rigVertex: Int32Array;
}

export class WeightHeatmap {
  private readonly painted: Painted[];
  private current: HeatmapMode = 'shaded';

  constructor(meshes: Mesh[], rigVertex: Int32Array[]) {
    this.painted = meshes.map((mesh, m) => {
      const geometry = mesh.geometry as BufferGeometry;
      return {
        mesh,
        original: mesh.material,
        painted: Array.isArray(mesh.material) ? mesh.material.map(paintable) : paintable(mesh.material),
        ownColor: geometry.getAttribute('color') as BufferAttribute | undefined,
        color: null,
        rigVertex: rigVertex[m]!,
      };
    });
  }

  get mode(): HeatmapMode {
    return this.current;
  }

  /** Colours every vertex by its weight on `joint` (influences on the RigResult's vertices). */
  showWeights(influences: SkinInfluences, joint: number): void {
    const { k } = influences;
    this.paint((r, out, i) => {
      let w = 0;
      if (r >= 0) for (let s = 0; s < k; s++) if (influences.joints[r * k + s] === joint) w += influences.weights[r * k + s]!;
      const c = 3 * Math.min(RAMP_SIZE - 1, Math.max(0, Math.round(w * (RAMP_SIZE - 1))));
      out[i] = RAMP[c]!;
      out[i + 1] = RAMP[c + 1]!;
      out[i + 2] = RAMP[c + 2]!;
    });
    this.current = 'weights';
  }

  /** Problem vertices in colour (magenta: unweighted, red: far, orange: spread), the rest grey. */
  showProblems(flags: Uint8Array): void {
    this.paint((r, out, i) => {
      const f = r >= 0 ? flags[r]! : 0;
      const c = f & PROBLEM_UNWEIGHTED ? UNWEIGHTED : f & PROBLEM_FAR ? FAR : f & PROBLEM_SPREAD ? SPREAD : NEUTRAL;
      out[i] = c.r;
      out[i + 1] = c.g;
      out[i + 2] = c.b;
    });
    this.current = 'problems';
  }

  /** The model's own materials and colours again. */
  showShaded(): void {
    for (const p of this.painted) {
      p.mesh.material = p.original;
      setColor(p.mesh.geometry as BufferGeometry, p.ownColor);
    }
    this.current = 'shaded';
  }

  /** Runs fn with the model's own look (materials, colour attributes), then puts the heat map back. */
  async withOriginalLook<T>(fn: () => Promise<T>): Promise<T> {
    const saved = this.painted.map((p) => [p.mesh.material, (p.mesh.geometry as BufferGeometry).getAttribute('color')] as const);
    for (const p of this.painted) {
      p.mesh.material = p.original;
      setColor(p.mesh.geometry as BufferGeometry, p.ownColor);
    }
    try {
      return await fn();
    } finally {
      this.painted.forEach((p, i) => {
        p.mesh.material = saved[i]![0];
        setColor(p.mesh.geometry as BufferGeometry, saved[i]![1] as BufferAttribute | undefined);
      });
    }
  }

  dispose(): void {
    this.showShaded();
    for (const p of this.painted) for (const m of [p.painted].flat()) m.dispose();
  }

  private paint(colorOf: (rigVertex: number, out: Float32Array, offset: number) => void): void {
    for (const p of this.painted) {
      p.color ??= new BufferAttribute(new Float32Array((p.mesh.geometry as BufferGeometry).getAttribute('position').count * 3), 3);
      const out = p.color.array as Float32Array;
      for (let v = 0; v < p.rigVertex.length; v++) colorOf(p.rigVertex[v]!, out, 3 * v);
      p.color.needsUpdate = true;
      setColor(p.mesh.geometry as BufferGeometry, p.color);
      p.mesh.material = p.painted;
    }
  }
}

/** Per mesh: its vertex -> the RigResult mesh's vertex, through the merge (parts) and the repair. */
export function rigVertexMaps(parts: { vertexMap: Uint32Array }[], repairMap: Int32Array): Int32Array[] {
  return parts.map((part) => Int32Array.from(part.vertexMap, (merged) => repairMap[merged] ?? -1));
}

/** A copy of a material that shows vertex colours unlit by textures; keeps its lighting model. */
function paintable(material: Material): Material {
  const standard = material as MeshStandardMaterial;
  const copy = standard.color && !(material as { isShaderMaterial?: boolean }).isShaderMaterial
    ? (material.clone() as MeshStandardMaterial)
    : new MeshStandardMaterial({ roughness: 0.75, metalness: 0 });
  copy.color.set(0xffffff);
  copy.map = null;
  if ('emissiveMap' in copy) copy.emissiveMap = null;
  if (copy.emissive) copy.emissive.set(0x000000);
  if ('metalness' in copy) copy.metalness = Math.min(copy.metalness, 0.1);
  copy.vertexColors = true;
  copy.transparent = false;
  copy.opacity = 1;
  copy.needsUpdate = true;
  return copy;
}

function setColor(geometry: BufferGeometry, color: BufferAttribute | undefined): void {
  if (color) geometry.setAttribute('color', color);
  else geometry.deleteAttribute('color');
}

function buildRamp(): Float32Array {
  const out = new Float32Array(RAMP_SIZE * 3);
  const c = new Color();
  for (let i = 0; i < RAMP_SIZE; i++) {
    const t = (i / (RAMP_SIZE - 1)) * (RAMP_STOPS.length - 1);
    const s = Math.min(Math.floor(t), RAMP_STOPS.length - 2);
    const u = t - s;
    const [a, b] = [RAMP_STOPS[s]!, RAMP_STOPS[s + 1]!];
    c.setRGB(a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u, SRGBColorSpace);
    out.set([c.r, c.g, c.b], 3 * i);
  }
  return out;
}
