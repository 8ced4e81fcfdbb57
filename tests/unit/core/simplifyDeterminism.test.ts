// The wasm core's simplifier on the built-in samples as the pipeline calls it (repaired, normalised,
// then simplified to the networks' vertex budget): the same model scaled by 1e6 or 1e-6 moves a few
// hundred normalised coordinates by 1 ulp, and must still simplify to the same mesh. Before the
// simplifier compared rounded costs (wasm/src/simplify.cpp), the humanoid at x1e6 reordered its
// equal-cost (mirror-image) collapses and came out different, and its rig had 13 joints, not 10.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore';
import { extractMesh } from '../../../web/src/load/extractMesh';
import { parseModel } from '../../../web/src/load/loadModel';

async function sample(name: string): Promise<{ positions: Float32Array; faces: Int32Array }> {
  const file = readFileSync(new URL(`../../../web/public/samples/${name}.glb`, import.meta.url));
  const data = file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength) as ArrayBuffer;
  const model = await parseModel([{ name: `${name}.glb`, data }]);
  const e = extractMesh(model.object, { weld: 'all' });
  return e;
}

describe('rn_simplify (wasm) on the samples', () => {
  for (const name of ['humanoid', 'quadruped']) {
    it(`${name}: scaled by 1e6 or 1e-6, the normalised mesh simplifies the same way`, async () => {
      const core = await loadCore();
      const mesh = await sample(name);
      const prepared = (s: number) => {
        const positions = mesh.positions.map((x) => x * s);  // Float32Array: rounded as a loader would
        const repaired = core.repairMesh(positions, mesh.faces, 1e-6);
        const normalized = core.applyNormalization(repaired.positions, core.normalization(repaired.positions));
        return { normalized, faces: repaired.faces };
      };
      const unit = prepared(1);
      for (const s of [1e6, 1e-6]) {
        const scaled = prepared(s);
        expect(scaled.faces).toEqual(unit.faces);
        const moved = unit.normalized.filter((x, i) => x !== scaled.normalized[i]).length;
        expect(moved, `x${s}: coordinates 1 ulp apart`).toBeGreaterThan(0);
        for (const target of [3000, 1000]) {
          const a = core.simplify(unit.normalized, unit.faces, target);
          const b = core.simplify(scaled.normalized, scaled.faces, target);
          expect(b.faces, `x${s} to ${target}`).toEqual(a.faces);
          let worst = 0;
          for (let i = 0; i < a.positions.length; i++) worst = Math.max(worst, Math.abs(a.positions[i]! - b.positions[i]!));
          expect(worst).toBeLessThan(1e-4);  // quadric optima of points 1 ulp apart: up to 1.1e-5 seen
        }
      }
    });
  }
});
