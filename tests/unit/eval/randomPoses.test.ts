import { describe, expect, it } from 'vitest';
import { mulberry32 } from '../../../web/src/base/seededRandom';
import { DEFAULT_POSE_COUNT, randomPoses } from '../../../web/src/eval/randomPoses';

describe('randomPoses', () => {
  it('is deterministic for a seed and differs between seeds', () => {
    const a = randomPoses(20, 10, 42);
    const b = randomPoses(20, 10, 42);
    const c = randomPoses(20, 10, 43);
    expect(a).toEqual(b);
    expect(a[0].anglesDegrees).not.toEqual(c[0].anglesDegrees);
    expect(randomPoses(3).length).toBe(DEFAULT_POSE_COUNT);
  });

  it('draws unit axes and angles within [-30, 30] degrees, spread over the range', () => {
    const poses = randomPoses(100, 10, 1);
    let lo = Infinity;
    let hi = -Infinity;
    for (const { axes, anglesDegrees } of poses) {
      for (let j = 0; j < 100; j++) {
        expect(Math.hypot(axes[3 * j], axes[3 * j + 1], axes[3 * j + 2])).toBeCloseTo(1, 12);
        lo = Math.min(lo, anglesDegrees[j]);
        hi = Math.max(hi, anglesDegrees[j]);
      }
    }
    expect(lo).toBeGreaterThanOrEqual(-30);
    expect(hi).toBeLessThanOrEqual(30);
    expect(lo).toBeLessThan(-29); // 1000 draws: both ends are reached closely
    expect(hi).toBeGreaterThan(29);
  });

  it('mulberry32 gives uniform floats in [0, 1) reproducibly', () => {
    const r = mulberry32(123);
    const first = [r(), r(), r()];
    const again = mulberry32(123);
    expect([again(), again(), again()]).toEqual(first);
    let sum = 0;
    for (let i = 0; i < 10000; i++) {
      const x = r();
      expect(x >= 0 && x < 1).toBe(true);
      sum += x;
    }
    expect(sum / 10000).toBeCloseTo(0.5, 1);
  });
});
