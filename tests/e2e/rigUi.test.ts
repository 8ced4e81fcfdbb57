// The rigging UI in headless Chromium: a skinned sample opened with the file picker, its own rig
// shown as a skeleton overlay, a joint picked in the view, a bone posed with a slider and with the
// rotate gizmo (the arm moves, nothing else does; undo puts it back), the motion test, skeleton
// edits with undo / redo, weights and problems views, a GLB exported, validated and opened again. Requests to the worker are tested with stand-in
// workers (progress, Cancel, errors, re-clustering, updates); with trained networks, a real rig too.
import { existsSync } from 'node:fs';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import type { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { validateGlb } from '../../web/src/export/validateGlb.ts';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import {
  boneRotation, boxAround, changedInAndOut, dataset, gizmoRingPoint, jointOnPage, rotationDegrees, viewOrigin, viewShot,
} from './rigPage.ts';
import { routeStubWorker, type StubWorkerKind } from './stubRigWorker.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const SCREENSHOTS = join(REPO_ROOT, 'test-results');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f));
// skeletonOverlay.ts: JOINT_COLOR, ROOT_COLOR (unlit, drawn on top: they reach the screen as is).
const JOINT_RGB: RGB = [0xff, 0xb0, 0x3a];
const ROOT_RGB: RGB = [0xff, 0x5c, 0x8a];

type RGB = [number, number, number];

function countColor(image: PNG, rgb: RGB, tolerance = 45): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    const d = Math.abs(image.data[i]! - rgb[0]) + Math.abs(image.data[i + 1]! - rgb[1]) + Math.abs(image.data[i + 2]! - rgb[2]);
    if (d <= tolerance) count++;
  }
  return count;
}

async function openFile(page: Page, name: string, buffer: Buffer): Promise<string> {
  await page.evaluate(() => {
    document.body.dataset.model = '';
  });
  await page.setInputFiles('#file-input', { name, mimeType: 'model/gltf-binary', buffer });
  await page.waitForFunction((n) => document.body.dataset.model === n && document.body.dataset.state !== 'loading', name, { timeout: 60_000 });
  return waitForState(page, 'ready');
}

async function showFileRig(page: Page): Promise<void> {
  await page.click('#rig-file');
  await page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 30_000 });
}

