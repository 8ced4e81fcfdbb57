/**
 * A RignetCore that times itself: every call of a core function (repairMesh, simplify,
 * volumetricGeodesic, ...) adds its wall time to a per-function total, whichever stage's view of the
 * core (forStage) made it, under the current label (the stage running). The pipeline runs unchanged on it, so the benchmark sees the real calls
 * with the real arguments: the steps inside each stage without copying the stage's code.
 */
import type { RignetCore } from '../core/rignetCore';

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
  const wrap = (target: RignetCore): RignetCore => new Proxy(target, {
    get(t, prop, receiver) {
      const value = Reflect.get(t, prop, receiver);
      if (typeof value !== 'function' || typeof prop !== 'string' || prop === 'constructor') return value;
      if (prop === 'forStage') return (stage: Parameters<RignetCore['forStage']>[0]) => wrap(t.forStage(stage));
      return (...args: unknown[]) => {
        const t0 = performance.now();
        try {
          return (value as (...a: unknown[]) => unknown).apply(t, args);
        } finally {
          const key = `${timings.label}.${prop}`;
          const entry = totals.get(key) ?? { ms: 0, calls: 0 };
          entry.ms += performance.now() - t0;
          entry.calls++;
          totals.set(key, entry);
        }
      };
    },
  });
  return { core: wrap(core), timings };
}
