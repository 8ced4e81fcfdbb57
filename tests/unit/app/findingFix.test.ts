// fixLabel's words for each kind of fix, and steppedBandwidth's level-of-detail steps within the slider.
import { describe, expect, it } from 'vitest';
import type { Skeleton } from '../../../web/src/base/types.ts';
import { DETAIL_STEP, fixLabel, steppedBandwidth } from '../../../web/src/app/findingFix.ts';

const skeleton: Skeleton = {
  joints: new Float32Array(9), parents: new Int32Array([-1, 0, 1]), names: ['hips', 'spine', 'hand_L'], root: 0,
};

describe('fixLabel', () => {
  it('names the joints of an edit, and says what a request does', () => {
    expect(fixLabel({ action: 'set-parent', joint: 2, parent: 0 }, skeleton)).toBe('Hang hand_L from hips');
    expect(fixLabel({ action: 'set-root', joint: 1 }, skeleton)).toBe('Make spine the root');
    expect(fixLabel({ action: 'reconnect' }, skeleton)).toBe('Re-connect the bones');
    expect(fixLabel({ action: 'redetect', detail: 'lower' }, skeleton)).toBe('Find fewer joints');
    expect(fixLabel({ action: 'redetect', detail: 'higher', symmetry: true }, skeleton)).toBe('Find more joints, left/right symmetric');
  });
});

describe('steppedBandwidth', () => {
  it('takes one step: a larger h for less detail, a smaller one for more', () => {
    expect(steppedBandwidth(0.04, 'lower', 0.01, 0.12)).toBeCloseTo(0.04 * DETAIL_STEP, 12);
    expect(steppedBandwidth(0.04, 'higher', 0.01, 0.12)).toBeCloseTo(0.04 / DETAIL_STEP, 12);
  });

  it("stays within the slider, and stays put at the slider's end", () => {
    expect(steppedBandwidth(0.11, 'lower', 0.01, 0.12)).toBe(0.12);
    expect(steppedBandwidth(0.12, 'lower', 0.01, 0.12)).toBe(0.12);
    expect(steppedBandwidth(0.011, 'higher', 0.01, 0.12)).toBe(0.01);
  });
});