describe.skipIf(!existsSync(SAMPLE))('rigging UI on the sample character (dev server)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await browser.page.goto(server.url);
    await waitForState(browser.page, 'ready');
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  let bare: PNG;

  it('opens humanoid.glb through the file picker and offers its own rig', async () => {
    const { page } = browser;
    const status = await openFile(page, 'humanoid.glb', await readFile(SAMPLE));
    expect(status).toMatch(/^humanoid\.glb · .* already skinned$/);
    expect(await page.isVisible('#rig-file')).toBe(true);
    expect(await page.isEnabled('#rig-run')).toBe(true);
    expect(await page.isVisible('#skeleton-section')).toBe(false);
    bare = await viewShot(page);
  });

  let rigged: PNG;

  it("draws the file's own rig as a skeleton overlay", async () => {
    const { page } = browser;
    await showFileRig(page);
    expect(await dataset(page, 'joints')).toBe('24');
    expect(await page.textContent('#skeleton-summary')).toBe('24 joints · root hips');
    rigged = await viewShot(page);
    // 23 joint spheres of a few pixels' radius, and the larger root; none of either before.
    expect(countColor(bare, JOINT_RGB)).toBeLessThan(20);
    expect(countColor(rigged, JOINT_RGB)).toBeGreaterThan(600);
    expect(countColor(rigged, ROOT_RGB)).toBeGreaterThan(60);
    // The joints sit where the page says: the pixel under hand_L is joint-coloured.
    const hand = await jointOnPage(page, 'hand_L');
    const origin = await viewOrigin(page);
    const i = (Math.round(hand.y - origin.y) * rigged.width + Math.round(hand.x - origin.x)) * 4;
    expect(countColor({ data: rigged.data.subarray(i, i + 4), width: 1, height: 1 } as PNG, JOINT_RGB)).toBe(1);
  });

  it('selects a joint by clicking it in the view', async () => {
    const { page } = browser;
    const forearm = await jointOnPage(page, 'forearm_L');
    await page.mouse.click(forearm.x, forearm.y);
    await page.waitForFunction(() => document.body.dataset.selected === 'forearm_L');
    expect(await page.inputValue('#joint-select')).not.toBe('');
    expect(await page.isEnabled('#pose-z')).toBe(true);
  });

  it('rotates the selected bone with a slider: the forearm moves, nothing else does', async () => {
    const { page } = browser;
    const origin = await viewOrigin(page);
    const limb = ['forearm_L', 'hand_L', 'hand_end_L'];
    const before = await Promise.all(limb.map((n) => jointOnPage(page, n)));
    const otherHand = await jointOnPage(page, 'hand_R');
    const rest = await viewShot(page);
    await page.fill('#pose-z', '60');
    await page.waitForTimeout(300);
    const posed = await viewShot(page);
    const after = await Promise.all(limb.map((n) => jointOnPage(page, n)));
    expect(await page.textContent('#pose-z-value')).toBe('60°');
    // The hand went up (screen y decreases); the elbow stayed; the other hand did not move.
    expect(before[1]!.y - after[1]!.y).toBeGreaterThan(40);
    expect(Math.hypot(after[0]!.x - before[0]!.x, after[0]!.y - before[0]!.y)).toBeLessThan(1);
    expect(await jointOnPage(page, 'hand_R')).toEqual(otherHand);
    // The arm from the shoulder out: the skin around the elbow follows the forearm in part.
    const region = [...before, ...after, await jointOnPage(page, 'upper_arm_L')];
    const margin = 45;
    const xs = region.map((p) => p.x - origin.x);
    const ys = region.map((p) => p.y - origin.y);
    const box = { x0: Math.min(...xs) - margin, y0: Math.min(...ys) - margin, x1: Math.max(...xs) + margin, y1: Math.max(...ys) + margin };
    const { inside, outside } = changedInAndOut(rest, posed, box);
    expect(inside).toBeGreaterThan(1500);
    expect(outside).toBeLessThan(30);
    await mkdir(SCREENSHOTS, { recursive: true });
    await writeFile(join(SCREENSHOTS, 'rig-ui-posed.png'), await page.screenshot());
  });

  it('turns the selected bone by dragging the rotate gizmo: the forearm moves, nothing else; undo puts it back', async () => {
    const { page } = browser;
    await page.click('#pose-reset');
    await page.waitForTimeout(200);
    expect(rotationDegrees(await boneRotation(page, 'forearm_L'))).toBe(0);
    const origin = await viewOrigin(page);
    const limb = ['forearm_L', 'hand_L', 'hand_end_L'];
    const before = await Promise.all(limb.map((n) => jointOnPage(page, n)));
    const otherHand = await jointOnPage(page, 'hand_R');
    const rest = await viewShot(page);

    await page.check('#pose-gizmo');
    await page.waitForTimeout(200);
    // The outer ring (turns about the view direction), straight above the elbow; drag along it.
    const elbow = before[0]!;
    const { at, radius } = await gizmoRingPoint(page, elbow, 0, -1);
    expect(radius).toBeGreaterThan(30);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 0.3 * radius, at.y, { steps: 4 });
    await page.mouse.move(at.x + 0.6 * radius, at.y, { steps: 4 });
    await page.mouse.up();
    expect(await dataset(page, 'selected')).toBe('forearm_L'); // the press on the ring did not deselect
    const turned = rotationDegrees(await boneRotation(page, 'forearm_L'));
    expect(turned).toBeGreaterThan(15);
    expect(turned).toBeLessThan(60);
    expect(Math.abs(Number((await page.textContent('#pose-x-value'))!.replace('°', ''))) +
      Math.abs(Number((await page.textContent('#pose-y-value'))!.replace('°', ''))) +
      Math.abs(Number((await page.textContent('#pose-z-value'))!.replace('°', '')))).toBeGreaterThan(10);
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo rotate bone (Ctrl+Z)');

    // Without the gizmo drawn: the hand swung round the elbow, which stayed; the rest did not move.
    await page.uncheck('#pose-gizmo');
    await page.waitForTimeout(300);
    const posed = await viewShot(page);
    const after = await Promise.all(limb.map((n) => jointOnPage(page, n)));
    expect(Math.hypot(after[1]!.x - before[1]!.x, after[1]!.y - before[1]!.y)).toBeGreaterThan(25);
    expect(Math.hypot(after[0]!.x - before[0]!.x, after[0]!.y - before[0]!.y)).toBeLessThan(1);
    expect(await jointOnPage(page, 'hand_R')).toEqual(otherHand);
    const box = boxAround([...before, ...after, await jointOnPage(page, 'upper_arm_L')], origin, 45);
    const { inside, outside } = changedInAndOut(rest, posed, box);
    expect(inside).toBeGreaterThan(800);
    expect(outside).toBeLessThan(30);

    // Undo (Ctrl+Z): the rest pose again, the view as before the drag; redo turns it once more.
    await page.keyboard.press('Control+z');
    await page.waitForTimeout(300);
    expect(rotationDegrees(await boneRotation(page, 'forearm_L'))).toBe(0);
    const undone = changedInAndOut(rest, await viewShot(page), box);
    expect(undone.inside + undone.outside).toBeLessThan(30);
    await page.keyboard.press('Control+Shift+z');
    expect(rotationDegrees(await boneRotation(page, 'forearm_L'))).toBeCloseTo(turned, 3);
    await page.keyboard.press('Control+z');
  });

  it('plays the motion test in a loop and stops it', async () => {
    const { page } = browser;
    await page.click('#pose-reset');
    await page.waitForTimeout(200);
    const rest = await viewShot(page);
    const head = await jointOnPage(page, 'head');
    await page.click('#motion-test');
    expect(await page.textContent('#motion-test')).toBe('Stop');
    // The first chain (spine, chest) swings: the head leaves its place within a few frames.
    let farthest = 0;
    for (let i = 0; i < 50 && farthest < 8; i++) {
      await page.waitForTimeout(100);
      const now = await jointOnPage(page, 'head');
      farthest = Math.max(farthest, Math.hypot(now.x - head.x, now.y - head.y));
    }
    expect(farthest).toBeGreaterThanOrEqual(8);
    await page.click('#motion-test');
    await page.waitForTimeout(300);
    expect(await page.textContent('#motion-test')).toBe('Motion test');
    expect(changedInAndOut(rest, await viewShot(page), { x0: 0, y0: 0, x1: -1, y1: -1 }).outside).toBeLessThan(30);
  });

  it('colours the weights of the selected joint and counts weight problems', async () => {
    const { page } = browser;
    await page.selectOption('#joint-select', { label: 'upper_arm_L' });
    await page.click('label:has(input[value="weights"])');
    await page.waitForTimeout(200);
    expect(await page.isVisible('#weight-legend')).toBe(true);
    const heat = await viewShot(page);
    // Red where the weight is 1: around the upper arm; the rest of the body is blue.
    const arm = await jointOnPage(page, 'upper_arm_L');
    const origin = await viewOrigin(page);
    let red = 0;
    for (let y = Math.round(arm.y - origin.y) - 30; y < arm.y - origin.y + 30; y++) {
      for (let x = Math.round(arm.x - origin.x); x < arm.x - origin.x + 90; x++) {
        const i = (y * heat.width + x) * 4;
        if (heat.data[i]! > 150 && heat.data[i + 1]! < 90 && heat.data[i + 2]! < 90) red++;
      }
    }
    expect(red).toBeGreaterThan(100);
    await mkdir(SCREENSHOTS, { recursive: true });
    await writeFile(join(SCREENSHOTS, 'rig-ui.png'), await page.screenshot());
    await page.click('label:has(input[value="problems"])');
    await expect(page.textContent('#look-note')).resolves.toMatch(/^(No weight problems found\.|[\d,]+ vertices look wrong)/);
    expect(Number(await dataset(page, 'problems'))).toBeGreaterThanOrEqual(0);
    await page.click('label:has(input[value="shaded"])');
    expect(await page.isVisible('#weight-legend')).toBe(false);
  });

  it('edits the skeleton (delete, drag, add, set parent, make root) with undo and redo', async () => {
    const { page } = browser;
    const joints = async () => Number(await dataset(page, 'joints'));
    // Delete with the Delete key; undo and redo with the keyboard.
    await page.selectOption('#joint-select', { label: 'hand_end_L' });
    await page.locator('#view').focus().catch(() => undefined);
    await page.keyboard.press('Delete');
    expect(await joints()).toBe(23);
    expect(await page.isVisible('#edit-pending')).toBe(true);
    expect(await page.isEnabled('#pose-z')).toBe(false);
    await page.keyboard.press('Control+z');
    expect(await joints()).toBe(24);
    await page.keyboard.press('Control+Shift+z');
    expect(await joints()).toBe(23);
    await page.keyboard.press('Control+z');
    expect(await page.isVisible('#edit-pending')).toBe(false);

    // Drag the head joint 40 px to the right: it follows the pointer; undo puts it back.
    const head = await jointOnPage(page, 'head');
    await page.mouse.move(head.x, head.y);
    await page.mouse.down();
    await page.mouse.move(head.x + 20, head.y, { steps: 4 });
    await page.mouse.move(head.x + 40, head.y, { steps: 4 });
    await page.mouse.up();
    const moved = await jointOnPage(page, 'head');
    expect(moved.x - head.x).toBeCloseTo(40, 0);
    expect(Math.abs(moved.y - head.y)).toBeLessThan(1);
    expect(await dataset(page, 'selected')).toBe('head');
    await page.click('#edit-undo');
    const back = await jointOnPage(page, 'head');
    expect(Math.hypot(back.x - head.x, back.y - head.y)).toBeLessThan(0.5);

    // Shift-click the belly: a joint appears inside the body under the pointer.
    const spine = await jointOnPage(page, 'spine');
    const at = { x: spine.x + 30, y: spine.y + 10 };
    await page.keyboard.down('Shift');
    await page.mouse.click(at.x, at.y);
    await page.keyboard.up('Shift');
    expect(await joints()).toBe(25);
    const added = await jointOnPage(page, 'joint');
    expect(Math.hypot(added.x - at.x, added.y - at.y)).toBeLessThan(2);

    // Set parent: hand_L now hangs from the head; then make the head the root.
    await page.selectOption('#joint-select', { label: 'hand_L' });
    await page.click('#joint-parent');
    expect(await page.isVisible('#view-hint')).toBe(true);
    const headNow = await jointOnPage(page, 'head');
    await page.mouse.click(headNow.x, headNow.y);
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo set parent (Ctrl+Z)');
    expect(await page.isVisible('#view-hint')).toBe(false);
    await page.selectOption('#joint-select', { label: 'head' });
    await page.click('#joint-root');
    expect(await page.textContent('#skeleton-summary')).toBe('25 joints · root head');

    // Undo the edits, newest first: the file's rig again, nothing pending.
    for (const label of ['make root', 'set parent', 'add joint']) {
      expect(await page.getAttribute('#edit-undo', 'title')).toBe(`Undo ${label} (Ctrl+Z)`);
      await page.click('#edit-undo');
    }
    expect(await page.textContent('#skeleton-summary')).toBe('24 joints · root hips');
    expect(await page.isVisible('#edit-pending')).toBe(false);
    await page.click('#edit-redo');
    expect(await joints()).toBe(25);
    await page.click('#edit-undo');
  });

  it('exports a GLB that validates and opens again with the same skeleton', async () => {
    const { page } = browser;
    const handBefore = await jointOnPage(page, 'hand_L');
    await page.selectOption('#joint-select', { label: 'forearm_L' });
    await page.fill('#pose-z', '45'); // a pose must not end up in the file
    await page.check('#export-clip');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-glb')]);
    expect(download.suggestedFilename()).toBe('humanoid_rigged.glb');
    const glb = await readFile((await download.path())!);
    const verdict = await validateGlb(glb);
    expect(verdict.messages.filter((m) => m.severity === 'error')).toEqual([]);
    await expect(page.textContent('#export-report')).resolves.toMatch(/glTF validator: 0 errors/);
    expect(JSON.parse((await dataset(page, 'exported'))!)).toMatchObject({ errors: 0 });

    const [text] = await Promise.all([page.waitForEvent('download'), page.click('#export-riginfo')]);
    expect(text.suggestedFilename()).toBe('humanoid_rig.txt');
    const rigInfo = await readFile((await text.path())!, 'utf8');
    expect(rigInfo.split('\n').filter((l) => l.startsWith('joints ')).length).toBe(24);

    const status = await openFile(page, 'humanoid_rigged.glb', glb);
    expect(status).toMatch(/already skinned/);
    expect(await page.isVisible('#skeleton-section')).toBe(false);
    await showFileRig(page);
    expect(await dataset(page, 'joints')).toBe('24');
    expect(await page.textContent('#skeleton-summary')).toBe('24 joints · root hips');
    // Same rest pose, same framing: the hand is drawn where it was.
    const handAfter = await jointOnPage(page, 'hand_L');
    expect(Math.hypot(handAfter.x - handBefore.x, handAfter.y - handBefore.y)).toBeLessThan(2);
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});

