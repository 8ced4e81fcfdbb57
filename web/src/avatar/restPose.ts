/**
 * restPoseTransform: the similarity that puts a rig in the avatar frame every avatar tool expects:
 * metres, Y up, facing +Z (so its left is at +X), standing on y = 0, centred on the hips (on the
 * middle of its footprint for a creature). Files come Z up (OBJ, STL, many FBX), facing -Z,
 * in centimetres or arbitrary units, off the origin; this finds out which.
 *
 *  - Up: the axis along which the skeleton reads as a standing biped (findHumanoidFrame on the
 *    cleaned skeleton, for each of the six axes, arms along x or z; the file's own +Y wins when it
 *    works). A creature keeps the file's up unless the caller names one.
 *  - Facing: where the feet point (the last bone of each leg, ankle to toe tip, averaged over both
 *    feet so their splay cancels), snapped to a quarter turn; without toes, where the mesh's soles
 *    reach past the ankles (the toes against the heels); with neither, the file's facing stays.
 *  - Scale: a humanoid is made `height` tall (default 1.7 m); a creature keeps its size unless a
 *    height is given.
 */
import { Box3, Matrix4, Vector3 } from 'three';
import { position, treePath, weightedFlags } from '../base/skeletonTopology.ts';
import type { RigResult, Skeleton } from '../base/types.ts';
import { findHumanoidFrame, type HumanoidFrame } from './detectHumanoid.ts';
import { fittedBodyBones } from './fitJoints.ts';
import { planCleanup } from './rigCleanup.ts';

export type UpAxis = '+x' | '-x' | '+y' | '-y' | '+z' | '-z';

export interface RestPoseOptions {
  /** Height to scale to, metres; default 1.7 for a humanoid, the model's own size otherwise. */
  height?: number;
  /** The model's up axis when known; default: found from the skeleton (humanoids) or +y. */
  up?: UpAxis;
}

export interface RestPoseFix {
  /** Source world -> avatar frame. */
  transform: Matrix4;
  /** Whether the skeleton reads as a humanoid in the avatar frame. */
  humanoid: boolean;
  /** Whether it does so only once its twin trunk joints are merged (rigCleanup's twinTrunk). */
  twinTrunk: boolean;
  /** What was changed, for the user ("turned Z up to Y up", "scaled x0.01 to 1.70 m"). */
  notes: string[];
}

/** Rotation taking `axis` to +Y (a proper rotation, so handedness is kept). */
export function upRotation(axis: UpAxis): Matrix4 {
  const m = new Matrix4();
  switch (axis) {
    case '+y': return m;
    case '-y': return m.makeRotationX(Math.PI);
    case '+z': return m.makeRotationX(-Math.PI / 2);
    case '-z': return m.makeRotationX(Math.PI / 2);
    case '+x': return m.makeRotationZ(Math.PI / 2);
    case '-x': return m.makeRotationZ(-Math.PI / 2);
  }
}

const AXES: UpAxis[] = ['+y', '+z', '-z', '-y', '+x', '-x'];

function rotated(s: Skeleton, m: Matrix4): Skeleton {
  const joints = new Float32Array(s.joints.length);
  const v = new Vector3();
  for (let j = 0; j < joints.length / 3; j++) joints.set(v.fromArray(s.joints, 3 * j).applyMatrix4(m).toArray(), 3 * j);
  return { ...s, joints };
}

/** The frame found with `up` applied to the cleaned skeleton, and how upright its trunk stands (1: straight up).
 * The cleanup merges twin trunk joints only when the skeleton does not read as a biped without. */
