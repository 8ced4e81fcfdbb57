// "No file leaves the page", enforced (issue #23): the built site ships its Content-Security-
// Policy (web/build/contentSecurityPolicy.ts) in both pages, and rigs and exports with it on and nothing
// refused; files that name outside URLs (https://, //host, file:///, ../../) are opened, rigged,
// edited and exported, and no page or worker requests anything but the site's own files, blob:
// and data:. One build, one browser; every request in the context (workers' included) is seen.
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openModelFiles } from '../../web/src/cli/modelFiles.ts';
import { CONTENT_SECURITY_POLICY } from '../../web/build/contentSecurityPolicy.ts';
import { OUTSIDE_URIS, fbxFile, gltfFile, objDrop, tinyPng, type DroppedFile } from '../fixtures/externalReferences.ts';
import { REPO_ROOT, buildSite, launchBrowser, startStaticServer, waitForState } from './harness.ts';
import { dataset } from './rigPage.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const NETWORKS = ['joint', 'bone', 'root', 'skin'].map((n) => join(REPO_ROOT, `models/onnx/${n}.onnx`));
const HAVE_NETWORKS = NETWORKS.every((f) => existsSync(f)) && existsSync(SAMPLE);
const reason = HAVE_NETWORKS ? '' : ' (skipped: models/onnx/{joint,bone,root,skin}.onnx or the sample are missing)';
const BASE = '/rignet/app/';
// The marker the init script logs for each securitypolicyviolation event.
const VIOLATION = 'securitypolicyviolation';

/** The policy of a built page's <meta http-equiv>, and whether it comes before every script and style. */
function metaPolicy(html: string): { policy: string | undefined; first: boolean } {
  const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]*)"\s*\/?>/.exec(html);
  const head = html.slice(0, html.indexOf('</head>'));
  const firstLoad = Math.min(...['<script', '<link', '<style'].map((tag) => head.indexOf(tag)).filter((i) => i >= 0));
  return { policy: meta?.[1]?.replaceAll('&#39;', "'"), first: meta !== null && meta.index < firstLoad };
}

/** Gives the app's file input these files, as a drop does; resolves once it has loaded or refused them. */
async function drop(page: Page, files: DroppedFile[]): Promise<{ state: string | undefined; status: string }> {
  await page.evaluate(() => (document.body.dataset.state = 'dropping'));
  await page.setInputFiles('#file-input', files.map((f) => ({ name: f.name, mimeType: 'application/octet-stream', buffer: Buffer.from(f.data) })));
  await page.waitForFunction(() => document.body.dataset.state === 'ready' || document.body.dataset.state === 'error', undefined, { timeout: 60_000 });
  return { state: await dataset(page, 'state'), status: (await page.textContent('#status')) ?? '' };
}

/** Rigs the model shown with the real networks (the app's worker). */
async function rig(page: Page): Promise<void> {
  await page.click('#rig-run');
  await page.waitForFunction(() => document.body.dataset.rig === 'ready' || document.body.dataset.rig === 'error', undefined, { timeout: 120_000 });
  expect(await page.textContent('#rig-message')).toBe('');
  expect(Number(await dataset(page, 'joints'))).toBeGreaterThan(2);
}

/** Download GLB: the file is offered, and the validator finds no error in it. */
async function exportGlb(page: Page, baseName: string): Promise<void> {
  await page.evaluate(() => delete document.body.dataset.exported);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-glb')]);
  expect(download.suggestedFilename()).toBe(`${baseName}_rigged.glb`);
  await page.waitForFunction(() => document.body.dataset.exported !== undefined);
  expect(JSON.parse((await dataset(page, 'exported'))!)).toMatchObject({ errors: 0 });
}

