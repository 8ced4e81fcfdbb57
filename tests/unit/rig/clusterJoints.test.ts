import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { clusterJoints } from '../../../web/src/rig/clusterJoints.ts';
import { DEFAULT_THRESHOLD } from '../../../web/src/rig/clusteringDefaults.ts';
import { box } from '../../fixtures/badInputs.ts';

describe('clusterJoints: the default density threshold falls back when it leaves one joint, or too many', () => {
  let core: RignetCore;
  beforeAll(async () => { core = await loadCore(); });

  // One dominant cluster (2,000 points of attention 1) and a faint one (20 of 0.05): its share of
  // the density (rn_mean_shift: sum over its seeds of their densities), 20 / 4e6 = 5e-6, is below
  // the default threshold.
  const b = box([-0.5, 0, -0.5], [0.5, 1, 0.5]);
  const net = { positions: b.positions, faces: b.faces, oneRing: new Int32Array(0), geoNeighbors: new Int32Array(0), surface: new Float32Array(0), fullVertices: 1000 };
  const displaced: number[] = [], attention: number[] = [];
  for (let i = 0; i < 2000; i++) { displaced.push(0, 0.5, 0); attention.push(1); }
  for (let i = 0; i < 20; i++) { displaced.push(0.3, 0.5, 0); attention.push(0.05); }
  const field = { displaced: Float32Array.from(displaced), attention: Float32Array.from(attention), bandwidth: 0.04 };

  it('an explicit threshold is kept: one joint, no warning', () => {
    const warnings: string[] = [];
    expect(clusterJoints(core, net, field, { symmetry: false, threshold: DEFAULT_THRESHOLD }, warnings)).toHaveLength(3);
    expect(warnings).toEqual([]);
  });

  it('the default is lowered until two joints survive, and the user is told', () => {
    const warnings: string[] = [];
    const joints = clusterJoints(core, net, field, { symmetry: false }, warnings);
    expect(joints).toHaveLength(6);
    expect(Math.max(Math.abs(joints[0]!), Math.abs(joints[3]!))).toBeCloseTo(0.3, 2);
    expect(warnings).toHaveLength(1);
    const lowered = Number(/: lowered it to ([0-9.e-]+) for 2 /.exec(warnings[0]!)?.[1]);
    expect(lowered).toBeLessThan(DEFAULT_THRESHOLD);
    expect(warnings[0]).toMatch(/^1 joint at the default density threshold /);
    expect(clusterJoints(core, net, field, { symmetry: false, threshold: lowered })).toHaveLength(6);  // the rung it names
  });

  // 250 separate spots inside the box (more than MAX_JOINTS), 5 points each: 150 of attention 1,
  // 100 of attention 0.1. Shares (seeds' weights x densities) about 6.6e-3 and 6.6e-5: all pass the
  // default 3e-5, only the heavy ones 3e-4.
  const many = (() => {
    const d: number[] = [], a: number[] = [];
    let spot = 0;
    for (let i = 0; i < 7 && spot < 250; i++) for (let j = 0; j < 7 && spot < 250; j++) for (let k = 0; k < 6 && spot < 250; k++, spot++) {
      for (let r = 0; r < 5; r++) { d.push(-0.42 + 0.13 * i, 0.1 + 0.14 * k, -0.42 + 0.13 * j); a.push(spot < 150 ? 1 : 0.1); }
    }
    return { displaced: Float32Array.from(d), attention: Float32Array.from(a), bandwidth: 0.04 };
  })();

  it('the default is raised until at most MAX_JOINTS remain, and the user is told; an explicit one still refuses', () => {
    const warnings: string[] = [];
    const joints = clusterJoints(core, net, many, { symmetry: false, bandwidth: 0.04 }, warnings);
    expect(joints.length / 3).toBe(150);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/^250 joints at the default density threshold [0-9.e-]+: raised it to [0-9.e-]+ for 150 \(at most 200;/);
    const raised = Number(/raised it to ([0-9.e-]+) /.exec(warnings[0]!)![1]);
    expect(raised).toBeGreaterThan(DEFAULT_THRESHOLD);
    expect(clusterJoints(core, net, many, { symmetry: false, bandwidth: 0.04, threshold: raised })).toHaveLength(450);  // the rung it names
    expect(() => clusterJoints(core, net, many, { symmetry: false, bandwidth: 0.04, threshold: DEFAULT_THRESHOLD })).toThrow(/250 joints found \(at most 200\)/);
  });

  it('meanShiftAtThresholds gives, for each threshold, exactly what meanShift gives at it', () => {
    const points = Float32Array.from(displaced, (x, i) => x + 0.01 * Math.sin(i * 12.9898));  // spread clusters
    const weights = Float32Array.from(attention);
    const thresholds = [1e-8, 1e-5, 1e-3, 0.3];
    for (const symmetric of [false, true]) {
      const all = core.meanShiftAtThresholds(points, weights, { bandwidth: 0.04, symmetric }, thresholds);
      expect(all).toHaveLength(thresholds.length);
      thresholds.forEach((t, i) => {
        const one = core.meanShift(points, weights, { bandwidth: 0.04, symmetric, densityThreshold: t });
        expect(all[i]!.joints).toEqual(one.joints);
        expect(all[i]!.density).toEqual(one.density);
      });
      expect(new Set(all.map((r) => r.joints.length)).size).toBeGreaterThan(1);  // the thresholds differ
    }
  });
});
