// onnxruntime's threads in the worker: one unless cross-origin isolated, and a core left to the page.
import { describe, expect, it } from 'vitest';
import { MAX_ORT_THREADS, ortThreads } from '../../../web/src/nets/ortThreads';

describe('ortThreads', () => {
  it('is 1 without cross-origin isolation, whatever the cores', () => {
    expect(ortThreads(false, 16)).toBe(1);
  });

  it('leaves one core to the page, up to the maximum', () => {
    expect([1, 2, 3, 4, 8, 64].map((cores) => ortThreads(true, cores))).toEqual([1, 1, 2, 3, MAX_ORT_THREADS, MAX_ORT_THREADS]);
  });

  it('takes an unknown core count (0 or undefined) as one', () => {
    expect(ortThreads(true, undefined)).toBe(1);
    expect(ortThreads(true, 0)).toBe(1);
  });
});
