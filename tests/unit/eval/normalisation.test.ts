import { describe, expect, it } from 'vitest';
import { normalisationScale, scaled } from '../../../web/src/eval/normalisation';

describe('normalisation', () => {
  it('scales by 1 / the longest bounding-box side', () => {
    const vertices = Float32Array.of(-1, 0, 0, 1, 4, 0.5, 0, 2, -0.5);
    expect(normalisationScale(vertices)).toBe(0.25); // y spans 0..4
    expect(Array.from(scaled(vertices, 0.25)).slice(3, 6)).toEqual([0.25, 1, 0.125]);
  });

  it('is 1 for an already normalised mesh and keeps NaN diameters missing', () => {
    expect(normalisationScale(Float32Array.of(0, 0, 0, 0.5, 1, 0.2))).toBe(1);
    expect(scaled(Float32Array.of(Number.NaN, 2), 0.5)[0]).toBeNaN();
  });

  it('refuses a mesh with no extent', () => {
    expect(() => normalisationScale(Float32Array.of(1, 1, 1, 1, 1, 1))).toThrow(/extent/);
  });
});
