/**
 * chooseSkeleton may find and connect joints several times on one request (coarser clusterings,
 * then the default's again), and a RigSession's seconds keep only the last call's. Run on this
 * view of the session, each joints() and connect() that returns adds its seconds, so the request
 * reports the time all of them took.
 */
import type { RigSession } from '../rig/rig';

/** The stages chooseSkeleton runs again, by the session method that runs each. */
const REPEATED = { joints: 'joints', connect: 'connectivity' } as const;

export async function withStageTotals<T>(session: RigSession, run: (s: RigSession) => Promise<T>): Promise<T> {
  const total = { joints: 0, connectivity: 0 };
  const summing = new Proxy(session, {
    get(target, prop) {
      const value: unknown = Reflect.get(target, prop, target);
      if (typeof value !== 'function') return value;
      const stage = REPEATED[prop as keyof typeof REPEATED];
      if (!stage) return value.bind(target);
      return async (...args: unknown[]) => {
        const result: unknown = await value.apply(target, args);
        total[stage] += target.seconds[stage];
        return result;
      };
    },
  });
  try {
    return await run(summing);
  } finally {
    session.seconds.joints = total.joints;
    session.seconds.connectivity = total.connectivity;
  }
}
