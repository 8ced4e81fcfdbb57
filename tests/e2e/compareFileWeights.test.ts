// "Compare with the file's weights" in headless Chromium on the sample character, which comes with
// its own skeleton and weights: with the file's rig shown the section offers to compute our
// weights for that skeleton (the real worker and skin network); once they are shown, at rest the
// two surfaces agree, posed they part by a finite, non-zero share of the height, the vertices that
// differ most are marked in magenta, and the toggle switches the drawn mesh between our weights
// and the file's in the same pose (the view changes, and back again).
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import type { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, countChanged, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset, viewShot } from './rigPage.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const SKIN_NET = join(REPO_ROOT, 'models/onnx/skin.onnx');
// view/weightComparison.ts: MARK_COLOR (unlit points drawn on top).
const MARK_RGB = [0xff, 0x3d, 0xf2];

function countMarks(image: PNG): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    if (MARK_RGB.reduce((d, c, k) => d + Math.abs(image.data[i + k]! - c), 0) <= 45) count++;
  }
  return count;
}

/** The worst distance the page shows, in % of the height. */
async function shownWorst(page: Page): Promise<number> {
  const text = (await page.textContent('#compare-distance')) ?? '';
  const match = /^Worst vertex apart in this pose: ([\d.]+)% of the model's height/.exec(text);
  if (!match) throw new Error(`no distance in "${text}"`);
  return Number(match[1]);
}

describe.skipIf(!existsSync(SAMPLE) || !existsSync(SKIN_NET))("compare our weights with the file's (sample character, dev server)", () => {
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

  it("offers our weights for the file's skeleton, and computes them", async () => {
    const { page } = browser;
    expect(await page.isVisible('#compare-section')).toBe(false);
    await page.click('#rig-file');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 30_000 });
    expect(await page.isVisible('#compare-section')).toBe(true);
    expect(await page.isVisible('#compare-choice')).toBe(false);

    await page.click('#compare-reskin');
    await page.waitForFunction(() => document.body.dataset.compare === 'ours', undefined, { timeout: 150_000 });
    expect(await dataset(page, 'rig')).toBe('ready');
    expect(await page.isVisible('#compare-reskin')).toBe(false);
    expect(await page.isVisible('#compare-choice')).toBe(true);
    // At rest both weights give the rest mesh.
    expect(await shownWorst(page)).toBe(0);
  });

  it('posed, shows a finite distance, marks the vertices that differ most, and toggles the views', async () => {
    const { page } = browser;
    await page.selectOption('#joint-select', { label: 'spine' });
    await page.evaluate(() => {
      const input = document.querySelector<HTMLInputElement>('#pose-z')!;
      input.value = '50';
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.selectOption('#joint-select', { value: '' });
    await expect.poll(() => shownWorst(page), { timeout: 10_000 }).toBeGreaterThan(0);
    const worst = await shownWorst(page);
    expect(Number.isFinite(worst)).toBe(true);
    expect(worst).toBeLessThan(100);
    expect(Number(await dataset(page, 'compareWorst'))).toBeCloseTo(worst, 2);
    const ours = await viewShot(page);
    expect(countMarks(ours)).toBeGreaterThan(0);

    await page.locator('#compare-choice span', { hasText: "The file's" }).click();
    expect(await dataset(page, 'compare')).toBe('file');
    const theirs = await viewShot(page);
    expect(countChanged(ours, theirs)).toBeGreaterThan(50);
    // The same pose measured the same whichever surface is drawn.
    expect(await shownWorst(page)).toBe(worst);

    await page.locator('#compare-choice span', { hasText: 'Ours' }).click();
    expect(await dataset(page, 'compare')).toBe('ours');
    expect(countChanged(ours, await viewShot(page))).toBeLessThan(20);
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});