function frameWithUp(s: Skeleton, weighted: Uint8Array, up: Matrix4): { frame: HumanoidFrame; upright: number; cleaned: Skeleton; twinTrunk: boolean } | null {
  const turned = rotated(s, up);
  for (const twinTrunk of [false, true]) {
    const cleaned = planCleanup(turned, weighted, { twinTrunk }).skeleton;
    const frame = findHumanoidFrame(cleaned);
    if (!frame) continue;
    const [h, t] = [position(cleaned, frame.hips), position(cleaned, frame.head)];
    const d = [t[0] - h[0], t[1] - h[1], t[2] - h[2]];
    return { frame, upright: d[1]! / Math.hypot(...d), cleaned, twinTrunk };
  }
  return null;
}

/**
 * The quarter turn about +Y that makes a standing skeleton face +Z, from its feet: the last bone
 * of each leg (ankle to toe tip) where it lies nearer flat than upright, horizontal part, averaged
 * over both feet so their splay cancels. quarters: how many quarter turns it faced away (0: +z,
 * 1: +x, 2: -z, 3: -x); 0 without toes, or when the two feet disagree.
 */
export function facingTurn(s: Skeleton, frame: HumanoidFrame, mesh?: Float32Array): { quarters: number; rotation: Matrix4 } {
  const forward = new Vector3();
  let feet = 0;
  for (const foot of frame.feet) {
    const leg = treePath(s.parents, frame.hips, foot);
    if (leg.length < 2) continue;
    const [a, b] = [position(s, leg[leg.length - 2]!), position(s, leg[leg.length - 1]!)];
    const d = new Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    // A toe bone lies nearer flat than upright; a predicted leg's last bone often points down.
    if (Math.hypot(d.x, d.z) > Math.abs(d.y)) {
      forward.add(new Vector3(d.x, 0, d.z).normalize());
      feet++;
    }
  }
  // Both feet must agree (within about 90 degrees): tips pointing at each other say nothing.
  if (feet === 0 || forward.length() < 0.7 * feet) {
    const sole = mesh ? soleForward(mesh, s, frame) : null;
    if (!sole) return { quarters: 0, rotation: new Matrix4() };
    forward.copy(sole);
  }
  const quarters = (((Math.round(Math.atan2(forward.x, forward.z) / (Math.PI / 2))) % 4) + 4) % 4;
  return { quarters, rotation: new Matrix4().makeRotationY(-quarters * (Math.PI / 2)) };
}

/** The soles: the mesh's points within this share of its height above its lowest point. */
const SOLE_SLAB = 0.04;
/** A sole point belongs to the nearer foot joint within this share of the height (horizontally). */
const SOLE_REACH = 0.15;

/**
 * Where the feet point by the mesh, for a skeleton whose legs end at the ankles: each foot's sole
 * points (mesh: #V x 3, already in the skeleton's frame) reach further forward of its ankle than
 * behind it (the toes against the heel). The horizontal direction of their mean offset from the
 * ankle, summed over both feet; null when a foot has no sole or the two disagree by 90 degrees or
 * more.
 */
function soleForward(mesh: Float32Array, s: Skeleton, frame: HumanoidFrame): Vector3 | null {
  let lo = Infinity, hi = -Infinity;
  for (let i = 1; i < mesh.length; i += 3) {
    lo = Math.min(lo, mesh[i]!);
    hi = Math.max(hi, mesh[i]!);
  }
  const height = hi - lo, slab = lo + SOLE_SLAB * height, reach = SOLE_REACH * height;
  const ankles = frame.feet.map((f) => position(s, f));
  const sums = ankles.map(() => ({ x: 0, z: 0, n: 0 }));
  for (let i = 0; i < mesh.length; i += 3) {
    if (mesh[i + 1]! > slab) continue;
    const d = ankles.map((a) => Math.hypot(mesh[i]! - a[0], mesh[i + 2]! - a[2]));
    const k = d[0]! <= d[1]! ? 0 : 1;
    if (d[k]! > reach) continue;
    sums[k]!.x += mesh[i]! - ankles[k]![0];
    sums[k]!.z += mesh[i + 2]! - ankles[k]![2];
    sums[k]!.n++;
  }
  const dirs = sums.map((t) => (t.n > 0 && Math.hypot(t.x, t.z) > 0 ? new Vector3(t.x, 0, t.z).normalize() : null));
  if (!dirs[0] || !dirs[1] || dirs[0].dot(dirs[1]) <= 0) return null;
  return dirs[0].add(dirs[1]);
}

