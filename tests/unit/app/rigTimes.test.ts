// The times a finished request shows: the stages it ran, the wait for the networks only when there
// was one, and the page's clock for the total.
import { describe, expect, it } from 'vitest';
import { formatSeconds, secondsBetween, stageTimes } from '../../../web/src/app/rigTimes.ts';

const SECONDS = { preprocess: 0.3, joints: 0.2, connectivity: 0.15, skinning: 0.6 };

describe('stageTimes', () => {
  it('gives the stages the request ran, and no load line when it did not wait for the networks', () => {
    expect(stageTimes(SECONDS, ['preprocess', 'joints', 'connectivity', 'skinning'])).toEqual(SECONDS);
    expect(stageTimes(SECONDS, ['skinning'])).toEqual({ skinning: 0.6 });
  });

  it('adds the wait for the networks as its own line when there was one', () => {
    expect(stageTimes({ ...SECONDS, load: 2.4 }, ['skinning'])).toEqual({ skinning: 0.6, load: 2.4 });
    expect(stageTimes({ ...SECONDS, load: 0 }, ['skinning'])).toEqual({ skinning: 0.6, load: 0 });
  });
});

describe('secondsBetween and formatSeconds', () => {
  it('times from the click to the rig shown on the page clock, never below zero', () => {
    expect(secondsBetween(1000, 4250)).toBe(3.25);
    expect(secondsBetween(5000, 4999)).toBe(0);
  });

  it('one decimal under 10 s, whole seconds above', () => {
    expect([formatSeconds(0.04), formatSeconds(3.25), formatSeconds(9.94), formatSeconds(12.6)]).toEqual(['0.0 s', '3.3 s', '9.9 s', '13 s']);
  });
});
