/**
 * A RignetCore that times itself: every call of a core function (repairMesh, simplify,
 * volumetricGeodesic, ...) adds its wall time to a per-function total, whichever stage's view of the
 * core (forStage) made it, under the current label (the stage running). The pipeline runs unchanged on it, so the benchmark sees the real calls
 * with the real arguments: the steps inside each stage without copying the stage's code.
 */
import type { RignetCore } from '../core/rignetCore';
import { coreCallProxy } from './coreCallProxy';

export interface CoreTimings {
  /** "label.function" -> total milliseconds and number of calls since the last reset. */
  totals: Map<string, { ms: number; calls: number }>;
  /** Prefix of the keys of the calls made from now on (the pipeline stage running). */
  label: string;
  reset(): void;
}

export function timedCore(core: RignetCore): { core: RignetCore; timings: CoreTimings } {
  const totals = new Map<string, { ms: number; calls: number }>();
  const timings: CoreTimings = { totals, label: 'core', reset: () => totals.clear() };
  const timed = coreCallProxy(core, (name, call) => {
    const t0 = performance.now();
    try {
      return call();
    } finally {
      const key = `${timings.label}.${name}`;
      const entry = totals.get(key) ?? { ms: 0, calls: 0 };
      entry.ms += performance.now() - t0;
      entry.calls++;
      totals.set(key, entry);
    }
  });
  return { core: timed, timings };
}
