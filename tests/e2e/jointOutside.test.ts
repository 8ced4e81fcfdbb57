// A joint dragged out of the body is marked while it is out, in headless Chromium on the sample
// character's own rig: during the drag the joint turns the warning red and the panel names it
// ("spine is outside the body"); dragged back inside, both go. After a drag ends outside,
// Re-connect warns first and only a second press sends the request (a stand-in worker that never
// answers, so the request is seen starting and nothing else runs).
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState, type Point } from './harness.ts';
import { dataset, jointOnPage, viewOrigin, viewShot } from './rigPage.ts';
import { routeStubWorker } from './stubRigWorker.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
// skeletonOverlay.ts: OUTSIDE_COLOR (unlit, drawn on top: it reaches the screen as is).
const OUTSIDE_RGB = [0xff, 0x2a, 0x2a];

/** Whether the pixel of the 3D view under page point `p` is the warning red. */
async function redAt(page: Page, p: Point): Promise<boolean> {
  const shot = await viewShot(page);
  const origin = await viewOrigin(page);
  const i = (Math.round(p.y - origin.y) * shot.width + Math.round(p.x - origin.x)) * 4;
  return OUTSIDE_RGB.reduce((d, c, k) => d + Math.abs(shot.data[i + k]! - c), 0) <= 45;
}

const note = (page: Page) => page.locator('#joint-outside');

describe.skipIf(!existsSync(SAMPLE))('a joint dragged out of the body is marked (sample character, dev server)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await routeStubWorker(browser.page, () => 'hang');
    await browser.page.goto(server.url);
    await waitForState(browser.page, 'ready');
    await browser.page.click('#rig-file');
    await browser.page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 30_000 });
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('marks the joint while it is dragged outside and clears the mark when it comes back inside', async () => {
    const { page } = browser;
    const start = await jointOnPage(page, 'spine');
    expect(await note(page).isVisible()).toBe(false);
    expect(await redAt(page, start)).toBe(false);

    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    // Far to the side of the torso, in the empty space beside the character.
    await page.mouse.move(start.x + 150, start.y, { steps: 8 });
    await page.mouse.move(start.x + 300, start.y, { steps: 8 });
    await expect.poll(() => note(page).textContent()).toBe('spine is outside the body.');
    const out = await jointOnPage(page, 'spine');
    expect(out.x - start.x).toBeGreaterThan(250);
    expect(await redAt(page, out)).toBe(true);

    // Back where it was, still held: inside again.
    await page.mouse.move(start.x + 150, start.y, { steps: 8 });
    await page.mouse.move(start.x, start.y, { steps: 8 });
    await expect.poll(() => note(page).isVisible()).toBe(false);
    expect(await redAt(page, await jointOnPage(page, 'spine'))).toBe(false);
    await page.mouse.up();
    expect(await note(page).isVisible()).toBe(false);
    await page.click('#edit-undo');
  });

  it('after a drag ends outside, Re-connect warns first and goes ahead on the second press', async () => {
    const { page } = browser;
    const start = await jointOnPage(page, 'spine');
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 300, start.y, { steps: 12 });
    await page.mouse.up();
    expect(await note(page).textContent()).toBe('spine is outside the body.');
    expect(await redAt(page, await jointOnPage(page, 'spine'))).toBe(true);

    await page.click('#update-reconnect');
    expect(await note(page).textContent()).toBe(
      'spine is outside the body: Re-connect would draw bones across the body to it. Move it back inside, or press Re-connect again to go ahead.');
    expect(await dataset(page, 'rig')).toBe('ready');

    await page.click('#update-reconnect');
    await page.waitForFunction(() => document.body.dataset.rig === 'running');
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});
