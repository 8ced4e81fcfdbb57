/**
 * The README's screenshots, taken from the real app: the production build (vite build) served
 * statically, headless Chromium, the built-in sample rigged by the networks in the app's worker,
 * exactly as a visitor does it (the page opens on the sample, "Rig the model" is clicked, the rig
 * drawn). One at a desktop size and one at a phone's.
 *   npx tsx scripts/screenshots.ts [--out docs/screenshots]
 * Writes rig-ui.png (1280 x 800) and rig-ui-phone.png (390 x 844). Chromium is /usr/bin/chromium
 * ($CHROMIUM_PATH), never downloaded.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildSite, launchBrowser, startStaticServer, waitForState } from '../tests/e2e/harness.ts';

const REPO = fileURLToPath(new URL('..', import.meta.url));
const i = process.argv.indexOf('--out');
const out = i > 0 ? process.argv[i + 1]! : join(REPO, 'docs/screenshots');
const SHOTS = [
  { file: 'rig-ui.png', viewport: { width: 1280, height: 800 } },
  { file: 'rig-ui-phone.png', viewport: { width: 390, height: 844 } },
];

mkdirSync(out, { recursive: true });
const site = await buildSite();
const server = await startStaticServer(site.dir, '/');
try {
  for (const { file, viewport } of SHOTS) {
    const browser = await launchBrowser(viewport);
    try {
      const { page } = browser;
      page.on('pageerror', (e) => console.error(`screenshots: the page said: ${e.message}`));
      await page.goto(server.url);
      await waitForState(page, 'ready', 120_000);
      await page.click('#rig-run');
      await page.waitForFunction(() => document.body.dataset.rig === 'ready' || document.body.dataset.rig === 'error', undefined, { timeout: 240_000 });
      const rig = await page.evaluate(() => document.body.dataset.rig);
      if (rig !== 'ready') throw new Error(`screenshots: rigging the sample failed: ${await page.textContent('#status')}`);
      // Two frames: the rig put in the view has been drawn.
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      await page.screenshot({ path: join(out, file) });
      console.log(`${join(out, file)}: ${viewport.width} x ${viewport.height}, ${await page.evaluate(() => document.body.dataset.joints)} joints`);
    } finally {
      await browser.close();
    }
  }
} finally {
  await server.close();
  await site.remove();
}
