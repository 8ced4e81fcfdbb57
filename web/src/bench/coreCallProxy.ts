/**
 * A RignetCore whose every function call (repairMesh, simplify, volumetricGeodesic, ...) runs
 * through `around`, whichever stage's view of the core (forStage) made it: the pipeline runs
 * unchanged on it, so a benchmark sees the real calls with the real arguments.
 */
import type { RignetCore } from '../core/rignetCore';

/** around(name, call): must call `call` once and return what it returns. */
export function coreCallProxy(core: RignetCore, around: (name: string, call: () => unknown) => unknown): RignetCore {
  const wrap = (target: RignetCore): RignetCore => new Proxy(target, {
    get(t, prop, receiver) {
      const value = Reflect.get(t, prop, receiver);
      if (typeof value !== 'function' || typeof prop !== 'string' || prop === 'constructor') return value;
      if (prop === 'forStage') return (stage: Parameters<RignetCore['forStage']>[0]) => wrap(t.forStage(stage));
      return (...args: unknown[]) => around(prop, () => (value as (...a: unknown[]) => unknown).apply(t, args));
    },
  });
  return wrap(core);
}
