// The gallery's pure part (scripts/gallery/galleryLayout.ts): where the camera looks from, the
// framing of a mesh in its thumbnail, the caption from a rig's findings, the split into sheets.
import { describe, expect, it } from 'vitest';
import {
  captionLines, chooseView, extentOf, findingSummary, fitFrame, flagged, sheetsOf, toPixels, toView,
} from '../../../scripts/gallery/galleryLayout.ts';

describe('chooseView', () => {
  it('looks at a T-posed biped from the front, a quadruped from the side, a ray from above', () => {
    expect(chooseView([1.6, 1.8, 0.3])).toBe('front');
    expect(chooseView([0.4, 1.2, 2.0])).toBe('side');
    expect(chooseView([1.5, 0.2, 1.2])).toBe('top');
  });

  it('keeps the front unless another side is clearly thinner than the depth', () => {
    expect(chooseView([1, 1, 1])).toBe('front');
    expect(chooseView([0.85, 2, 1])).toBe('front');
    expect(chooseView([0.75, 2, 1])).toBe('side');
  });
});

describe('toView', () => {
  const p = [1, 2, 3];
  it('maps x, y, z to right, up, towards the camera for each view', () => {
    expect(Array.from(toView('front', p))).toEqual([1, 2, 3]);
    expect(Array.from(toView('side', p))).toEqual([-3, 2, 1]);
    expect(Array.from(toView('top', p))).toEqual([-1, 3, 2]);
  });

  it('is a proper rotation (faces keep their winding)', () => {
    for (const view of ['front', 'side', 'top'] as const) {
      const [ex, ey, ez] = [toView(view, [1, 0, 0]), toView(view, [0, 1, 0]), toView(view, [0, 0, 1])];
      const cross = [ex[1]! * ey[2]! - ex[2]! * ey[1]!, ex[2]! * ey[0]! - ex[0]! * ey[2]!, ex[0]! * ey[1]! - ex[1]! * ey[0]!];
      expect(cross.map((c) => c + 0)).toEqual(Array.from(ez, (c) => c + 0));  // -0 and +0 alike
    }
  });
});

describe('fitFrame and toPixels', () => {
  it('centres the points and fits the longer side inside the margins', () => {
    const mesh = new Float32Array([-1, 0, -5, 1, 4, 5]);  // 2 wide, 4 tall in the front view
    const f = fitFrame('front', 200, 10, mesh);
    expect(f.scale).toBeCloseTo(180 / 4);
    const px = toPixels(f, mesh);
    expect(Array.from(px.slice(0, 2))).toEqual([100 - 45, 10]);
    expect(Array.from(px.slice(3, 5))).toEqual([100 + 45, 190]);
    expect(px[2]).toBeCloseTo(-5 * 45);
  });

  it('frames every set, so a joint outside the mesh still shows', () => {
    const f = fitFrame('front', 100, 0, new Float32Array([0, 0, 0, 1, 1, 0]), new Float32Array([3, 0, 0]));
    const px = toPixels(f, new Float32Array([3, 0, 0]));
    expect(px[0]).toBeCloseTo(100);
  });

  it('survives a single point and no points', () => {
    expect(fitFrame('front', 100, 5, new Float32Array([1, 1, 1])).scale).toBe(1);
    expect(fitFrame('side', 100, 5).centre).toEqual([0, 0, 0]);
  });

  it('extentOf measures the box of all sets', () => {
    expect(extentOf(new Float32Array([0, 0, 0, 1, 2, 3]), [-1, 0, 0])).toEqual([2, 2, 3]);
    expect(extentOf()).toEqual([0, 0, 0]);
  });
});

describe('captions', () => {
  const f = (kind: 'parallel-chains' | 'bone-outside' | 'root-off-centre') => ({ kind });

  it('names each kind once, in the order found (worst first), with its count', () => {
    expect(findingSummary([f('parallel-chains'), f('bone-outside'), f('parallel-chains')])).toBe('parallel-chains ×2, bone-outside');
    expect(findingSummary([])).toBe('no findings');
  });

  it('gathers the joints and bones the findings name', () => {
    expect(flagged([{ joints: [3, 1], bones: [3] }, { joints: [1, 7], bones: [] }])).toEqual({ joints: [1, 3, 7], bones: [3] });
  });

  it('says the name, the view when not the front, both joint counts and both sides\' findings', () => {
    expect(captionLines({
      name: 'Horse', view: 'side',
      ours: { joints: 45, findings: [f('parallel-chains')] },
      reference: { joints: 28, findings: [] },
    })).toEqual(['Horse (seen from +x)', 'ours 45 joints / reference 28 joints', 'ours: parallel-chains', 'reference: no findings']);
    expect(captionLines({
      name: 'Robot', view: 'front', ours: { error: 'no joints' }, reference: { joints: 29, findings: [f('root-off-centre')] },
    })).toEqual(['Robot', 'ours failed / reference 29 joints', 'ours: failed: no joints', 'reference: root-off-centre']);
  });
});

describe('sheetsOf', () => {
  it('splits into full sheets and a shorter last one', () => {
    expect(sheetsOf([1, 2, 3, 4, 5], 2)).toEqual([[1, 2], [3, 4], [5]]);
    expect(sheetsOf([], 16)).toEqual([]);
    expect(() => sheetsOf([1], 0)).toThrow();
  });
});
