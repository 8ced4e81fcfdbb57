// The viewer page in headless Chromium: cross-origin isolation, the sample drawn on open, a model
// opened through the file picker, a broken file dropped (error shown, previous model kept), and
// the built site working from a sub-path of a plain static host.
import { existsSync } from 'node:fs';
import { mkdir, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { redBox, toGlb } from '../fixtures/testModels.ts';
import {
  REPO_ROOT, buildSite, countChanged, countReddish, countUnlike, decodePng, launchBrowser, startDevServer, startStaticServer,
  waitForState,
} from './harness.ts';

const BACKGROUND: [number, number, number] = [0x1d, 0x21, 0x28];
const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const SCREENSHOTS = join(REPO_ROOT, 'test-results');

/** Until the real sample exists, the page is handed a generated stand-in (never written to disk). */
async function serveStandInSampleIfMissing(page: Page): Promise<void> {
  if (existsSync(SAMPLE)) return;
  const glb = Buffer.from(await toGlb(redBox('StandIn')));
  await page.route('**/samples/humanoid.glb', (route) =>
    route.fulfill({ body: glb, contentType: 'model/gltf-binary', headers: { 'Cross-Origin-Resource-Policy': 'same-origin' } }),
  );
}

async function viewShot(page: Page) {
  return decodePng(await page.locator('#view').screenshot());
}

describe('viewer page (dev server)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser();
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await serveStandInSampleIfMissing(browser.page);
    await browser.page.goto(server.url);
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('is cross-origin isolated', async () => {
    expect(await browser.page.evaluate(() => crossOriginIsolated)).toBe(true);
    expect(await browser.page.evaluate(() => typeof SharedArrayBuffer)).toBe('function');
  });

  let sampleShot: ReturnType<typeof decodePng>;

  it('opens on the sample character and draws it', async () => {
    const { page } = browser;
    const status = await waitForState(page, 'ready');
    expect(status).toMatch(/^humanoid\.glb · \d+ mesh(es)? · [\d,]+ vertices · [\d,]+ triangles/);
    expect(await page.evaluate(() => document.body.dataset.model)).toBe('humanoid.glb');
    expect(await page.title()).toMatch(/RigNet/);
    await expect(page.locator('.product').textContent()).resolves.toMatch(/RigNet/);
    sampleShot = await viewShot(page);
    await mkdir(SCREENSHOTS, { recursive: true });
    await writeFile(join(SCREENSHOTS, 'viewer-sample.png'), await page.screenshot());
    const window = Math.round(sampleShot.width * 0.5) * Math.round(sampleShot.height * 0.5);
    // A framed character covers a good share of the centre; the faint grid alone would not count.
    expect(countUnlike(sampleShot, BACKGROUND, 90)).toBeGreaterThan(window * 0.05);
  });

  it('opens a file chosen with the file picker, replacing the sample', async () => {
    const { page } = browser;
    const glb = Buffer.from(await toGlb(redBox()));
    await page.setInputFiles('#file-input', { name: 'red-box.glb', mimeType: 'model/gltf-binary', buffer: glb });
    await page.waitForFunction(() => document.body.dataset.model === 'red-box.glb', undefined, { timeout: 60_000 });
    expect(await waitForState(page, 'ready')).toBe('red-box.glb · 1 mesh · 24 vertices · 12 triangles');
    const shot = await viewShot(page);
    const window = Math.round(shot.width * 0.5) * Math.round(shot.height * 0.5);
    expect(countReddish(shot)).toBeGreaterThan(window * 0.2); // the framed box fills the centre
    expect(countReddish(sampleShot)).toBeLessThan(countReddish(shot) / 4);
    expect(countChanged(sampleShot, shot)).toBeGreaterThan(window * 0.1);
  });

  it('shows the error for a broken file dropped on the page, and keeps the previous model', async () => {
    const { page } = browser;
    const before = await viewShot(page);
    const dataTransfer = await page.evaluateHandle(() => {
      const dt = new DataTransfer();
      dt.items.add(new File([new TextEncoder().encode('definitely not a model')], 'broken.glb'));
      return dt;
    });
    await page.dispatchEvent('body', 'dragenter', { dataTransfer });
    expect(await page.isVisible('#drop-hint')).toBe(true);
    await page.dispatchEvent('body', 'drop', { dataTransfer });
    const status = await waitForState(page, 'error');
    expect(status).toBe('broken.glb: not a valid glTF (no glTF header) (still showing the previous model)');
    expect(await page.getAttribute('#status', 'role')).toBe('alert');
    expect(await page.isVisible('#drop-hint')).toBe(false);
    expect(await page.evaluate(() => document.body.dataset.model)).toBe('red-box.glb');
    // Still drawn, and still interactive: a drag orbits the camera and the frame changes.
    const after = await viewShot(page);
    expect(countReddish(after)).toBeGreaterThan(countReddish(before) * 0.9);
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 150, box.y + box.height / 2 + 40, { steps: 8 });
    await page.mouse.up();
    await page.waitForTimeout(500);
    expect(countChanged(after, await viewShot(page))).toBeGreaterThan(1000);
  });

  it('opens the About dialog', async () => {
    const { page } = browser;
    await page.click('#about-link');
    expect(await page.isVisible('#about')).toBe(true);
    await expect(page.locator('#about').textContent()).resolves.toMatch(/SIGGRAPH 2020/);
    await page.click('#about button');
    expect(await page.isVisible('#about')).toBe(false);
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});

describe('built site on a static host, under a sub-path', () => {
  let site: Awaited<ReturnType<typeof buildSite>> | undefined;
  let server: Awaited<ReturnType<typeof startStaticServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;

  beforeAll(async () => {
    site = await buildSite();
    server = await startStaticServer(site.dir, '/some/sub/path/');
    browser = await launchBrowser();
    await serveStandInSampleIfMissing(browser.page);
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
    await site?.remove();
  });

  it('loads and draws the sample', async () => {
    const { page } = browser;
    await page.goto(server.url);
    expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
    expect(await waitForState(page, 'ready')).toMatch(/^humanoid\.glb · /);
    const shot = await viewShot(page);
    const window = Math.round(shot.width * 0.5) * Math.round(shot.height * 0.5);
    expect(countUnlike(shot, BACKGROUND, 90)).toBeGreaterThan(window * 0.05);
  });
});
