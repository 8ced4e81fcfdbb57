import { describe, expect, it } from 'vitest';
import { median } from '../../../web/src/base/median';
import { fillMissingDiameters } from '../../../web/src/eval/shapeDiameters';

describe('fillMissingDiameters', () => {
  it('replaces NaN by the median of the finite diameters', () => {
    const filled = fillMissingDiameters(Float32Array.of(0.1, Number.NaN, 0.3, 0.2, Number.NaN));
    expect(Array.from(filled)).toEqual(Array.from(Float32Array.of(0.1, 0.2, 0.3, 0.2, 0.2)));
  });

  it('uses the mean of the two middle values for an even count', () => {
    const filled = fillMissingDiameters(Float32Array.of(0.1, 0.4, Number.NaN, 0.2, 0.3));
    expect(filled[2]).toBeCloseTo(0.25, 7);
  });

  it('leaves a complete set alone and refuses one with no diameter at all', () => {
    expect(Array.from(fillMissingDiameters(Float32Array.of(0.5, 0.25)))).toEqual([0.5, 0.25]);
    expect(() => fillMissingDiameters(Float32Array.of(Number.NaN, Number.NaN))).toThrow(/none/);
  });

  it('median of odd, even and empty lists', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([])).toBeNaN();
  });
});
