/**
 * retargetClip: a SourceMotion -> an AnimationClip for a target rig, matched by humanoid labels.
 *
 * Per frame, each labelled source bone's rotation relative to its rest (in world space,
 * D = Q(t) Q_rest^-1) is carried into the target's frame (A D A^-1, where A turns the source's
 * body frame, from its labelled hips, legs and head, onto the target's) and applied on top of the
 * target bone's rest, after turning a limb bone onto the source bone's rest direction (R_off): so
 * an A-pose target follows a T-pose clip with its arms where the clip has them. (The trunk keeps
 * its own rest: spine joints sit where each rigger put them, people stand alike.)
 * Bones without a source follow their parent. World rotations become local ones down the
 * target's tree. The hips also move: the source's hips displacement, turned by A and scaled by
 * the ratio of leg lengths; then the whole clip is lifted so the target's toes reach the floor.
 *
 * The target is a rig as buildSkinnedObject builds it (bones at the joints, identity rest
 * rotations); tracks are "<bone>.quaternion" and "<hips>.position" under the given bone names.
 */
import {
  AnimationClip, AnimationMixer, LoopOnce, Matrix4, Quaternion, QuaternionKeyframeTrack, Vector3, VectorKeyframeTrack,
} from 'three';
import { RigError } from '../base/rigError.ts';
import { childLists } from '../base/skeletonTopology.ts';
import type { Skeleton } from '../base/types.ts';
import { jointsByBone, type HumanBoneName, type JointLabels } from './humanoidLabels.ts';
import type { SourceMotion } from './sourceMotion.ts';

export interface RetargetTarget {
  skeleton: Skeleton;
  labels: JointLabels;
  /** The bone name of each joint (the rigged object's). */
  boneNames: string[];
}

export interface RetargetOptions {
  /** Keyframes per second (default 30). */
  fps?: number;
  name?: string;
  /** Keep the hips over their rest spot (no travel along the floor); default false. */
  inPlace?: boolean;
}

const TRUNK = new Set<HumanBoneName>(['hips', 'spine', 'chest', 'upperChest', 'neck', 'head']);

/** Which labelled bones a bone points at, nearest first (its direction in the rest pose). */
const TOWARDS: Partial<Record<string, string[]>> = {
  hips: ['spine', 'chest', 'upperChest', 'neck', 'head'],
  spine: ['chest', 'upperChest', 'neck', 'head'],
  chest: ['upperChest', 'neck', 'head'],
  upperChest: ['neck', 'head'],
  neck: ['head'],
  Shoulder: ['UpperArm'], UpperArm: ['LowerArm'], LowerArm: ['Hand'], Hand: ['MiddleProximal', 'IndexProximal', 'RingProximal'],
  UpperLeg: ['LowerLeg'], LowerLeg: ['Foot'], Foot: ['Toes'],
  ThumbMetacarpal: ['ThumbProximal'], ThumbProximal: ['ThumbDistal'],
};

function towards(bone: HumanBoneName): HumanBoneName[] {
  if (TOWARDS[bone]) return TOWARDS[bone] as HumanBoneName[];
  const side = bone.startsWith('left') ? 'left' : bone.startsWith('right') ? 'right' : '';
  const part = bone.slice(side.length);
  const finger = /^(Index|Middle|Ring|Little)(Proximal|Intermediate)$/.exec(part);
  if (finger) return [`${side}${finger[1]}${finger[2] === 'Proximal' ? 'Intermediate' : 'Distal'}` as HumanBoneName];
  return ((TOWARDS[part] ?? []) as string[]).map((p) => `${side}${p}` as HumanBoneName);
}

/** Rest direction of labelled joint j: to the next labelled bone along, else to its first child. */
function restDirection(s: Skeleton, labels: JointLabels, j: number, children: number[][]): Vector3 | null {
  const by = jointsByBone(labels);
  const at = new Vector3().fromArray(s.joints, 3 * j);
  const scale = 1e-6 * Math.max(1e-9, ...Array.from(s.joints, Math.abs));
  for (const next of towards(labels[j]!)) {
    const k = by[next];
    if (k === undefined) continue;
    const d = new Vector3().fromArray(s.joints, 3 * k).sub(at);
    if (d.length() > scale) return d.normalize();
  }
  for (const c of children[j]!) {
    const d = new Vector3().fromArray(s.joints, 3 * c).sub(at);
    if (d.length() > scale) return d.normalize();
  }
  return null;
}