describe.skipIf(!existsSync(SAMPLE))('rigging requests, with stand-in workers', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  let stub: StubWorkerKind = 'chain';

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    await routeStubWorker(browser.page, () => stub);
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  async function freshPage(kind: StubWorkerKind): Promise<Page> {
    stub = kind;
    const { page } = browser;
    await page.goto(server.url);
    await waitForState(page, 'ready');
    return page;
  }

  it('shows progress per stage, and Cancel stops the request and leaves the page usable', async () => {
    const page = await freshPage('hang');
    await page.click('#rig-run');
    await page.waitForSelector('#rig-stages li[data-stage="joints"].is-active');
    expect(await page.getAttribute('#rig-stages li[data-stage="preprocess"]', 'class')).toContain('is-done');
    expect(await page.isVisible('#rig-run')).toBe(false);
    expect(await dataset(page, 'rig')).toBe('running');
    await page.click('#rig-cancel');
    await page.waitForFunction(() => document.body.dataset.rig === 'none');
    expect(await page.textContent('#rig-message')).toBe('Cancelled. Nothing was changed.');
    expect(await page.isVisible('#rig-run')).toBe(true);
    expect(await page.isVisible('#rig-cancel')).toBe(false);
    expect(await page.locator('#rig-stages li.is-active').count()).toBe(0);
    // Still usable: the file's own rig shows.
    await showFileRig(page);
    expect(await dataset(page, 'joints')).toBe('24');
  });

  it("shows a failed request's error, naming the stage", async () => {
    const page = await freshPage('fail');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'error');
    expect(await page.textContent('#rig-message')).toBe('Finding joints failed: no joint found: lower the density threshold');
    expect(await page.getAttribute('#rig-message', 'role')).toBe('alert');
    expect(await page.isEnabled('#rig-run')).toBe(true);
  });

  it('a fresh rig asks for the default density threshold until the slider leaves it', async () => {
    const page = await freshPage('chain');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    expect(await dataset(page, 'joints')).toBe('4'); // no explicit threshold: the stub adds no joint
    expect(await page.textContent('#threshold-value')).toMatch(/\(default\)$/);
    await page.fill('#threshold', '-3');
    await page.dispatchEvent('#threshold', 'change');
    await page.waitForFunction(() => document.body.dataset.joints === '5'); // explicit now
    expect(await page.textContent('#threshold-value')).not.toMatch(/default/);
  });

  it('rigs again when the up axis changes, and sends it with every fresh rig', async () => {
    const page = await freshPage('chain');
    await page.selectOption('#up-axis', '+z'); // nothing rigged yet: no request
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    expect(await dataset(page, 'joints')).toBe('6'); // 4, and 2 for an up axis other than +y
    await page.selectOption('#up-axis', '+y');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.body.dataset.joints === '4');
  });

  it('an up axis set for one model is cleared, saying so, when another model is loaded', async () => {
    const page = await freshPage('chain');
    await page.selectOption('#up-axis', '-y');
    await openFile(page, 'again.glb', await readFile(SAMPLE));
    expect(await page.inputValue('#up-axis')).toBe('+y');
    expect(await page.textContent('#rig-message')).toBe('The up axis is back to +y for this model (it was -y for the last one).');
    await openFile(page, 'third.glb', await readFile(SAMPLE)); // already +y: nothing to say
    expect(await page.isVisible('#rig-message')).toBe(false);
  });

  it('rigs, re-clusters from the level-of-detail slider, and updates the rig after an edit', async () => {
    const page = await freshPage('chain');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    expect(await dataset(page, 'joints')).toBe('4'); // 0.2 / the learnt h of 0.05
    expect(await page.isVisible('#rig-detail')).toBe(true);
    await expect(page.textContent('#bandwidth-value')).resolves.toBe('h = 0.050 (learnt)');
    expect(await page.locator('#rig-stages li.is-done').count()).toBe(4);

    await page.fill('#bandwidth', '0.1');
    await page.dispatchEvent('#bandwidth', 'change');
    await page.waitForFunction(() => document.body.dataset.joints === '2');
    expect(await page.isVisible('#edit-pending')).toBe(false);
    await page.click('#edit-undo'); // the re-cluster is undoable: the rig before it comes back, slider and all (rigUndo.test.ts)
    expect(await dataset(page, 'joints')).toBe('4');
    expect(await page.isVisible('#edit-pending')).toBe(false);
    await expect(page.textContent('#bandwidth-value')).resolves.toBe('h = 0.050 (learnt)');

    await page.selectOption('#joint-select', { label: 'joint_3' });
    await page.click('#joint-delete');
    expect(await page.isVisible('#edit-pending')).toBe(true);
    await page.click('#update-weights');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.body.dataset.joints === '3');
    expect(await page.isVisible('#edit-pending')).toBe(false);

    await page.selectOption('#joint-select', { label: 'joint_2' });
    await page.click('#joint-delete');
    await page.click('#update-reconnect');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.body.dataset.joints === '2');
    expect(await page.isVisible('#edit-pending')).toBe(false);
    expect(await page.isEnabled('#pose-z')).toBe(false); // nothing selected
  });
});