describe('no egress: the built site', () => {
  let site: Awaited<ReturnType<typeof buildSite>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;
  /** Every request of every page and worker in the browser context. */
  const requests: string[] = [];
  /** What the pages reported as refused by the policy: violation events and console errors. */
  const violations: string[] = [];
  const pageErrors: string[] = [];

  beforeAll(async () => {
    site = await buildSite();
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { context, page } = browser;
    context.on('request', (request) => requests.push(request.url()));
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (message) => {
      if (message.text().startsWith(VIOLATION) || message.text().includes('Content Security Policy')) violations.push(message.text());
    });
    await page.addInitScript((marker) => {
      document.addEventListener('securitypolicyviolation', (e) => console.log(`${marker} ${e.effectiveDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
    }, VIOLATION);
  });

  afterAll(async () => {
    await browser?.close();
    await site?.remove();
  });

  /** Requests made so far that are not the site's own files (under its base path), nor blob: of its origin, nor data:. */
  const outsideRequests = (siteUrl: string) => {
    const origin = new URL(siteUrl).origin;
    return requests.filter((url) => !url.startsWith(siteUrl) && !url.startsWith(`blob:${origin}/`) && !url.startsWith('data:'));
  };

  it('puts the policy first in the head of index.html and embed.html, as docs/API.md gives it', async () => {
    for (const page of ['index.html', 'embed.html']) {
      expect(metaPolicy(await readFile(join(site!.dir, page), 'utf8')), page).toEqual({ policy: CONTENT_SECURITY_POLICY, first: true });
    }
    expect(CONTENT_SECURITY_POLICY).not.toMatch(/frame-ancestors/); // ignored in a meta tag
    expect(await readFile(join(REPO_ROOT, 'docs/API.md'), 'utf8')).toContain(`Content-Security-Policy: ${CONTENT_SECURITY_POLICY}`);
  });

  // Served as docs/API.md says, with the header too: only the header governs the workers (the
  // rigging worker, onnxruntime's threads), so this is the run that shows they need nothing more.
  it.skipIf(!HAVE_NETWORKS)(`rigs the sample in the app and in the embedding example with nothing refused${reason}`, async () => {
    const server = await startStaticServer(site!.dir, BASE, { 'Content-Security-Policy': CONTENT_SECURITY_POLICY });
    try {
      const { page } = browser!;
      requests.length = 0;
      await page.goto(server.url);
      expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
      expect(await waitForState(page, 'ready')).toMatch(/^humanoid\.glb · /);
      await rig(page);

      await page.goto(`${server.url}embed.html`);
      await page.waitForFunction(() => document.body.dataset.joints || document.body.dataset.error, undefined, { timeout: 120_000 });
      expect(await page.textContent('#error')).toBe('');
      // Both inline styles applied: the element's shadow-DOM one (display: block) and the page's own.
      expect(await page.evaluate(() => [getComputedStyle(document.querySelector('rignet-viewer')!).display, getComputedStyle(document.body).maxWidth])).toEqual(['block', '960px']);

      expect({ outside: outsideRequests(server.url), violations, pageErrors }).toEqual({ outside: [], violations: [], pageErrors: [] });
    } finally {
      await server.close();
    }
  }, 150_000);

  // A plain static host: the meta tag only, so the workers run without a policy and the request
  // log is what shows that nothing leaves.
  it.skipIf(!HAVE_NETWORKS)(`opens, rigs, edits and exports files naming outside URLs, and requests nothing outside the site${reason}`, async () => {
    const mesh = (await openModelFiles([SAMPLE])).mesh;
    const skinPng: DroppedFile = { name: 'skin.png', data: tinyPng() };
    const server = await startStaticServer(site!.dir, BASE);
    try {
      const { page } = browser!;
      requests.length = 0;
      await page.goto(server.url);
      await waitForState(page, 'ready');

      // glTF, images outside (skin.png dropped stands in for https://example.com/textures/skin.png).
      const images = await drop(page, [gltfFile('outside-images.gltf', mesh, { imageUris: OUTSIDE_URIS }), skinPng]);
      expect(images.state).toBe('ready');
      for (const uri of OUTSIDE_URIS.slice(1)) expect(images.status).toContain(`texture ${uri} not found`);
      await rig(page);
      // An edit: split a bone, then Update weights (a request to the worker of its own).
      const joints = Number(await dataset(page, 'joints'));
      await page.selectOption('#joint-select', { index: 2 });
      await page.click('#joint-split');
      expect(Number(await dataset(page, 'joints'))).toBe(joints + 1);
      await page.click('#update-weights');
      await page.waitForFunction(() => document.body.dataset.rig === 'ready' && document.getElementById('edit-pending')!.hidden, undefined, { timeout: 60_000 });
      await exportGlb(page, 'outside-images');

      // glTF, geometry outside: refused, naming the file, the previous model kept.
      for (const uri of ['https://example.com/geometry.bin', 'file:///etc/passwd', '../../etc/passwd']) {
        const buffer = await drop(page, [gltfFile('outside-buffer.gltf', mesh, { bufferUri: uri })]);
        expect(buffer).toEqual({ state: 'error', status: `outside-buffer.gltf: needs ${uri}; drop it together with the .gltf (still showing the previous model)` });
      }

      // OBJ: .mtl files named by web address (skin.mtl dropped), maps outside.
      const obj = await drop(page, objDrop('outside-materials.obj', mesh));
      expect(obj.state).toBe('ready');
      expect(obj.status).toContain('https://example.com/materials/library.mtl not found');
      await rig(page);
      await exportGlb(page, 'outside-materials');

      // FBX: a texture by web address, not dropped.
      const fbx = await drop(page, [fbxFile('outside-texture.fbx', mesh, OUTSIDE_URIS[0]!)]);
      expect(fbx.state).toBe('ready');
      expect(fbx.status).toContain('skin.png not found');
      await rig(page);
      await exportGlb(page, 'outside-texture');

      // The log does see the workers' requests: the rigging worker fetched onnxruntime's runtime.
      expect(requests.some((url) => url.startsWith(`${server.url}assets/ort-wasm-simd-threaded-`) && url.endsWith('.wasm'))).toBe(true);
      expect({ outside: outsideRequests(server.url), violations, pageErrors }).toEqual({ outside: [], violations: [], pageErrors: [] });
    } finally {
      await server.close();
    }
  }, 170_000);
});
