/**
 * Forward kinematics of a posed skeleton: from per-joint local rotations (each about the joint's
 * own rest position) to one rest-to-posed affine transform per joint, composed down the hierarchy.
 * These are exactly the skinning transforms of linear blend skinning (linearBlendSkinning.ts).
 *
 * Transforms are #J x 12 flat, each a row-major 3 x 4 [R | t] acting as x' = R x + t.
 */
/** One pose: a local rotation per joint, about the joint's rest position. */
export interface JointRotations {
  /** #J x 3 unit rotation axes. */
  axes: Float64Array;
  /** #J angles in degrees. */
  anglesDegrees: Float64Array;
}

/**
 * joints: #J x 3 rest positions; parents: #J, -1 for a root; rotations: one axis-angle per joint.
 * Returns #J x 12: T_j = T_parent(j) * L_j with L_j the rotation about the rest joint j
 * (x -> R_j (x - p_j) + p_j), so a joint's rotation also carries its whole subtree.
 */
export function poseTransforms(
  joints: Float32Array,
  parents: Int32Array,
  rotations: JointRotations,
): Float64Array {
  const jointCount = parents.length;
  if (joints.length !== 3 * jointCount) {
    throw new Error(`forwardKinematics: ${joints.length} joint floats for ${jointCount} parents`);
  }
  if (rotations.axes.length !== 3 * jointCount || rotations.anglesDegrees.length !== jointCount) {
    throw new Error(`forwardKinematics: rotations do not cover the ${jointCount} joints`);
  }
  const transforms = new Float64Array(12 * jointCount);
  const local = new Float64Array(12);
  for (const j of parentsFirstOrder(parents)) {
    rotationAboutPoint(
      rotations.axes.subarray(3 * j, 3 * j + 3),
      (rotations.anglesDegrees[j] * Math.PI) / 180,
      joints[3 * j],
      joints[3 * j + 1],
      joints[3 * j + 2],
      local,
    );
    const p = parents[j];
    if (p < 0) transforms.set(local, 12 * j);
    else composeAffine(transforms, 12 * p, local, 0, transforms, 12 * j);
  }
  return transforms;
}

/**
 * Joint indices ordered so every parent comes before its children (breadth first from the roots).
 * Throws on a parent out of range or a cycle, which would otherwise loop or leave joints unposed.
 */
export function parentsFirstOrder(parents: Int32Array): Int32Array {
  const n = parents.length;
  const childCount = new Int32Array(n + 1);
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    if (p >= n || p < -1) throw new Error(`forwardKinematics: joint ${j} has parent ${p} out of range`);
    if (p >= 0) childCount[p + 1]++;
  }
  // Children of joint p are children[start[p] .. start[p + 1]) (a CSR list).
  const start = new Int32Array(n + 1);
  for (let j = 0; j < n; j++) start[j + 1] = start[j] + childCount[j + 1];
  const fill = start.slice(0, n);
  const children = new Int32Array(start[n]);
  for (let j = 0; j < n; j++) if (parents[j] >= 0) children[fill[parents[j]]++] = j;

  const order = new Int32Array(n);
  let head = 0;
  let tail = 0;
  for (let j = 0; j < n; j++) if (parents[j] < 0) order[tail++] = j;
  while (head < tail) {
    const j = order[head++];
    for (let c = start[j]; c < start[j + 1]; c++) order[tail++] = children[c];
  }
  if (tail !== n) throw new Error(`forwardKinematics: ${n - tail} joints lie on a parent cycle`);
  return order;
}

/** Writes into out[0..12) the 3 x 4 rotation by angle (radians) about the unit axis through (px, py, pz). */
function rotationAboutPoint(
  axis: Float64Array,
  angle: number,
  px: number,
  py: number,
  pz: number,
  out: Float64Array,
): void {
  // Rodrigues' formula: R = cos I + sin [a]x + (1 - cos) a a^T.
  const [x, y, z] = axis;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const k = 1 - c;
  const r00 = c + k * x * x;
  const r01 = k * x * y - s * z;
  const r02 = k * x * z + s * y;
  const r10 = k * y * x + s * z;
  const r11 = c + k * y * y;
  const r12 = k * y * z - s * x;
  const r20 = k * z * x - s * y;
  const r21 = k * z * y + s * x;
  const r22 = c + k * z * z;
  // t = p - R p, so the point p stays fixed.
  out[0] = r00; out[1] = r01; out[2] = r02; out[3] = px - (r00 * px + r01 * py + r02 * pz);
  out[4] = r10; out[5] = r11; out[6] = r12; out[7] = py - (r10 * px + r11 * py + r12 * pz);
  out[8] = r20; out[9] = r21; out[10] = r22; out[11] = pz - (r20 * px + r21 * py + r22 * pz);
}

/** out = a * b for 3 x 4 affine transforms (apply b first), each at its offset; out may not alias b. */
function composeAffine(
  a: Float64Array,
  ao: number,
  b: Float64Array,
  bo: number,
  out: Float64Array,
  oo: number,
): void {
  for (let row = 0; row < 3; row++) {
    const a0 = a[ao + 4 * row];
    const a1 = a[ao + 4 * row + 1];
    const a2 = a[ao + 4 * row + 2];
    for (let col = 0; col < 4; col++) {
      const translation = col === 3 ? a[ao + 4 * row + 3] : 0;
      out[oo + 4 * row + col] =
        a0 * b[bo + col] + a1 * b[bo + 4 + col] + a2 * b[bo + 8 + col] + translation;
    }
  }
}
