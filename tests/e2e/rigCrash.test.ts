// A rigging worker that dies is survived, in headless Chromium with stand-in workers
// (stubRigWorker.ts 'oom', 'crash', 'die': a fresh rig works, other requests at the full vertex
// budget fail mid-stage, all work at a lower one): when it runs out of memory, throws an error
// nothing catches, or goes silent (stopped as a browser stops a worker for memory, ended by the
// time limit), the rig panel says so in plain words next to the rig's progress and keeps saying
// it until dismissed or the next request; the model, the rig shown, the edited skeleton and the
// undo history are as they were; "Retry with less detail" runs the request again on a fresh worker
// with half the vertex budget, saying so, and it succeeds; the page stays usable.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset } from './rigPage.ts';
import { routeStubWorker, type StubWorkerKind } from './stubRigWorker.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');
const KEPT = 'Your model and edits are kept; rigging starts afresh on the next try.';
const LESS = 'with less detail: the networks see at most 1,500 vertices of the mesh';

interface Skeletons {
  edited: { names: string[]; parents: number[]; joints: number[] };
  bound: { names: string[]; parents: (string | null)[]; joints: number[]; bones: number[] };
}

/** The model, the rig shown, the edited skeleton and the undo history, as the page shows them. */
async function state(page: Page) {
  const skeletons = await page.evaluate(() => (window as unknown as { rignetWorkspace: { skeletons(): Skeletons | null } }).rignetWorkspace.skeletons());
  return {
    ...skeletons!,
    model: await dataset(page, 'model'),
    joints: await dataset(page, 'joints'),
    pending: await page.isVisible('#edit-pending'),
    undo: await page.getAttribute('#edit-undo', 'title'),
    redo: await page.getAttribute('#edit-redo', 'title'),
  };
}

/** The rig panel's message and its actions. */
async function message(page: Page) {
  return {
    text: await page.textContent('#rig-message'),
    role: await page.getAttribute('#rig-message', 'role'),
    retry: await page.isVisible('#rig-retry'),
    dismiss: await page.isVisible('#rig-dismiss'),
  };
}

const chain = (n: number) => Array.from({ length: n }, (_, j) => `joint_${j}`);

