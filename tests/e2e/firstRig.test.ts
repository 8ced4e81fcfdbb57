// The first rig after navigation, on the built site served statically: the build carries one copy
// of each wasm; the page starts its worker loading the core and the networks when it opens, before
// any click; and the first rig's status gives the time from the click to the rig shown, with the
// wait for the networks as a "Loading networks" line of its own when the click came before they
// were ready.
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { readdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, buildSite, launchBrowser, startStaticServer, waitForState } from './harness.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f)) && existsSync(SAMPLE);
const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/{joint,bone,root,skin}.onnx or the sample are missing)';
/** The status line rounds to a tenth of a second. */
const ROUNDING_S = 0.05;

/** Runs in the page before its scripts: when "Rig the model" was clicked and when the rig came
 * back (data-rig 'ready'), on the page's clock. A string: the test's loader would add helpers to a
 * function's source that the page does not have. */
const RECORD_CLICK_AND_RIG = `
  window.rigTimes = {};
  document.addEventListener('click', (e) => { if (e.target.closest('#rig-run')) window.rigTimes.click = performance.now(); }, { capture: true });
  new MutationObserver(() => {
    if (document.body.dataset.rig === 'ready' && window.rigTimes.ready === undefined) window.rigTimes.ready = performance.now();
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-rig'] });
`;

async function wasmFiles(dir: string): Promise<{ name: string; size: number; hash: string }[]> {
  const entries = await readdir(dir, { recursive: true, withFileTypes: true });
  return Promise.all(entries.filter((e) => e.isFile() && e.name.endsWith('.wasm')).map(async (e) => {
    const bytes = await readFile(join(e.parentPath, e.name));
    return { name: join(e.parentPath, e.name).slice(dir.length + 1), size: bytes.length, hash: createHash('sha256').update(bytes).digest('hex') };
  }));
}

/** Rigs the model shown and returns the status line, the stage list's load line (null when hidden)
 * and the click-to-rig time the page's clock saw. */
async function rigAndTime(page: Page): Promise<{ status: string; loadLine: string | null; wallS: number }> {
  await page.click('#rig-run');
  await page.waitForFunction(() => document.body.dataset.rig !== 'running' && document.body.dataset.rig !== 'none', undefined, { timeout: 170_000 });
  expect(await page.evaluate(() => document.body.dataset.rig)).toBe('ready');
  const { click, ready } = await page.evaluate(() => (window as unknown as { rigTimes: { click: number; ready: number } }).rigTimes);
  const load = page.locator('#rig-stages li[data-stage="load"]');
  return {
    status: (await page.textContent('#status')) ?? '',
    loadLine: (await load.isVisible()) ? (await load.textContent()) ?? '' : null,
    wallS: (ready - click) / 1000,
  };
}

/** The total the status line gives ("Rigged: 22 joints in 3.4 s ..."), in seconds. */
function statusTotal(status: string): number {
  const m = /^Rigged: \d+ joints in ([\d.]+) s\b/.exec(status);
  if (!m) throw new Error(`no total in the status line: ${status}`);
  return Number(m[1]);
}

describe('the first rig on the built site', () => {
  let site: Awaited<ReturnType<typeof buildSite>> | undefined;
  let server: Awaited<ReturnType<typeof startStaticServer>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    site = await buildSite();
    server = await startStaticServer(site.dir, '/site/');
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
    await site?.remove();
  });

  it('holds one copy of each wasm (onnxruntime\'s only where the worker imports it by URL)', async () => {
    const files = await wasmFiles(site!.dir);
    expect(files.map((f) => f.name).sort()).toEqual([
      expect.stringMatching(/^assets\/ort-wasm-simd-threaded-[\w-]+\.wasm$/), expect.stringMatching(/^assets\/rignet_core-[\w-]+\.wasm$/)]);
    expect(new Set(files.map((f) => f.hash)).size).toBe(files.length);
    expect(new Set(files.map((f) => f.size)).size).toBe(files.length);
  });

  it.skipIf(!HAVE_NETWORKS)(`loads the networks when the page opens, before any click; a rig then does not wait for them${reason}`, async () => {
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { context, page } = browser;
    page.on('pageerror', (e) => pageErrors.push(e.message));
    const requested: string[] = [];
    context.on('request', (r) => requested.push(new URL(r.url()).pathname));
    await page.addInitScript(RECORD_CLICK_AND_RIG);
    await page.goto(server!.url);
    await waitForState(page, 'ready');
    await page.waitForFunction(() => document.body.dataset.networks === 'ready', undefined, { timeout: 120_000 });
    // No click yet: the page asked for the core, onnxruntime and the four networks by itself.
    expect(await page.evaluate(() => (window as unknown as { rigTimes: { click?: number } }).rigTimes.click)).toBeUndefined();
    for (const file of ['joint', 'bone', 'root', 'skin']) expect(requested.some((p) => p.includes(file)), file).toBe(true);
    expect(requested.some((p) => /ort-wasm-simd-threaded-[\w-]+\.wasm$/.test(p))).toBe(true);
    expect(requested.some((p) => /rignet_core-[\w-]+\.wasm$/.test(p))).toBe(true);

    const { status, loadLine, wallS } = await rigAndTime(page);
    expect(loadLine).toBeNull();
    expect(status).not.toMatch(/loading the networks/);
    expect(statusTotal(status)).toBeGreaterThanOrEqual(wallS - ROUNDING_S - 0.02);
    expect(statusTotal(status)).toBeLessThan(wallS + 0.5);
    await browser.close();
    browser = undefined;
  }, 200_000);

  it.skipIf(!HAVE_NETWORKS)(`a click before the networks are ready waits for that load, and its status counts the wait${reason}`, async () => {
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { context, page } = browser;
    page.on('pageerror', (e) => pageErrors.push(e.message));
    // The networks arrive late (a slow connection): the click surely comes first.
    await context.route('**/*.onnx', async (route) => {
      await new Promise((resolve) => setTimeout(resolve, 1500));
      await route.continue();
    });
    const onnxRequests: string[] = [];
    context.on('request', (r) => { if (r.url().endsWith('.onnx')) onnxRequests.push(r.url()); });
    await page.addInitScript(RECORD_CLICK_AND_RIG);
    await page.goto(server!.url);
    await waitForState(page, 'ready');
    expect(await page.evaluate(() => document.body.dataset.networks)).not.toBe('ready');

    const { status, loadLine, wallS } = await rigAndTime(page);
    // One load: the four networks were asked for once, by the warm-up, and the rig waited for it.
    expect(onnxRequests.length).toBe(4);
    const load = /^Rigged: \d+ joints in [\d.]+ s \(([\d.]+) s of it loading the networks\)\./.exec(status);
    expect(load, status).not.toBeNull();
    expect(Number(load![1])).toBeGreaterThan(0.5);
    expect(loadLine).toMatch(/^Loading networks\d+(\.\d)? s$/);
    expect(statusTotal(status)).toBeGreaterThanOrEqual(wallS - ROUNDING_S - 0.02);
    expect(statusTotal(status)).toBeLessThan(wallS + 0.5);
    // The stages' own lines stay, after the load's.
    expect(await page.locator('#rig-stages li.is-done').count()).toBe(5);
  }, 200_000);

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});
