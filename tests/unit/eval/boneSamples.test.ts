import { describe, expect, it } from 'vitest';
import { BONE_SAMPLE_SPACING, boneSamples } from '../../../web/src/eval/boneSamples';

describe('boneSamples', () => {
  it('samples a 0.1 bone at spacing 0.005 with both ends: 21 points', () => {
    const samples = boneSamples(Float32Array.of(0, 0, 0, 0, 0.1, 0), Int32Array.of(-1, 0));
    expect(samples.length / 3).toBe(21);
    for (let k = 0; k < 21; k++) {
      expect(samples[3 * k]).toBe(0);
      expect(samples[3 * k + 1]).toBeCloseTo(k * BONE_SAMPLE_SPACING, 6);
    }
    expect(samples[1]).toBe(0); // the root end
    expect(samples[3 * 20 + 1]).toBe(Math.fround(0.1)); // the child end, exactly
  });

  it('keeps spacing at most 0.005 when the length is not a multiple', () => {
    // Length 0.0123: ceil(2.46) = 3 steps of 0.0041.
    const samples = boneSamples(Float32Array.of(0, 0, 0, 0.0123, 0, 0), Int32Array.of(-1, 0));
    expect(samples.length / 3).toBe(4);
    expect(samples[3]).toBeCloseTo(0.0041, 6);
  });

  it('counts each shared joint once and keeps a lone root', () => {
    // Root at 0 with two children 0.01 away: 1 root + 2 bones x 2 steps = 5 samples.
    const joints = Float32Array.of(0, 0, 0, 0.01, 0, 0, -0.01, 0, 0);
    expect(boneSamples(joints, Int32Array.of(-1, 0, 0)).length / 3).toBe(5);
    expect(Array.from(boneSamples(Float32Array.of(1, 2, 3), Int32Array.of(-1)))).toEqual([1, 2, 3]);
  });
});