/** The rotation taking the body frame of `s` (left = +x, up, forward = left x up) to world axes. */
function bodyFrame(s: Skeleton, labels: JointLabels, what: string): Matrix4 {
  const by = jointsByBone(labels);
  const p = (b: HumanBoneName) => (by[b] === undefined ? null : new Vector3().fromArray(s.joints, 3 * by[b]!));
  const [hips, head, left, right] = [p('hips'), p('head'), p('leftUpperLeg'), p('rightUpperLeg')];
  if (!hips || !head || !left || !right) throw new RigError('export', 'RETARGET_LABELS', `The ${what} needs labelled hips, head and upper legs to retarget.`);
  // Up is the world axis nearest hips -> head: riggers place heads in front of or behind the hips,
  // and a tilted frame would turn travel along the floor into height.
  const rough = head.sub(hips);
  const axis = [0, 1, 2].reduce((best, c) => (Math.abs(rough.getComponent(c)) > Math.abs(rough.getComponent(best)) ? c : best), 0);
  const up = new Vector3().setComponent(axis, Math.sign(rough.getComponent(axis)) || 1);
  const side = left.sub(right);
  side.addScaledVector(up, -side.dot(up)).normalize();
  const forward = new Vector3().crossVectors(side, up);
  return new Matrix4().makeBasis(side, up, forward);
}

/** Thigh plus shin length (bone lengths: the same in every pose), left leg or else right. */
function legLength(s: Skeleton, labels: JointLabels): number {
  const by = jointsByBone(labels);
  for (const side of ['left', 'right'] as const) {
    const chain = [by[`${side}UpperLeg`], by[`${side}LowerLeg`], by[`${side}Foot`]];
    if (chain.some((j) => j === undefined)) continue;
    const at = (j: number) => new Vector3().fromArray(s.joints, 3 * j);
    const length = at(chain[0]!).distanceTo(at(chain[1]!)) + at(chain[1]!).distanceTo(at(chain[2]!));
    if (length > 0) return length;
  }
  return 0;
}

