/**
 * What the rigging UI tests (rigUi.test.ts, touch.test.ts) ask of the app's page: where joints and
 * gizmo handles are drawn (from the page's own projection and picking), bone rotations, and
 * screenshots of the 3D view compared region by region.
 */
import type { Page } from 'playwright-core';
import type { PNG } from 'pngjs';
import { decodePng, type Point } from './harness.ts';

export type Box = { x0: number; y0: number; x1: number; y1: number };

/** The page's test hooks (app/main.ts puts the workspace on window). */
interface Workspace {
  jointOnPage(name: string): Point | null;
  gizmoAxisAt(x: number, y: number): string | null;
  boneRotation(name: string): number[] | null;
}

export async function viewShot(page: Page): Promise<PNG> {
  return decodePng(await page.locator('#view').screenshot());
}

export const dataset = (page: Page, key: string) => page.evaluate((k) => document.body.dataset[k], key);

/** Joint `name`'s centre in page pixels, from the page's own projection. */
export async function jointOnPage(page: Page, name: string): Promise<Point> {
  const p = await page.evaluate((n) => (window as unknown as { rignetWorkspace: Workspace }).rignetWorkspace.jointOnPage(n), name);
  if (!p) throw new Error(`joint ${name} is not drawn`);
  return p;
}

/** The local rotation (x y z w) of joint `name`'s bone in the shown rig. */
export async function boneRotation(page: Page, name: string): Promise<number[]> {
  const q = await page.evaluate((n) => (window as unknown as { rignetWorkspace: Workspace }).rignetWorkspace.boneRotation(n), name);
  if (!q) throw new Error(`no bone ${name}`);
  return q;
}

/** Angle (degrees) of a rotation quaternion x y z w. */
export function rotationDegrees(q: number[]): number {
  return (2 * Math.acos(Math.min(1, Math.abs(q[3]!))) * 180) / Math.PI;
}

/**
 * A point in the middle of the rotate gizmo's outer ring (three's 'E' handle: turns about the
 * view direction), found by walking out from `centre` in direction (dx, dy) and asking the page
 * which handle a press would take.
 */
export async function gizmoRingPoint(page: Page, centre: Point, dx: number, dy: number): Promise<{ at: Point; radius: number }> {
  const axes = await page.evaluate(({ centre, dx, dy }) => {
    const ws = (window as unknown as { rignetWorkspace: Workspace }).rignetWorkspace;
    return Array.from({ length: 400 }, (_, r) => ws.gizmoAxisAt(centre.x + dx * r, centre.y + dy * r));
  }, { centre, dx, dy });
  const first = axes.indexOf('E');
  if (first < 0) throw new Error(`no gizmo ring on the way out from (${centre.x}, ${centre.y}): ${JSON.stringify(axes.filter((a, i) => a !== axes[i - 1]))}`);
  let last = first;
  while (axes[last + 1] === 'E') last++;
  const radius = (first + last) / 2;
  return { at: { x: centre.x + dx * radius, y: centre.y + dy * radius }, radius };
}

export async function viewOrigin(page: Page): Promise<Point> {
  const box = (await page.locator('#view').boundingBox())!;
  return { x: box.x, y: box.y };
}

/** Pixels that changed between a and b, inside `box` (view pixels) and outside it. */
export function changedInAndOut(a: PNG, b: PNG, box: Box, tolerance = 60): { inside: number; outside: number } {
  const out = { inside: 0, outside: 0 };
  for (let y = 0; y < a.height; y++) {
    for (let x = 0; x < a.width; x++) {
      const i = (y * a.width + x) * 4;
      const d = Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!) + Math.abs(a.data[i + 2]! - b.data[i + 2]!);
      if (d <= tolerance) continue;
      if (x >= box.x0 && x <= box.x1 && y >= box.y0 && y <= box.y1) out.inside++;
      else out.outside++;
    }
  }
  return out;
}

/** The box (view pixels) around page points, grown by `margin`. */
export function boxAround(points: Point[], origin: Point, margin: number): Box {
  const xs = points.map((p) => p.x - origin.x);
  const ys = points.map((p) => p.y - origin.y);
  return { x0: Math.min(...xs) - margin, y0: Math.min(...ys) - margin, x1: Math.max(...xs) + margin, y1: Math.max(...ys) + margin };
}