describe('rigging with the trained networks', () => {
  const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/{joint,bone,root,skin}.onnx are not trained yet)';
  let server: Awaited<ReturnType<typeof startDevServer>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it.skipIf(!HAVE_NETWORKS || !existsSync(SAMPLE))(`rigs the sample, shows a skeleton and exports a VRM once its author is given${reason}`, async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { page } = browser;
    await page.goto(server.url);
    await waitForState(page, 'ready');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig !== 'running', undefined, { timeout: 170_000 });
    expect(await page.textContent('#rig-message')).toBe('');
    expect(await dataset(page, 'rig')).toBe('ready');
    expect(Number(await dataset(page, 'joints'))).toBeGreaterThan(2);
    expect(countColor(await viewShot(page), JOINT_RGB)).toBeGreaterThan(100);

    // The VRM export asks for its required author where the user pressed, instead of doing nothing.
    const avatar = '#avatar-section';
    await page.click(`${avatar} >> text="Make avatar"`);
    await page.click(`${avatar} >> text="VRM"`);
    const report = page.locator(`${avatar} .avatar-report`);
    await report.waitFor({ state: 'visible' });
    expect(await report.textContent()).toMatch(/must name its author/);
    expect(await report.getAttribute('data-kind')).toBe('error');
    const author = page.locator(`${avatar} input[placeholder="author"]`);
    expect(await author.getAttribute('aria-invalid')).toBe('true');
    expect(await author.evaluate((e) => e === document.activeElement)).toBe(true);
    expect(await dataset(page, 'avatarExported')).toBeUndefined();
    await author.fill('Test Author');
    expect(await author.getAttribute('aria-invalid')).toBeNull();
    await page.click(`${avatar} >> text="VRM"`);
    await page.waitForFunction(() => document.body.dataset.avatarExported !== undefined, undefined, { timeout: 60_000 });
    expect(JSON.parse((await dataset(page, 'avatarExported'))!)).toMatchObject({ profile: 'vrm', errors: 0 });
    expect(await report.getAttribute('data-kind')).toBe('info');

    // Every button's label fits, at 1280 x 800 and on a phone.
    const clipped = () => page.evaluate(() => [...document.querySelectorAll<HTMLElement>('aside button, #avatar-section button')]
      .filter((b) => b.offsetParent !== null && b.scrollWidth > b.clientWidth + 1).map((b) => b.textContent?.trim()));
    expect(await clipped()).toEqual([]);
    await page.setViewportSize({ width: 390, height: 844 });
    expect(await clipped()).toEqual([]);
    // ... and on the phone nothing of the page lies past the screen's right edge.
    expect(await page.evaluate(() => Math.max(...[...document.querySelectorAll('header, .workspace, #rig-panel, #view')]
      .map((e) => e.getBoundingClientRect().right)))).toBeLessThanOrEqual(390);
  }, 240_000);
});
