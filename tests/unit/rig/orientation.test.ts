// Orientation warnings (web/src/rig/orientation.ts) on the built-in samples, through preprocess as
// the app and the CLI run it: upright gets none; upside down, lying on the back or front, lying on
// the side and facing sideways each get the warning that names what was detected and what RigNet
// expects. The rates on the data set are in docs/ROBUSTNESS.md (scripts/orientation-check.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from '../../../web/src/core/loadCore.ts';
import type { RignetCore } from '../../../web/src/core/rignetCore.ts';
import { DEFAULT_FEATURES } from '../../../web/src/nets/netSession.ts';
import { detectedUp, groundMeasures, inputAxis, quarterTurnAboutY, turnUpToY, UP_AXES, uprightScores, type UpAxis } from '../../../web/src/rig/orientation.ts';
import { preprocess } from '../../../web/src/rig/preprocess.ts';
import { mapPositions, sampleMesh } from '../../fixtures/badInputs.ts';

type Turn = (x: number, y: number, z: number) => [number, number, number];
const EXPECTS = /\(RigNet expects Y up, facing \+Z(; if so, set the up axis to [+-][xyz])?\)$/;
const ORIENTATION = /upside down|lying|mirror-symmetric/;

let core: RignetCore;
beforeAll(async () => { core = await loadCore(); });

async function warnings(name: 'humanoid' | 'quadruped', turn: Turn, up: UpAxis = '+y'): Promise<string[]> {
  const p = preprocess(core, mapPositions(await sampleMesh(name), turn), DEFAULT_FEATURES, { up });
  return p.warnings.filter((w) => ORIENTATION.test(w));
}

describe('orientation warnings on the samples', () => {
  it.each(['humanoid', 'quadruped'] as const)('the %s sample as shipped (upright) gets none', async (name) => {
    expect(await warnings(name, (x, y, z) => [x, y, z])).toEqual([]);
  });

  const humanoidCases: [string, Turn, RegExp][] = [
    ['rotated 180 degrees about x: upside down', (x, y, z) => [x, -y, -z], /^the mesh looks upside down \(its up looks like -y: the flat, wide base it would stand on is at the top\) \(.*set the up axis to -y\)$/],
    ['rotated 180 degrees about z: upside down', (x, y, z) => [-x, -y, z], /^the mesh looks upside down/],
    ['rotated 90 degrees about x: lying on its front', (x, y, z) => [x, -z, y], /^the mesh looks like it is lying on its back or front \(its up looks like \+z, its base at -z\) \(.*set the up axis to \+z\)$/],
    ['rotated -90 degrees about x: lying on its back', (x, y, z) => [x, z, -y], /^the mesh looks like it is lying on its back or front \(its up looks like -z, its base at \+z\) \(.*set the up axis to -z\)$/],
    ['rotated 90 degrees about z: lying on its side', (x, y, z) => [y, -x, z], /^the mesh looks mirror-symmetric about y, not x/],
    ['rotated 90 degrees about y: facing sideways', (x, y, z) => [z, y, -x], /^the mesh looks mirror-symmetric about z, not x/],
  ];
  it.each(humanoidCases)('the humanoid %s', async (_, turn, message) => {
    const w = await warnings('humanoid', turn);
    expect(w, w.join('; ')).toHaveLength(1);
    expect(w[0]).toMatch(message);
    expect(w[0]).toMatch(EXPECTS);
  });

  it('advice names the input axis, whatever the up axis is set to: never the current setting', async () => {
    // Turned upside down and set to -y: upright for the networks, nothing to say.
    expect(await warnings('humanoid', (x, y, z) => [x, -y, -z], '-y')).toEqual([]);
    // Upright but set to -y by mistake: the advice is +y, said as a change of the setting.
    const w = await warnings('humanoid', (x, y, z) => [x, y, z], '-y');
    expect(w).toHaveLength(1);
    expect(w[0]).toMatch(/its up looks like \+y.*set the up axis to \+y instead of -y\)$/);
    // Lying on its front and set to +z: right, nothing to say; set to -z: the advice is +z.
    expect(await warnings('humanoid', (x, y, z) => [x, -z, y], '+z')).toEqual([]);
    expect((await warnings('humanoid', (x, y, z) => [x, -z, y], '-z')).join('; ')).toMatch(/set the up axis to \+z instead of -z\)$/);
  });

  it('inputAxis inverts the turn of every setting, with and without the quarter turn', () => {
    const vector = (a: UpAxis) => Float32Array.from({ '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] }[a]);
    const axis = (v: Float32Array) => UP_AXES.find((a) => vector(a).every((x, i) => Math.abs(x - v[i]!) < 1e-6))!;
    for (const current of UP_AXES) {
      for (const truth of UP_AXES) {
        const seen = turnUpToY(vector(truth), current);  // where the input's real up ends up for the networks
        expect(inputAxis(current, axis(seen))).toBe(truth);
        expect(inputAxis(current, axis(quarterTurnAboutY(seen)), true)).toBe(truth);
        expect(axis(turnUpToY(vector(truth), truth))).toBe('+y');  // and setting it makes it up
      }
    }
  });

  it('the quadruped upside down is detected too', async () => {
    const w = await warnings('quadruped', (x, y, z) => [x, -y, -z]);
    expect(w.join('; ')).toMatch(/looks upside down/);
  });

  it('the upright score ranks +y first for the humanoid, by more than the margin', async () => {
    const p = preprocess(core, await sampleMesh('humanoid'), DEFAULT_FEATURES);
    const g = groundMeasures(core, p.net.positions, p.net.faces);
    const s = uprightScores(g);
    expect(Math.max(s['-y'], s['+z'], s['-z'])).toBeLessThan(s['+y']);
    expect(detectedUp(g)).toBeNull();
  });

  it('a cube has no up: every candidate ties and nothing is detected', () => {
    const p = Float32Array.of(-1, -1, -1, 1, -1, -1, -1, 1, -1, 1, 1, -1, -1, -1, 1, 1, -1, 1, -1, 1, 1, 1, 1, 1);
    const f = Int32Array.of(0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5);
    expect(detectedUp(groundMeasures(core, p, f))).toBeNull();
  });
});
