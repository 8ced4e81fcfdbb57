// Touch and pen on the rigging view in headless Chromium, with an emulated touch screen: the
// corrections and the posing a mouse does, by finger: tap a joint or a bone to select it, drag a
// joint, turn a bone with the rotate gizmo (no hover before a touch: the press itself finds the
// ring), Undo by tapping it; one finger orbits and two pinch to zoom without losing the selection;
// a pen drags a joint too. Every pointer event the view gets is the device's own (pointerType
// 'touch' or 'pen'), and none is cancelled: touch-action leaves the gestures to the page.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, penDrag, startDevServer, touchscreen, waitForState, type Point, type Touchscreen } from './harness.ts';
import { boneRotation, dataset, gizmoRingPoint, jointOnPage, rotationDegrees } from './rigPage.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');

const distance = (a: Point, b: Point) => Math.hypot(a.x - b.x, a.y - b.y);

/** Every joint drawn, by name, in page pixels. */
async function allJoints(page: Page): Promise<Point[]> {
  const names = await page.evaluate(() => [...document.querySelectorAll<HTMLOptionElement>('#joint-select option')].map((o) => o.textContent!.replace(' (root)', '')).filter((n) => n !== 'None'));
  return Promise.all(names.map((n) => jointOnPage(page, n)));
}

/** Waits for the camera to come to rest (the orbit controls' damping runs on after a gesture). */
async function settled(page: Page): Promise<void> {
  let last = await jointOnPage(page, 'hand_L');
  for (let i = 0; i < 60; i++) {
    await page.waitForTimeout(250);
    const now = await jointOnPage(page, 'hand_L');
    if (distance(now, last) < 0.2) return;
    last = now;
  }
  throw new Error('the view never came to rest');
}

/**
 * A point of the view such that it and each `offsets` from it lie at least `clearance` px from
 * every joint (and inside the view), scanning a grid from the top left.
 */
async function emptySpot(page: Page, clearance = 60, offsets: Point[] = []): Promise<Point> {
  const joints = await allJoints(page);
  const box = (await page.locator('#view').boundingBox())!;
  const inside = (p: Point) => p.x > box.x + 20 && p.x < box.x + box.width - 20 && p.y > box.y + 20 && p.y < box.y + box.height - 20;
  for (let y = box.y + 40; y < box.y + box.height - 40; y += 20) {
    for (let x = box.x + 40; x < box.x + box.width - 40; x += 20) {
      const points = [{ x, y }, ...offsets.map((o) => ({ x: x + o.x, y: y + o.y }))];
      if (points.every((p) => inside(p) && joints.every((j) => distance(j, p) > clearance))) return { x, y };
    }
  }
  throw new Error('no empty spot in the view');
}

