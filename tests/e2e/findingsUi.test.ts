// The skeleton's findings in the app, in headless Chromium at 1280x800, with a stand-in worker
// whose rigs come with known findings (stubRigWorker.ts, 'flagged'): the count shows in every look,
// the list and the cyan joints in the Problems look (all of them, or one finding's when it is
// hovered), a set-parent fix changes the parent and undo restores it, and a re-detect fix rigs
// with fewer joints, whose own findings replace the list.
import { existsSync } from 'node:fs';
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import type { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset, jointOnPage, viewOrigin, viewShot } from './rigPage.ts';
import { routeStubWorker } from './stubRigWorker.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const SCREENSHOTS = join(REPO_ROOT, 'test-results');
type RGB = [number, number, number];
// skeletonOverlay.ts: FLAGGED_COLOR, JOINT_COLOR (unlit, drawn on top: they reach the screen as is).
const FLAGGED_RGB: RGB = [0x2e, 0xe6, 0xff];
const JOINT_RGB: RGB = [0xff, 0xb0, 0x3a];

interface Workspace {
  parentOf(name: string): string | null;
}

const parentOf = (page: Page, name: string) =>
  page.evaluate((n) => (window as unknown as { rignetWorkspace: Workspace }).rignetWorkspace.parentOf(n), name);

/** Whether the pixel at joint `name`'s centre is of colour `rgb`. */
async function jointIs(page: Page, name: string, rgb: RGB): Promise<boolean> {
  await page.waitForTimeout(100);  // the next frame drawn
  const [shot, at, origin] = [await viewShot(page), await jointOnPage(page, name), await viewOrigin(page)];
  return pixelIs(shot, Math.round(at.x - origin.x), Math.round(at.y - origin.y), rgb);
}

function pixelIs(image: PNG, x: number, y: number, rgb: RGB, tolerance = 45): boolean {
  const i = (y * image.width + x) * 4;
  return Math.abs(image.data[i]! - rgb[0]) + Math.abs(image.data[i + 1]! - rgb[1]) + Math.abs(image.data[i + 2]! - rgb[2]) <= tolerance;
}

const items = (page: Page) => page.locator('#findings-list li.finding');

describe.skipIf(!existsSync(SAMPLE))('the skeleton findings, with a stand-in worker', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await routeStubWorker(browser.page, () => 'flagged');
    await browser.page.goto(server.url);
    await waitForState(browser.page, 'ready');
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it("says how many problems the rig's skeleton has, whatever the look", async () => {
    const { page } = browser;
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    expect(await dataset(page, 'joints')).toBe('4');
    expect(await dataset(page, 'findings')).toBe('3');
    expect(await page.textContent('#findings-summary')).toBe('3 problems with the skeleton');
    expect(await page.isVisible('#findings-show')).toBe(true);
    expect(await page.isVisible('#findings-list')).toBe(false);
    // Not in the Problems look: nothing flagged in the view.
    expect(await jointIs(page, 'joint_3', JOINT_RGB)).toBe(true);
  });

  it('lists the findings in plain words in the Problems look, with a fix where there is one', async () => {
    const { page } = browser;
    await page.click('#findings-show');
    expect(await page.isChecked('input[name="look"][value="problems"]')).toBe(true);
    expect(await page.isVisible('#findings-show')).toBe(false);
    expect(await items(page).count()).toBe(3);
    expect(await items(page).locator('.finding-words').allTextContents()).toEqual([
      'The bone joint_2 -> joint_3 runs past joint_1: joint_3 probably belongs under joint_1.',
      'The joints joint_1 and joint_2 were found twice.',
      'The joint joint_0 is off the centre of the body.',
    ]);
    expect(await items(page).locator('.finding-fix').allTextContents()).toEqual(['Hang joint_3 from joint_1', 'Find fewer joints']);
    // Usable at 1280x800: the list and its buttons are inside the panel, nothing needs a wider window.
    const panel = (await page.locator('#rig-panel').boundingBox())!;
    for (const box of await Promise.all((await items(page).all()).map((item) => item.boundingBox()))) {
      expect(box!.x).toBeGreaterThanOrEqual(panel.x);
      expect(box!.x + box!.width).toBeLessThanOrEqual(panel.x + panel.width);
    }
    await mkdir(SCREENSHOTS, { recursive: true });
    await writeFile(join(SCREENSHOTS, 'findings-ui.png'), await page.screenshot());
  });

  it("flags every finding's joints in the view, and only one finding's while it is hovered", async () => {
    const { page } = browser;
    await page.mouse.move(0, 0);
    for (const name of ['joint_0', 'joint_1', 'joint_2', 'joint_3']) expect(await jointIs(page, name, FLAGGED_RGB)).toBe(true);
    await items(page).nth(1).hover();  // joint_1 and joint_2, found twice
    expect(await jointIs(page, 'joint_1', FLAGGED_RGB)).toBe(true);
    expect(await jointIs(page, 'joint_3', JOINT_RGB)).toBe(true);
    // Picked with a click, it stays narrowed after the pointer leaves; a second click lets go.
    await items(page).nth(1).locator('.finding-words').click();
    await page.mouse.move(0, 0);
    expect(await jointIs(page, 'joint_3', JOINT_RGB)).toBe(true);
    await items(page).nth(1).locator('.finding-words').click();
    await page.mouse.move(0, 0);
    expect(await jointIs(page, 'joint_3', FLAGGED_RGB)).toBe(true);
  });

  it("a set-parent fix changes the parent as Set parent does, and undo restores it", async () => {
    const { page } = browser;
    expect(await parentOf(page, 'joint_3')).toBe('joint_2');
    const fix = items(page).nth(0).locator('.finding-fix');
    await fix.click();
    expect(await parentOf(page, 'joint_3')).toBe('joint_1');
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo set parent (Ctrl+Z)');
    expect(await page.isVisible('#edit-pending')).toBe(true);
    // The rig's findings stay listed, this one's fix done, until the rig is updated.
    expect(await fix.isDisabled()).toBe(true);
    expect(await fix.getAttribute('class')).toContain('is-done');
    expect(await page.isVisible('#findings-note')).toBe(true);
    await page.click('#edit-undo');
    expect(await parentOf(page, 'joint_3')).toBe('joint_2');
    expect(await page.isVisible('#edit-pending')).toBe(false);
    expect(await fix.isEnabled()).toBe(true);
  });

  it("a fix's new rig brings its own findings: updated weights after the fix, then fewer joints", async () => {
    const { page } = browser;
    await items(page).nth(0).locator('.finding-fix').click();
    await page.click('#update-weights');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.body.dataset.findings === '2');
    expect(await items(page).locator('.finding-fix').allTextContents()).toEqual(['Find fewer joints']);
    expect(await page.isVisible('#findings-note')).toBe(false);

    await items(page).nth(0).locator('.finding-fix').click();  // one level of detail lower
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.body.dataset.joints === '3');
    await expect(page.textContent('#bandwidth-value')).resolves.toBe('h = 0.063');
    expect(await dataset(page, 'findings')).toBe('1');
    expect(await page.textContent('#findings-summary')).toBe('1 problem with the skeleton');
    expect(await items(page).locator('.finding-words').allTextContents()).toEqual(['The joint joint_0 is off the centre of the body.']);
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo re-detect joints (Ctrl+Z)');
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});