export function restPoseTransform(rig: RigResult, options: RestPoseOptions = {}): RestPoseFix {
  const notes: string[] = [];
  // Candidates: each up axis, with the arms along x or along z (the feet settle the facing below).
  const ups = options.up ? [options.up] : AXES;
  const quarterTurn = new Matrix4().makeRotationY(Math.PI / 2);
  // A fitted body (fitHumanoid.ts) is read whole: its cleanup would drop an unweighted toe and
  // the ends, and with them the ground a short-legged body's feet stand on.
  const weighted = fittedBodyBones(rig.skeleton.names) ? new Uint8Array(rig.skeleton.parents.length).fill(1) : weightedFlags(rig.influences, rig.skeleton.parents.length);
  let found: ReturnType<typeof frameWithUp> = null;
  let up: UpAxis = options.up ?? '+y';
  let upRot = upRotation(up);
  let turned = 0;
  for (const axis of ups) {
    for (const [quarters, turn] of [[0, new Matrix4()], [1, quarterTurn]] as const) {
      const m = turn.clone().multiply(upRotation(axis));
      const tried = frameWithUp(rig.skeleton, weighted, m);
      if (tried && (!found || tried.upright > found.upright + 1e-6)) [found, up, upRot, turned] = [tried, axis, m, quarters];
    }
    if (found && axis === '+y' && !options.up) break; // the file's own up wins when it works
  }
  if (found && up !== '+y') notes.push(`the model stood ${up} up; turned it Y up`);

  // Facing: where the feet point.
  let yaw = new Matrix4();
  if (found) {
    const positions = rig.mesh.positions, mesh = new Float32Array(positions.length), p = new Vector3();
    for (let i = 0; i < positions.length; i += 3) mesh.set(p.fromArray(positions, i).applyMatrix4(upRot).toArray(), i);
    const turn = facingTurn(found.cleaned, found.frame, mesh);
    yaw = turn.rotation;
    // The search's own quarter turn (arms along z) counts towards where the file faced.
    const faced = (turn.quarters - turned + 4) % 4;
    if (faced !== 0) notes.push(`the model faced ${['+z', '+x', '-z', '-x'][faced]}; turned it to face +z`);
  }

  // Scale and placement from the mesh in the rotated frame.
  const rotation = yaw.clone().multiply(upRot);
  const box = new Box3();
  const v = new Vector3();
  const positions = rig.mesh.positions;
  for (let i = 0; i < positions.length / 3; i++) box.expandByPoint(v.fromArray(positions, 3 * i).applyMatrix4(rotation));
  const meshHeight = box.max.y - box.min.y;
  const target = options.height ?? (found ? 1.7 : undefined);
  const scale = target !== undefined && meshHeight > 0 ? target / meshHeight : 1;
  if (Math.abs(scale - 1) > 1e-3) notes.push(`scaled x${scale.toPrecision(3)} to ${(meshHeight * scale).toFixed(2)} m tall`);
  const centre = new Vector3();
  if (found) {
    // The cleaned skeleton is already turned up; only the yaw is still to come.
    centre.fromArray(position(found.cleaned, found.frame.hips)).applyMatrix4(yaw);
  } else {
    box.getCenter(centre);
  }
  const transform = new Matrix4()
    .makeTranslation(-centre.x * scale, -box.min.y * scale, -centre.z * scale)
    .multiply(new Matrix4().makeScale(scale, scale, scale))
    .multiply(rotation);
  return { transform, humanoid: found !== null, twinTrunk: found?.twinTrunk ?? false, notes };
}
