/**
 * Is the mesh the way up RigNet expects (Y up, facing +Z, left/right symmetric about x)? Two cues
 * from the core, on the network-resolution mesh:
 * - mirror symmetry (rn_mirror_symmetry_errors): a mesh more symmetric about y or z than about x
 *   is lying on its side or facing sideways;
 * - ground contact (rn_ground_contact): with x the symmetry plane, which of +y, -y, +z, -z is up.
 *   An upright character stands on flat, wide soles at its lowest point, is tallest along its up
 *   direction, and so on; a linear score of those measures per candidate (weights fitted on the
 *   data set's train.txt by scripts/orientation-check.ts --fit) ranks the four. When another
 *   candidate beats +y by UPRIGHT_MARGIN the mesh is upside down (-y) or lying on its back or
 *   front (+z or -z).
 * One case is acted on: a mesh mirror-symmetric about z (facing +x or -x) is turned a quarter about
 * y for the networks (preprocess.ts), its symmetry plane becoming x. That turn keeps Y up, so a false
 * alarm (1.1% of val.txt) costs little: on those 3 models IoU 20.8 -> 22.6%; on the 15 sideways
 * CC0 characters IoU 28.1 -> 40.2%, CD-J2J 8.56 -> 4.48%, joints 58 -> 34 per model.
 * The other cues only warn: turning a mesh over on a false alarm would break a correct input.
 */
import type { RignetCore } from '../core/rignetCore';

/** Candidate up directions across the symmetry plane x. */
export const UP_CANDIDATES = ['+y', '-y', '+z', '-z'] as const;
export type UpDirection = (typeof UP_CANDIDATES)[number];

/** Row of rn_ground_contact's output (down directions -x, +x, -y, +y, -z, +z) for each up. */
const DOWN_ROW: Record<UpDirection, number> = { '+y': 2, '-y': 3, '+z': 4, '-z': 5 };

/** Slabs (fractions of the longest side) for the contact and footprint measures. */
export const NARROW_SLAB = 0.005;
export const WIDE_SLAB = 0.02;

export const FEATURE_NAMES = [
  'log contact at the bottom', 'log contact at the top', 'log footprint (narrow slab)',
  'log footprint (wide slab)', 'height', 'area centroid height',
] as const;

/** Fitted by `npx tsx scripts/orientation-check.ts --fit` on train.txt (softmax over the four
 * candidates, the upright one the answer); only differences between candidates matter. */
export const UPRIGHT_WEIGHTS = [0.390, -0.144, 0.258, 0.254, 1.943, 3.585];
/** How much a candidate must outscore +y to warn (chosen for <= 5% false alarms on train.txt). */
export const UPRIGHT_MARGIN = 2;

const FLOOR = 1e-4;  // of L^2: below it a contact or footprint counts as none

/** The two core measures, once per mesh. */
export interface GroundMeasures { narrow: Float32Array; wide: Float32Array }

export function groundMeasures(core: RignetCore, positions: ArrayLike<number>, faces: ArrayLike<number>): GroundMeasures {
  return { narrow: core.groundContact(positions, faces, NARROW_SLAB), wide: core.groundContact(positions, faces, WIDE_SLAB) };
}

/** The features of FEATURE_NAMES with `up` as the up direction. */
export function uprightFeatures(g: GroundMeasures, up: UpDirection): number[] {
  const d = DOWN_ROW[up], top = d ^ 1;
  const log = (x: number) => Math.log(x + FLOOR);
  return [log(g.narrow[4 * d]!), log(g.narrow[4 * top]!), log(g.narrow[4 * d + 1]!), log(g.wide[4 * d + 1]!), g.narrow[4 * d + 2]!, g.narrow[4 * d + 3]!];
}

export function uprightScores(g: GroundMeasures): Record<UpDirection, number> {
  const score = (up: UpDirection) => uprightFeatures(g, up).reduce((s, x, i) => s + x * UPRIGHT_WEIGHTS[i]!, 0);
  return { '+y': score('+y'), '-y': score('-y'), '+z': score('+z'), '-z': score('-z') };
}

/** The candidate that beats +y by more than the margin, or null when +y stands. */
export function detectedUp(g: GroundMeasures, margin = UPRIGHT_MARGIN): UpDirection | null {
  const s = uprightScores(g);
  let best: UpDirection = '-y';
  for (const u of ['+z', '-z'] as const) if (s[u] > s[best]) best = u;
  return s[best] - s['+y'] > margin ? best : null;
}

export const EXPECTED = 'RigNet expects Y up, facing +Z';

/** The symmetry plane when it is clearly not x (y or z), else null. */
export function symmetryPlane(errors: Float32Array): 'y' | 'z' | null {
  const [ex, ey, ez] = errors as unknown as [number, number, number];
  const best = Math.min(ex, ey, ez);
  if (ex <= best * 1.5 + 1e-3) return null;
  return ey === best ? 'y' : 'z';
}

/**
 * A quarter turn about y: x <- -z, z <- x, so a mesh facing +x comes out facing +z (the CC0
 * characters face +x; of the two turns, this one scored better on them: IoU 40.2 against 39.1%).
 * `inverse` turns back.
 */
