// A 5M-triangle model in the page (dev server, the real worker): it loads and shows, and "Rig the
// model" is refused before any work by the memory estimate (web/src/rig/memoryEstimate.ts), in
// plain words beside the button (how many vertices to decimate to), never a crashed tab: the page
// then opens and rigs the next model as usual.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { meshGlb } from '../../web/src/bench/benchMeshes.ts';
import { uvSphere } from '../fixtures/badInputs.ts';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset } from './rigPage.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const HAVE_NETWORKS = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(join(REPO_ROOT, `models/onnx/${n}.onnx`)));

describe.skipIf(!HAVE_NETWORKS || !existsSync(SAMPLE))('a 5M-triangle model in the page', () => {
  let server: Awaited<ReturnType<typeof startDevServer>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('is refused, saying how far to decimate, and the page rigs the next model', async () => {
    // A closed sphere of 1,582 x 1,582 vertices: 2.5M vertices, 5.0M triangles (a 90 MB GLB).
    const sphere = uvSphere(1582, 1582);
    const faces = sphere.faces.length / 3;
    expect(faces).toBeGreaterThanOrEqual(5_000_000);
    // Playwright hands over files above 50 MB by path only.
    const dir = mkdtempSync(join(tmpdir(), 'rignet-huge-'));
    const file = join(dir, 'huge.glb');
    writeFileSync(file, meshGlb({ positions: sphere.positions, faces: Int32Array.from(sphere.faces) }, 'huge'));

    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { page } = browser;
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('crash', () => errors.push('the page crashed'));
    await page.goto(server.url);
    await waitForState(page, 'ready');

    await page.setInputFiles('#file-input', file);
    await page.waitForFunction(() => document.body.dataset.model === 'huge.glb' && document.body.dataset.state !== 'loading', undefined, { timeout: 170_000 });
    rmSync(dir, { recursive: true, force: true });  // read by now (the page reads a picked file lazily)
    expect(await dataset(page, 'state')).toBe('ready');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'error' || document.body.dataset.rig === 'ready', undefined, { timeout: 170_000 });
    expect(await dataset(page, 'rig')).toBe('error');
    expect(await page.textContent('#rig-message')).toMatch(/not enough memory for this mesh \(2,50\d,\d{3} vertices, 5,00\d,\d{3} triangles\).*decimate the mesh to at most [\d,]+ vertices/);

    // The tab lives on: the next model opens and rigs.
    await page.setInputFiles('#file-input', { name: 'humanoid.glb', mimeType: 'model/gltf-binary', buffer: readFileSync(SAMPLE) });
    await page.waitForFunction(() => document.body.dataset.model === 'humanoid.glb' && document.body.dataset.state === 'ready', undefined, { timeout: 60_000 });
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 170_000 });
    expect(Number(await dataset(page, 'joints'))).toBeGreaterThan(2);
    expect(errors).toEqual([]);
  });
});