describe.skipIf(!existsSync(SAMPLE))('a rigging worker that dies is survived (stand-in workers)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  let stub: StubWorkerKind = 'oom';
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await routeStubWorker(browser.page, () => stub);
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  /** A fresh page, rigged (4 joints), with joint_3 deleted: an edit pending, undoable. */
  async function riggedAndEdited(kind: StubWorkerKind): Promise<Page> {
    stub = kind;
    const { page } = browser;
    await page.goto(server.url);
    await waitForState(page, 'ready');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    await page.selectOption('#joint-select', { label: 'joint_3' });
    await page.click('#joint-delete');
    await page.selectOption('#joint-select', { value: '' });
    const s = await state(page);
    expect([s.bound.names, s.edited.names, s.pending, s.undo]).toEqual([chain(4), chain(3), true, 'Undo delete joint (Ctrl+Z)']);
    return page;
  }

  const failed = (page: Page) => page.waitForFunction(() => document.body.dataset.rig === 'error');
  const ready = (page: Page, joints: number) =>
    page.waitForFunction((j) => document.body.dataset.rig === 'ready' && document.body.dataset.joints === String(j), joints);

  it('out of memory in update weights: says so beside the rig, keeps everything, and the retry with less detail works', async () => {
    const page = await riggedAndEdited('oom');
    const before = await state(page);
    await page.click('#update-weights');
    await failed(page);
    const oom = `Skinning ran out of memory (Array buffer allocation failed): the model is too large for this device at this level of detail. ${KEPT}`;
    expect(await message(page)).toEqual({ text: oom, role: 'alert', retry: true, dismiss: true });
    // In the rig section, under the rig's progress; the status bar says it too.
    expect(await page.locator('#rig-panel section').first().locator('#rig-message + #rig-failure-actions #rig-retry').count()).toBe(1);
    expect(await page.getAttribute('#rig-retry', 'title')).toBe(`Run it again ${LESS}`);
    expect(await page.textContent('#status')).toContain(oom);
    expect(await state(page)).toEqual(before);
    expect(await page.isEnabled('#update-weights')).toBe(true);

    // Kept until dismissed. The next request prepares the mesh afresh (the worker was replaced)
    // at the same budget, fails the same way, and offers the retry again.
    await page.click('#rig-dismiss');
    expect(await message(page)).toEqual({ text: '', role: 'status', retry: false, dismiss: false });
    expect(await state(page)).toEqual(before);
    await page.click('#update-weights');
    await failed(page);
    expect(await message(page)).toEqual({ text: oom.replace('Skinning', 'Preparing the mesh'), role: 'alert', retry: true, dismiss: true });
    expect(await state(page)).toEqual(before);

    await page.click('#rig-retry');
    await ready(page, 3);
    expect(await message(page)).toEqual({ text: `Done ${LESS}.`, role: 'status', retry: false, dismiss: false });
    const after = await state(page);
    expect([after.bound.names, after.edited.names, after.pending, after.undo]).toEqual([chain(3), chain(3), false, 'Undo update weights (Ctrl+Z)']);
    await page.click('#edit-undo');
    expect(await state(page)).toEqual({ ...before, redo: 'Redo update weights (Ctrl+Shift+Z)' });

    // Still usable, at the lowered budget: a re-detect (the networks again: the session was a skin-only one) works.
    await page.click('#edit-redo');
    await page.fill('#bandwidth', '0.1');
    await page.dispatchEvent('#bandwidth', 'change');
    await ready(page, 2);
    expect((await message(page)).text).toBe(`Done ${LESS}.`);
  });

  it('a crash in a re-detect: the rig shown stays, and the retry runs the networks again on a fresh worker', async () => {
    const page = await riggedAndEdited('crash');
    await page.click('#edit-undo');  // the rig as it came: re-detect needs no edit
    const before = await state(page);
    expect(before.edited.names).toEqual(chain(4));
    await page.fill('#bandwidth', '0.1');
    await page.dispatchEvent('#bandwidth', 'change');
    await failed(page);
    const { text, retry } = await message(page);
    expect(text).toMatch(/^Finding joints stopped: the rigging worker crashed \(.*the stand-in worker broke\)\. /);
    expect(text).toContain(KEPT);
    expect(retry).toBe(true);
    expect(await state(page)).toEqual(before);

    await page.click('#rig-retry');
    await ready(page, 2);
    expect(await page.textContent('#status')).toBe('Joints found again: 2 joints.');
    expect((await state(page)).undo).toBe('Undo re-detect joints (Ctrl+Z)');
    await page.click('#edit-undo');
    expect(await state(page)).toEqual({ ...before, redo: 'Redo re-detect joints (Ctrl+Shift+Z)' });
    // A fresh rig on the fresh worker says what the networks saw.
    await page.click('#rig-run');
    await ready(page, 4);
    expect(await page.textContent('#status')).toMatch(/the networks saw at most 1500 vertices/i);
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });

  // Last: the page's clock stays installed for the rest of this browser's pages.
  it('a worker stopped without a word: the time limit ends the wait, saying what may have happened, and the retry works', async () => {
    const page = await riggedAndEdited('die');
    const before = await state(page);
    await page.clock.install();
    await page.click('#update-reconnect');
    await page.waitForSelector('#rig-stages li[data-stage="connectivity"].is-active');
    await page.waitForTimeout(300);  // the stand-in has closed itself
    expect(await dataset(page, 'rig')).toBe('running');
    await page.clock.fastForward('05:01');
    await failed(page);
    expect(await message(page)).toEqual({
      text: `Connecting bones stopped: the rigging worker did not finish in 5 minutes; it may have run out of memory (the browser then stops it without a word), or the model is too large for this device. ${KEPT}`,
      role: 'alert', retry: true, dismiss: true,
    });
    expect(await state(page)).toEqual(before);

    await page.click('#rig-retry');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && !document.querySelector<HTMLElement>('#edit-pending')!.checkVisibility());
    const after = await state(page);
    expect([after.bound.names, after.undo]).toEqual([chain(3), 'Undo re-connect (Ctrl+Z)']);
  });
});