export function quarterTurnAboutY(points: Float32Array, inverse = false): Float32Array {
  const out = points.slice(), s = inverse ? -1 : 1;
  for (let i = 0; i < points.length; i += 3) {
    out[i] = -s * points[i + 2]!;
    out[i + 2] = s * points[i]!;
  }
  return out;
}

/** Which direction of the input is up, when the user says so (a Z-up export, a mesh lying down). */
export const UP_AXES = ['+y', '-y', '+z', '-z', '+x', '-x'] as const;
export type UpAxis = (typeof UP_AXES)[number];

/** Row-major rotations taking each up axis to +y. -y turns about z and +-z about x, so a
 * character keeps facing +z when it is upside down, and a Z-up one facing -y (Blender's front)
 * comes out facing +z. */
const TO_Y_UP: Record<UpAxis, readonly number[]> = {
  '+y': [1, 0, 0, 0, 1, 0, 0, 0, 1],
  '-y': [-1, 0, 0, 0, -1, 0, 0, 0, 1],
  '+z': [1, 0, 0, 0, 0, 1, 0, -1, 0],
  '-z': [1, 0, 0, 0, 0, -1, 0, 1, 0],
  '+x': [0, -1, 0, 1, 0, 0, 0, 0, 1],
  '-x': [0, 1, 0, -1, 0, 0, 0, 0, 1],
};

/** points (#P x 3) turned so that `up` becomes +y; `inverse` turns back. */
export function turnUpToY(points: Float32Array, up: UpAxis, inverse = false): Float32Array {
  if (up === '+y') return points;
  const m = TO_Y_UP[up], out = new Float32Array(points.length);
  for (let i = 0; i < points.length; i += 3) {
    for (let r = 0; r < 3; r++) {
      // inverse: the transpose (a rotation's inverse)
      out[i + r] = inverse
        ? m[r]! * points[i]! + m[3 + r]! * points[i + 1]! + m[6 + r]! * points[i + 2]!
        : m[3 * r]! * points[i]! + m[3 * r + 1]! * points[i + 1]! + m[3 * r + 2]! * points[i + 2]!;
    }
  }
  return out;
}

/** rn_mirror_symmetry_errors' [x, y, z] of a mesh, given as `errors`, after quarterTurnAboutY. */
export function turnedSymmetryErrors(errors: Float32Array): Float32Array {
  return Float32Array.of(errors[2]!, errors[1]!, errors[0]!);
}

const AXIS_VECTORS: Record<UpAxis, readonly [number, number, number]> = {
  '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1],
};

function axisOf(v: ArrayLike<number>): UpAxis {
  return UP_AXES.find((a) => AXIS_VECTORS[a].every((x, i) => Math.abs(x - v[i]!) < 1e-6))!;
}

/** The input's axis that became `turned` when the input was turned by `current` (turnUpToY) and,
 * with `quarterTurned`, a quarter about y (a mesh facing sideways): what the up axis must be set
 * to for `turned` to come out as up. */
export function inputAxis(current: UpAxis, turned: UpAxis, quarterTurned = false): UpAxis {
  const d = quarterTurned ? quarterTurnAboutY(Float32Array.from(AXIS_VECTORS[turned]), true) : AXIS_VECTORS[turned];
  return axisOf(turnUpToY(Float32Array.from(d), current, true));
}

const OPPOSITE: Record<UpAxis, UpAxis> = { '+x': '-x', '-x': '+x', '+y': '-y', '-y': '+y', '+z': '-z', '-z': '+z' };

/** positions, faces: the mesh as the networks see it, already turned by `current` (the up axis the
 * user set) and, with `quarterTurned`, a quarter about y; any advice names the axis of the input,
 * so it never repeats the current setting.
 * errors: rn_mirror_symmetry_errors of the mesh, when already computed. */
export function orientationWarnings(core: RignetCore, positions: ArrayLike<number>, faces: ArrayLike<number>,
  errors: Float32Array = core.mirrorSymmetryErrors(positions, faces), current: UpAxis = '+y', quarterTurned = false): string[] {
  const plane = symmetryPlane(errors);
  if (plane) return [`the mesh looks mirror-symmetric about ${plane}, not x: it may be lying on its side or facing sideways (${EXPECTED})`];
  // x is the symmetry plane: which way along y and z is up?
  const up = detectedUp(groundMeasures(core, positions, faces));
  if (!up) return [];
  const axis = inputAxis(current, up, quarterTurned);
  const setting = current === '+y' ? '' : ` instead of ${current}`;
  if (up === '-y') return [`the mesh looks upside down (its up looks like ${axis}: the flat, wide base it would stand on is at the top) (${EXPECTED}; if so, set the up axis to ${axis}${setting})`];
  return [`the mesh looks like it is lying on its back or front (its up looks like ${axis}, its base at ${OPPOSITE[axis]}) (${EXPECTED}; if so, set the up axis to ${axis}${setting})`];
}
