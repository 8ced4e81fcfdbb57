// A biped the avatar path does not read as a humanoid, in the app (dev server, the real networks):
// a CC0 character in a long dress (no foot found in its predicted skeleton). "Make avatar" says
// why it is no humanoid and offers the fit; "It is a biped" fits the humanoid body to the mesh in
// the worker, the avatar is made from it, a humanoid, and the Mixamo export works; Undo brings the
// predicted skeleton back.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { dataPath, needsData } from '../fixtures/sharedData.ts';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset } from './rigPage.ts';

const DRESS = 'quaternius-cc0/Female_Dress.glb';
const HAVE_NETWORKS = ['joint', 'bone', 'root', 'skin'].every((n) => existsSync(join(REPO_ROOT, `models/onnx/${n}.onnx`)));

describe.skipIf(!HAVE_NETWORKS || !existsSync(dataPath(DRESS)))(`the app fits a humanoid body to a declared biped (${needsData(DRESS)})`, () => {
  let server: Awaited<ReturnType<typeof startDevServer>> | undefined;
  let browser: Awaited<ReturnType<typeof launchBrowser>> | undefined;

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  it('offers the fit where the avatar is no humanoid, makes a humanoid of it, and undoes it', async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    const { page } = browser;
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(server.url);
    await waitForState(page, 'ready');
    await page.setInputFiles('#file-input', { name: 'Female_Dress.glb', mimeType: 'model/gltf-binary', buffer: readFileSync(dataPath(DRESS)) });
    await page.waitForFunction(() => document.body.dataset.model === 'Female_Dress.glb' && document.body.dataset.state === 'ready', undefined, { timeout: 60_000 });
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready', undefined, { timeout: 170_000 });
    const predictedJoints = Number(await dataset(page, 'joints'));

    const avatar = '#avatar-section';
    await page.click(`${avatar} >> text="Make avatar"`);
    expect(await page.textContent('#avatar-title')).toMatch(/not humanoid/);
    expect(await page.textContent(`${avatar} .panel-note >> nth=1`)).toMatch(/not read as a humanoid: /);
    expect(await page.isDisabled(`${avatar} >> text="Mixamo GLB"`)).toBe(true);
    expect(await page.isVisible('#avatar-fit')).toBe(true);
    expect(await page.textContent('#avatar-fit')).toBe('It is a biped: fit a humanoid body');

    await page.click('#avatar-fit');
    await page.waitForFunction(() => /humanoid · \d+ bones/.test(document.getElementById('avatar-title')?.textContent ?? ''), undefined, { timeout: 170_000 });
    expect(Number(await dataset(page, 'joints'))).toBe(65);  // the 22 body joints, 30 finger joints and 13 ends
    expect(await page.isVisible('#avatar-fit')).toBe(false);
    expect(await page.isDisabled(`${avatar} >> text="Mixamo GLB"`)).toBe(false);
    await page.click(`${avatar} >> text="Mixamo GLB"`);
    await page.waitForFunction(() => document.body.dataset.avatarExported !== undefined, undefined, { timeout: 60_000 });
    expect(JSON.parse((await dataset(page, 'avatarExported'))!)).toMatchObject({ profile: 'mixamo', errors: 0 });

    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo fit a humanoid body (Ctrl+Z)');
    await page.click('#edit-undo');
    await page.waitForFunction((n) => Number(document.body.dataset.joints) === n, predictedJoints, { timeout: 30_000 });
    expect(errors).toEqual([]);
  });
});
