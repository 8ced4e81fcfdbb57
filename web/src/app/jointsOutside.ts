/**
 * Which joints the user moved out of the body: the joints of the edited skeleton that are new or
 * not where the rig put them and that the core's inside test (rn_inside, the same vote the
 * pipeline keeps joints inside with) finds outside the rig's mesh. Re-connect would draw bones
 * across the body to such a joint, so the view marks it and the panel says so, and Re-connect asks
 * for a second press before it goes ahead.
 *
 * The test runs here on the main thread with its own instance of the small wasm core (no worker
 * round trip): while a joint is dragged at most every THROTTLE_MS, the last move tested when the
 * wait is over; after any other change at once. Joints the rig itself has outside (a file rig's
 * finger tips) are never flagged: only the user's changes are.
 */
import type { Skeleton, TriangleMesh } from '../base/types.ts';
import { loadCore } from '../core/loadCore.ts';
import type { RignetCore } from '../core/rignetCore.ts';

const THROTTLE_MS = 50;
/** A joint closer than this (world units) to where the rig has it counts as not moved. */
const MOVED_EPSILON = 1e-6;

export class JointsOutside {
  /** Joints of the edited skeleton found outside, as of the last test. */
  joints: ReadonlySet<number> = new Set();
  /** The names of the joints outside when Re-connect was last pressed (and refused). */
  private warned: string | null = null;
  private core: RignetCore | null = null;
  private rig: { mesh: TriangleMesh; skeleton: Skeleton } | null = null;
  private edited: Skeleton | null = null;
  private tested = '';
  private lastTest = -Infinity;
  private timer: ReturnType<typeof setTimeout> | null = null;

  /** `changed`: the joints outside are others now (redraw the marks and the note). */
  constructor(private readonly changed: () => void) {}

  /** The rig whose mesh and joints the edits are compared with; null: none shown. */
  setRig(mesh: TriangleMesh | null, skeleton: Skeleton | null): void {
    this.rig = mesh && skeleton ? { mesh, skeleton } : null;
    this.tested = '';
    this.edited = null;
    this.update(new Set());
  }

  /** During a drag: tests soon, at most every THROTTLE_MS. */
  testSoon(edited: Skeleton): void {
    this.edited = edited;
    if (this.timer !== null) return;
    const wait = this.lastTest + THROTTLE_MS - performance.now();
    if (wait <= 0) this.test(edited);
    else this.timer = setTimeout(() => this.test(this.edited!), wait);
  }

  /** Tests `edited` now (nothing to do when its joints are as last tested). */
  test(edited: Skeleton): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.edited = edited;
    if (!this.rig) return;
    if (!this.core) {
      void loadCore().then((core) => {
        this.core = core;
        if (this.edited) this.test(this.edited);
      });
      return;
    }
    const key = `${edited.names.join('\n')}|${edited.joints.join(' ')}`;
    if (key === this.tested) return;
    this.tested = key;
    this.lastTest = performance.now();
    const moved = movedJoints(edited, this.rig.skeleton);
    const points = new Float32Array(moved.length * 3);
    moved.forEach((j, i) => points.set(edited.joints.subarray(3 * j, 3 * j + 3), 3 * i));
    const inside = moved.length ? this.core.inside(this.rig.mesh.positions, this.rig.mesh.faces, points) : new Uint8Array(0);
    this.update(new Set(moved.filter((_, i) => !inside[i])));
  }

  /** The line for the panel, or null when every moved joint is inside. */
  note(edited: Skeleton): string | null {
    if (this.joints.size === 0) return null;
    const names = this.names(edited);
    const what = names.length === 1 ? `${names[0]} is outside the body` : `${names.join(', ')} are outside the body`;
    return this.warned === names.join(', ')
      ? `${what}: Re-connect would draw bones across the body to ${names.length === 1 ? 'it' : 'them'}. Move ${names.length === 1 ? 'it' : 'them'} back inside, or press Re-connect again to go ahead.`
      : `${what}.`;
  }

  /** Re-connect was pressed: true to go ahead (nothing outside, or pressed again after the warning). */
  allowReconnect(edited: Skeleton): boolean {
    if (this.joints.size === 0) return true;
    const names = this.names(edited).join(', ');
    if (this.warned === names) return true;
    this.warned = names;
    this.changed();
    return false;
  }

  private names(edited: Skeleton): string[] {
    return [...this.joints].sort((a, b) => a - b).map((j) => edited.names[j]!);
  }

  private update(joints: Set<number>): void {
    const same = joints.size === this.joints.size && [...joints].every((j) => this.joints.has(j));
    if (same) return;
    this.joints = joints;
    this.warned = null;
    this.changed();
  }
}

/** Joints of `edited` that `rig` does not have at the same place (by name). */
function movedJoints(edited: Skeleton, rig: Skeleton): number[] {
  const moved: number[] = [];
  for (let j = 0; j < edited.names.length; j++) {
    const r = rig.names.indexOf(edited.names[j]!);
    const d = r < 0 ? Infinity : Math.hypot(
      edited.joints[3 * j]! - rig.joints[3 * r]!, edited.joints[3 * j + 1]! - rig.joints[3 * r + 1]!, edited.joints[3 * j + 2]! - rig.joints[3 * r + 2]!);
    if (d > MOVED_EPSILON) moved.push(j);
  }
  return moved;
}
