// withStageTotals: a request that finds and connects joints several times (chooseSkeleton's
// coarser clusterings) reports the seconds of every call that returned, not only the last one's.
import { describe, expect, it } from 'vitest';
import type { RigSession } from '../../../web/src/rig/rig';
import { withStageTotals } from '../../../web/src/worker/stageTotals';

/** A stand-in session whose calls take the seconds given, as RigSession records them (the last call's). */
function fakeSession(jointSeconds: number[], connectSeconds: number[]) {
  const session = {
    seconds: { preprocess: 0.5, joints: 0, connectivity: 0, skinning: 0 },
    bandwidth: 0.05,
    async joints() {
      const s = jointSeconds.shift();
      if (s === undefined) throw new Error('no joints at this bandwidth');
      session.seconds.joints = s;
      return new Float32Array(3);
    },
    async connect() {
      session.seconds.connectivity = connectSeconds.shift()!;
      return 'skeleton';
    },
  };
  return session;
}

describe('withStageTotals', () => {
  it('sums the joints and connectivity seconds of every call, and leaves the other stages and properties alone', async () => {
    const session = fakeSession([0.1, 0.2, 0.3, 0.05], [1, 2, 3]);
    const result = await withStageTotals(session as unknown as RigSession, async (s) => {
      for (let i = 0; i < 3; i++) await s.connect(await s.joints());
      await s.joints();  // the default's clustering again
      return s.bandwidth;
    });
    expect(result).toBe(0.05);
    expect(session.seconds.joints).toBeCloseTo(0.65, 12);
    expect(session.seconds.connectivity).toBe(6);
    expect(session.seconds.preprocess).toBe(0.5);
  });

  it('a call that threw adds nothing, and the error goes on', async () => {
    const session = fakeSession([0.1], [1]);
    await expect(withStageTotals(session as unknown as RigSession, async (s) => {
      await s.connect(await s.joints());
      await s.joints();
    })).rejects.toThrow('no joints at this bandwidth');
    expect(session.seconds.joints).toBe(0.1);
    expect(session.seconds.connectivity).toBe(1);
  });
});