export function retargetClip(source: SourceMotion, target: RetargetTarget, options: RetargetOptions = {}): AnimationClip {
  const fps = options.fps ?? 30;
  const ts = target.skeleton;
  const sourceBy = jointsByBone(source.labels);
  const targetBy = jointsByBone(target.labels);
  const hipsS = sourceBy.hips;
  const hipsT = targetBy.hips;
  if (hipsS === undefined || hipsT === undefined) throw new RigError('export', 'RETARGET_LABELS', 'Retargeting needs the hips labelled on both rigs.');

  // A: source body frame -> target body frame.
  const frameS = bodyFrame(source.skeleton, source.labels, 'clip');
  const frameT = bodyFrame(ts, target.labels, 'character');
  const A = new Matrix4().multiplyMatrices(frameT, frameS.clone().invert());
  const a = new Quaternion().setFromRotationMatrix(A);
  const aInverse = a.clone().invert();
  const legS = legLength(source.skeleton, source.labels);
  const legT = legLength(ts, target.labels);
  const scale = legS > 0 && legT > 0 ? legT / legS : 1;

  // Per target joint with a source: the source joint and the rest alignment R_off.
  const childrenS = childLists(source.skeleton.parents);
  const childrenT = childLists(ts.parents);
  const mapped = new Map<number, { from: number; offset: Quaternion }>();
  target.labels.forEach((bone, j) => {
    const from = bone ? sourceBy[bone] : undefined;
    if (from === undefined) return;
    // Limbs turn onto the source's rest directions; the trunk keeps its own (where riggers put
    // spine joints varies more than how people stand).
    const dT = TRUNK.has(bone!) ? null : restDirection(ts, target.labels, j, childrenT);
    const dS = TRUNK.has(bone!) ? null : restDirection(source.skeleton, source.labels, from, childrenS);
    const offset = dT && dS ? new Quaternion().setFromUnitVectors(dT, dS.applyQuaternion(a)) : new Quaternion();
    mapped.set(j, { from, offset });
  });

  const order: number[] = [ts.root];
  for (let i = 0; i < order.length; i++) order.push(...childrenT[order[i]!]!);
  const restInverse = source.restRotations.map((q) => q.clone().invert());
  const hipsRestT = new Vector3().fromArray(ts.joints, 3 * hipsT);
  const hipsParentT = ts.parents[hipsT]! >= 0 ? new Vector3().fromArray(ts.joints, 3 * ts.parents[hipsT]!) : new Vector3();

  const mixer = new AnimationMixer(source.root);
  const action = mixer.clipAction(source.clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const duration = source.clip.duration;
  const frames = Math.max(2, Math.round(duration * fps) + 1);
  const times = new Float32Array(frames);
  const rotations = Array.from(ts.parents, () => new Float32Array(4 * frames));
  const hipsPositions = new Float32Array(3 * frames);
  const world = Array.from(ts.parents, () => new Quaternion());
  let lowest = Infinity; // the lowest any target joint gets over the clip
  const start = new Vector3();
  const upT = new Vector3().setFromMatrixColumn(frameT, 1);
  const rest = Array.from({ length: ts.parents.length }, (_, j) => new Vector3().fromArray(ts.joints, 3 * j));
  const placed = rest.map((r) => r.clone());
  const q = new Quaternion();
  const p = new Vector3();
  try {
    for (let f = 0; f < frames; f++) {
      const t = Math.min(duration, f / fps);
      times[f] = t;
      mixer.setTime(t);
      source.root.updateMatrixWorld(true);
      for (const j of order) {
        const parent = ts.parents[j]!;
        const m = mapped.get(j);
        if (m) {
          // world = A (Q(t) Q_rest^-1) A^-1 R_off, on the identity rest of our bones.
          source.bones[m.from]!.getWorldQuaternion(q).multiply(restInverse[m.from]!);
          world[j]!.copy(a).multiply(q).multiply(aInverse).multiply(m.offset);
        } else world[j]!.copy(parent >= 0 ? world[parent]! : new Quaternion());
        const local = parent >= 0 ? world[parent]!.clone().invert().multiply(world[j]!) : world[j]!.clone();
        // Keep consecutive keys in one hemisphere so interpolation takes the short way.
        if (f > 0) {
          const r = rotations[j]!;
          if (r[4 * (f - 1)]! * local.x + r[4 * (f - 1) + 1]! * local.y + r[4 * (f - 1) + 2]! * local.z + r[4 * (f - 1) + 3]! * local.w < 0) local.set(-local.x, -local.y, -local.z, -local.w);
        }
        rotations[j]!.set([local.x, local.y, local.z, local.w], 4 * f);
      }
      // Hips: the source's displacement since the first frame, turned by A, scaled by the legs.
      source.bones[hipsS]!.getWorldPosition(p).applyQuaternion(a);
      if (f === 0) start.copy(p);
      p.sub(start).multiplyScalar(scale);
      if (options.inPlace) p.projectOnVector(upT);
      p.add(hipsRestT);
      hipsPositions.set([p.x, p.y, p.z], 3 * f);
      // Where the target's joints are in this frame (forward kinematics from the hips), to find
      // how low its toes get: the clip's floor is where they get lowest.
      placed[hipsT]!.copy(p);
      for (const j of order) {
        const parent = ts.parents[j]!;
        if (j === hipsT || parent < 0) continue;
        placed[j]!.fromArray(ts.joints, 3 * j).sub(rest[parent]!).applyQuaternion(world[parent]!).add(placed[parent]!);
      }
      for (const at of placed) lowest = Math.min(lowest, at.dot(upT));
    }
  } finally {
    action.stop();
    mixer.uncacheRoot(source.root);
  }

  // Lift (or lower) the whole clip so that the lowest the target's joints get is their rest
  // lowest (toe tips on the floor): rigs differ in where hips and ankles sit, clips in where
  // their origin is, but feet meet the floor in both.
  const floor = Math.min(...rest.map((r) => r.dot(upT)));
  const lift = upT.clone().multiplyScalar(floor - lowest);
  for (let f = 0; f < frames; f++) {
    p.fromArray(hipsPositions, 3 * f).add(lift).sub(hipsParentT);
    hipsPositions.set([p.x, p.y, p.z], 3 * f);
  }

  const tracks: (QuaternionKeyframeTrack | VectorKeyframeTrack)[] = [];
  for (let j = 0; j < ts.parents.length; j++) {
    const r = rotations[j]!;
    let moves = false;
    for (let f = 0; f < frames && !moves; f++) moves = Math.abs(Math.abs(r[4 * f + 3]!) - 1) > 1e-7;
    if (moves) tracks.push(new QuaternionKeyframeTrack(`${target.boneNames[j]}.quaternion`, times, r));
  }
  tracks.push(new VectorKeyframeTrack(`${target.boneNames[hipsT]}.position`, times, hipsPositions));
  return new AnimationClip(options.name ?? source.clip.name ?? source.name, duration, tracks);
}
