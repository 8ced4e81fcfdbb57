// The embedding example (web/embed.html) in headless Chromium: <rignet-viewer src=... auto-rig>
// loads the sample and rigs it with the real networks in its worker; the page's script hears
// rignet-rigged and shows the joint count; the element's canvas shows the model and its
// skeleton; exportGlb() called from the page returns a GLB.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, countUnlike, decodePng, launchBrowser, startDevServer } from './harness.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f)) && existsSync(SAMPLE);
const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/{joint,bone,root,skin}.onnx or the sample are missing)';
// viewer.ts BACKGROUND, skeletonOverlay.ts JOINT_COLOR (unlit, drawn on top).
const BACKGROUND: [number, number, number] = [0x1d, 0x21, 0x28];
const JOINT_RGB: [number, number, number] = [0xff, 0xb0, 0x3a];
const GLTF_MAGIC = 0x46546c67;

describe('embedding: <rignet-viewer> and the ES-module API', () => {
  let server: Awaited<ReturnType<typeof startDevServer>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it.skipIf(!HAVE_NETWORKS)(`auto-rigs the sample, shows it and exports a GLB${reason}`, async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1000, height: 900 });
    const { page } = browser;
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${server.url}embed.html`);

    // The page's script sets data-joints on rignet-rigged, data-error on rignet-error.
    await page.waitForFunction(() => document.body.dataset.joints || document.body.dataset.error, undefined, { timeout: 230_000 });
    expect(await page.textContent('#error')).toBe('');
    expect(errors).toEqual([]);
    const joints = Number(await page.textContent('#joints'));
    expect(joints).toBeGreaterThan(2);
    expect(await page.evaluate(() => document.querySelector('rignet-viewer')!.result?.skeleton.parents.length)).toBe(joints);

    // The canvas inside the shadow root draws the model (not just the background) and the joints.
    const view = page.locator('rignet-viewer');
    expect(await view.evaluate((el) => el.shadowRoot!.querySelectorAll('canvas').length)).toBe(1);
    const shot = decodePng(await view.screenshot());
    const window = (shot.width * shot.height) / 4;
    expect(countUnlike(shot, BACKGROUND, 90)).toBeGreaterThan(window * 0.05);
    let jointPixels = 0;
    for (let i = 0; i < shot.data.length; i += 4) {
      const d = Math.abs(shot.data[i]! - JOINT_RGB[0]) + Math.abs(shot.data[i + 1]! - JOINT_RGB[1]) + Math.abs(shot.data[i + 2]! - JOINT_RGB[2]);
      if (d <= 45) jointPixels++;
    }
    expect(jointPixels).toBeGreaterThan(50);

    // exportGlb() from the page: a GLB header (magic, version 2, length = the bytes returned).
    const header = await page.evaluate(async () => {
      const glb = await document.querySelector('rignet-viewer')!.exportGlb();
      const words = new DataView(glb);
      return { magic: words.getUint32(0, true), version: words.getUint32(4, true), length: words.getUint32(8, true), bytes: glb.byteLength };
    });
    expect(header.magic).toBe(GLTF_MAGIC);
    expect(header.version).toBe(2);
    expect(header.length).toBe(header.bytes);
  }, 240_000);
});