describe.skipIf(!existsSync(SAMPLE))('touch and pen on the rigging view (dev server)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  let touch: Touchscreen;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 }, { hasTouch: true });
    const { page, context } = browser;
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.goto(server.url);
    await waitForState(page, 'ready');
    touch = await touchscreen(context, page);
    // What the view is told: pointer types, and cancels (the browser taking a gesture over).
    await page.evaluate(() => {
      const seen = { types: {} as Record<string, number>, cancels: 0 };
      (window as unknown as { pointersSeen: typeof seen }).pointersSeen = seen;
      for (const type of ['pointerdown', 'pointermove', 'pointerup', 'pointercancel']) {
        document.getElementById('view')!.addEventListener(type, (e) => {
          const p = e as PointerEvent;
          seen.types[p.pointerType] = (seen.types[p.pointerType] ?? 0) + 1;
          if (type === 'pointercancel') seen.cancels++;
        }, { capture: true });
      }
    });
    await page.tap('#rig-file');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 30_000 });
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('selects a joint, and a bone, with a tap; a tap on empty space clears the selection', async () => {
    const { page } = browser;
    await touch.tap(await jointOnPage(page, 'forearm_L'));
    expect(await dataset(page, 'selected')).toBe('forearm_L');
    // The middle of the thigh: a bone picks its parent joint, the one that swings it.
    const hip = await jointOnPage(page, 'upper_leg_L'), knee = await jointOnPage(page, 'lower_leg_L');
    expect(distance(hip, knee)).toBeGreaterThan(80);
    await touch.tap({ x: (hip.x + knee.x) / 2, y: (hip.y + knee.y) / 2 });
    expect(await dataset(page, 'selected')).toBe('upper_leg_L');
    // A fingertip's reach: a tap 18 px off a joint still takes it (a mouse needs 12).
    const hand = await jointOnPage(page, 'hand_R');
    await touch.tap({ x: hand.x, y: hand.y + 18 });
    expect(await dataset(page, 'selected')).toBe('hand_R');
    await touch.tap(await emptySpot(page));
    expect(await dataset(page, 'selected')).toBe('');
  });

  it('drags a joint with a finger; tapping Undo puts it back', async () => {
    const { page } = browser;
    const head = await jointOnPage(page, 'head');
    await touch.gesture([[head, { x: head.x + 20, y: head.y }, { x: head.x + 40, y: head.y }]]);
    const moved = await jointOnPage(page, 'head');
    expect(Math.abs(moved.x - head.x - 40)).toBeLessThan(1.5);
    expect(Math.abs(moved.y - head.y)).toBeLessThan(1.5);
    expect(await dataset(page, 'selected')).toBe('head');
    expect(await page.isVisible('#edit-pending')).toBe(true);
    await page.tap('#edit-undo');
    expect(distance(await jointOnPage(page, 'head'), head)).toBeLessThan(0.5);
    expect(await page.isVisible('#edit-pending')).toBe(false);
  });

  it('drags a joint with a pen', async () => {
    const { page, context } = browser;
    const foot = await jointOnPage(page, 'foot_R');
    await penDrag(context, page, [foot, { x: foot.x - 15, y: foot.y }, { x: foot.x - 30, y: foot.y }]);
    const moved = await jointOnPage(page, 'foot_R');
    expect(Math.abs(foot.x - moved.x - 30)).toBeLessThan(1.5);
    expect(await dataset(page, 'selected')).toBe('foot_R');
    await page.tap('#edit-undo');
    expect(distance(await jointOnPage(page, 'foot_R'), foot)).toBeLessThan(0.5);
  });

  it('turns the selected bone by dragging the rotate gizmo with a finger; tapping Undo puts it back', async () => {
    const { page } = browser;
    await touch.tap(await jointOnPage(page, 'forearm_L'));
    expect(await dataset(page, 'selected')).toBe('forearm_L');
    await page.tap('#pose-gizmo');
    expect(await page.isChecked('#pose-gizmo')).toBe(true);
    await page.waitForTimeout(200);
    const elbow = await jointOnPage(page, 'forearm_L');
    const hand = await jointOnPage(page, 'hand_L');
    // The outer ring where it crosses the forearm, on the way to the hand: a finger there could
    // be taking the bone (or the hand), but a press on a ring is the gizmo's. Drag along the ring.
    const { at, radius } = await gizmoRingPoint(page, elbow, (hand.x - elbow.x) / distance(hand, elbow), (hand.y - elbow.y) / distance(hand, elbow));
    const tangent = { x: (hand.y - elbow.y) / distance(hand, elbow), y: -(hand.x - elbow.x) / distance(hand, elbow) };
    expect(distance(at, hand)).toBeLessThan(40);
    await touch.gesture([[at, { x: at.x + 0.3 * radius * tangent.x, y: at.y + 0.3 * radius * tangent.y }, { x: at.x + 0.6 * radius * tangent.x, y: at.y + 0.6 * radius * tangent.y }]]);
    const turned = rotationDegrees(await boneRotation(page, 'forearm_L'));
    expect(turned).toBeGreaterThan(15);
    expect(distance(await jointOnPage(page, 'hand_L'), hand)).toBeGreaterThan(25);
    expect(distance(await jointOnPage(page, 'forearm_L'), elbow)).toBeLessThan(1);
    expect(await dataset(page, 'selected')).toBe('forearm_L');
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo rotate bone (Ctrl+Z)');
    // With the gizmo on, a finger dragged from a joint (well clear of the rings) moves no joint.
    const foot = await jointOnPage(page, 'foot_R');
    expect(distance(foot, elbow)).toBeGreaterThan(1.5 * radius);
    await touch.gesture([[foot, { x: foot.x + 40, y: foot.y }]]);
    expect(await page.isVisible('#edit-pending')).toBe(false);
    expect(distance(await jointOnPage(page, 'foot_R'), foot)).toBeLessThan(0.5);

    await page.tap('#edit-undo');
    expect(rotationDegrees(await boneRotation(page, 'forearm_L'))).toBe(0);
    expect(distance(await jointOnPage(page, 'hand_L'), hand)).toBeLessThan(0.5);
    await page.tap('#pose-gizmo');
    expect(await page.isChecked('#pose-gizmo')).toBe(false);
  });

  it('orbits with one finger and zooms with a pinch, keeping the selection', async () => {
    const { page } = browser;
    await touch.tap(await jointOnPage(page, 'forearm_L'));
    const handsApart = async () => distance(await jointOnPage(page, 'hand_L'), await jointOnPage(page, 'hand_R'));
    const hand = await jointOnPage(page, 'hand_L');
    const width = await handsApart();
    const start = await emptySpot(page);
    await touch.gesture([[start, { x: start.x + 60, y: start.y }, { x: start.x + 120, y: start.y }]]);
    await settled(page);
    expect(distance(await jointOnPage(page, 'hand_L'), hand)).toBeGreaterThan(10);
    expect(await handsApart()).toBeLessThan(width - 5); // turned about the vertical: the arms foreshorten
    expect(await dataset(page, 'selected')).toBe('forearm_L');

    // Two fingers, both down clear of the joints, move apart: 60 px to 180 px.
    const before = await handsApart();
    const f1 = await emptySpot(page, 50, [{ x: 0, y: 60 }, { x: 0, y: -60 }, { x: 0, y: 120 }]);
    const f2 = { x: f1.x, y: f1.y + 60 };
    await touch.gesture([[f1, { x: f1.x, y: f1.y - 60 }], [f2, { x: f2.x, y: f2.y + 60 }]], 8);
    await settled(page);
    expect(await handsApart()).toBeGreaterThan(before * 1.3);
    expect(await dataset(page, 'selected')).toBe('forearm_L'); // a pinch is no tap
  });

  it('the view saw only touch and pen pointers, none cancelled, and no page error', async () => {
    const seen = await browser.page.evaluate(() => (window as unknown as { pointersSeen: { types: Record<string, number>; cancels: number } }).pointersSeen);
    expect(Object.keys(seen.types).sort()).toEqual(['pen', 'touch']);
    expect(seen.cancels).toBe(0);
    expect(pageErrors).toEqual([]);
  });
});
