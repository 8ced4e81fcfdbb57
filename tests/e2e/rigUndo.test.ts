// Undo and redo of every action on a rig bring the whole state back together, in headless Chromium
// with a stand-in worker (stubRigWorker.ts, 'flagged': a chain of 0.2 / h joints with known
// findings): after each action, its undo and its redo, the page shows the skeleton, binds the mesh,
// sets the detection controls, lists the findings and writes the files (GLB and rig_info) of one
// and the same state, and posing the root moves every joint below it. The reported bug: after undo
// of a level-of-detail re-detect the old skeleton came back while the mesh stayed bound to the new
// one, the slider kept the new value and Download wrote the new rig.
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO_ROOT, launchBrowser, startDevServer, waitForState } from './harness.ts';
import { dataset, jointOnPage } from './rigPage.ts';
import { routeStubWorker } from './stubRigWorker.ts';

const SAMPLE = join(REPO_ROOT, 'web/public/samples/humanoid.glb');

interface Skeletons {
  edited: { names: string[]; parents: number[]; joints: number[] };
  bound: { names: string[]; parents: (string | null)[]; joints: number[]; bones: number[] };
}

/** Everything the page shows of the rig state, but the files. */
async function seen(page: Page) {
  const skeletons = await page.evaluate(() => (window as unknown as { rignetWorkspace: { skeletons(): Skeletons | null } }).rignetWorkspace.skeletons());
  return {
    ...skeletons!,
    joints: await dataset(page, 'joints'),
    findings: await dataset(page, 'findings'),
    findingList: await page.locator('#findings-list li.finding .finding-words').allTextContents(),
    pending: await page.isVisible('#edit-pending'),
    bandwidth: await page.inputValue('#bandwidth'),
    bandwidthShown: await page.textContent('#bandwidth-value'),
    threshold: await page.inputValue('#threshold'),
    symmetry: await page.isChecked('#symmetry'),
    up: await page.inputValue('#up-axis'),
  };
}
type Seen = Awaited<ReturnType<typeof seen>>;

/** What Download GLB and Download rig_info write: the GLB skin's joint names, rig_info's joint and bone (hier) lines. */
async function downloaded(page: Page): Promise<{ glb: string[]; rigInfo: string[] }> {
  const [glbFile] = await Promise.all([page.waitForEvent('download'), page.click('#export-glb')]);
  const glb = await readFile((await glbFile.path())!);
  await page.waitForFunction(() => document.querySelector('#export-glb')!.textContent === 'Download GLB');
  const json = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8')) as { nodes: { name: string }[]; skins: { joints: number[] }[] };
  const [textFile] = await Promise.all([page.waitForEvent('download'), page.click('#export-riginfo')]);
  const rigInfo = (await readFile((await textFile.path())!, 'utf8')).split('\n').filter((l) => /^(joints|root|hier) /.test(l));
  return { glb: json.skins[0]!.joints.map((j) => json.nodes[j]!.name), rigInfo };
}

/** The state and the files together. */
async function whole(page: Page): Promise<{ seen: Seen; files: Awaited<ReturnType<typeof downloaded>> }> {
  return { seen: await seen(page), files: await downloaded(page) };
}

/**
 * Poses the root with the Z slider (only 'input' events: no gesture ends, so nothing goes on the
 * undo stack) and names the joints it moved on the page; the pose is put back at rest. null: the
 * pose controls are off (the skeleton shown is not the one the mesh is bound to).
 */
async function movedByRoot(page: Page): Promise<string[] | null> {
  const { edited } = await seen(page);
  const root = edited.names[edited.parents.indexOf(-1)]!;
  await page.selectOption('#joint-select', { label: `${root} (root)` });
  try {
    if (!(await page.isEnabled('#pose-z'))) return null;
    const at = async () => Promise.all(edited.names.map((n) => jointOnPage(page, n)));
    const rest = await at();
    const turn = (degrees: number, end: boolean) => page.evaluate(({ degrees, end }) => {
      const input = document.querySelector<HTMLInputElement>('#pose-z')!;
      input.value = String(degrees);
      input.dispatchEvent(new Event('input', { bubbles: true }));
      if (end) input.dispatchEvent(new Event('change', { bubbles: true }));
    }, { degrees, end });
    await turn(40, false);
    const posed = await at();
    await turn(0, true);
    return edited.names.filter((_, j) => Math.hypot(posed[j]!.x - rest[j]!.x, posed[j]!.y - rest[j]!.y) > 3);
  } finally {
    await page.selectOption('#joint-select', { value: '' });
  }
}

/** One state's own consistency: the mesh is bound to the skeleton the rig was computed with. */
function expectBoundTo(state: Awaited<ReturnType<typeof whole>>, names: string[]): void {
  expect(state.seen.bound.names).toEqual(names);
  expect(state.seen.bound.bones).toEqual([names.length]);
  expect(state.files.glb).toEqual(names);
  expect(state.files.rigInfo.filter((l) => l.startsWith('joints ')).length).toBe(names.length);
}

const chain = (n: number) => Array.from({ length: n }, (_, j) => `joint_${j}`);

describe.skipIf(!existsSync(SAMPLE))('undo and redo of every action restore the whole rig state (stand-in worker)', () => {
  let server: Awaited<ReturnType<typeof startDevServer>>;
  let browser: Awaited<ReturnType<typeof launchBrowser>>;
  const pageErrors: string[] = [];

  beforeAll(async () => {
    server = await startDevServer();
    browser = await launchBrowser({ width: 1280, height: 800 });
    browser.page.on('pageerror', (e) => pageErrors.push(e.message));
    await routeStubWorker(browser.page, () => 'flagged');
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  /** A fresh page, rigged: 4 joints (0.2 / the learnt h of 0.05). */
  async function rigged(): Promise<Page> {
    const { page } = browser;
    await page.goto(server.url);
    await waitForState(page, 'ready');
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    expect(await dataset(page, 'joints')).toBe('4');
    return page;
  }

  const ready = (page: Page, joints: number) =>
    page.waitForFunction((j) => document.body.dataset.rig === 'ready' && document.body.dataset.joints === String(j), joints);

  it('the reported sequence: undo after a level-of-detail re-detect brings back the rig before it, whole; redo the re-detect', async () => {
    const page = await rigged();
    const before = await whole(page);
    expectBoundTo(before, chain(4));
    expect(before.seen.bandwidth).toBe('0.05');
    expect(await movedByRoot(page)).toEqual(chain(4).slice(1));

    await page.fill('#bandwidth', '0.1');
    await page.dispatchEvent('#bandwidth', 'change');
    await ready(page, 2);
    const after = await whole(page);
    expectBoundTo(after, chain(2));
    expect(after.seen.bandwidth).toBe('0.1');
    expect(after.seen.findings).toBe('1');

    await page.click('#edit-undo');
    expect(await whole(page)).toEqual(before);
    expect(await page.getAttribute('#edit-redo', 'title')).toBe('Redo re-detect joints (Ctrl+Shift+Z)');
    expect(await movedByRoot(page)).toEqual(chain(4).slice(1));

    await page.click('#edit-redo');
    expect(await whole(page)).toEqual(after);
    expect(await movedByRoot(page)).toEqual(['joint_1']);

    await page.keyboard.press('Control+z');
    expect(await seen(page)).toEqual(before.seen);
  });

  it('a joint edit: undo and redo move the skeleton shown, never the binding, the controls or the files', async () => {
    const page = await rigged();
    const before = await whole(page);
    const top = await jointOnPage(page, 'joint_3');
    await page.mouse.move(top.x, top.y);
    await page.mouse.down();
    await page.mouse.move(top.x + 20, top.y, { steps: 4 });
    await page.mouse.move(top.x + 40, top.y, { steps: 4 });
    await page.mouse.up();
    expect(await page.getAttribute('#edit-undo', 'title')).toBe('Undo move joint (Ctrl+Z)');
    const after = await whole(page);
    expect(after.seen.edited.joints).not.toEqual(before.seen.edited.joints);
    expect(after.seen.pending).toBe(true);
    expect(after.files).toEqual(before.files);  // the files hold the last computed rig
    expect({ ...after.seen, edited: before.seen.edited, pending: false }).toEqual(before.seen);
    expect(await movedByRoot(page)).toBeNull();  // no posing an edited skeleton

    await page.click('#edit-undo');
    expect(await whole(page)).toEqual(before);
    expect(await movedByRoot(page)).toEqual(chain(4).slice(1));
    await page.click('#edit-redo');
    expect(await whole(page)).toEqual(after);
  });

  it('re-connect: undo brings back the edited skeleton on the rig it was edited from; redo the re-connected rig', async () => {
    const page = await rigged();
    // Delete joint_3, hang joint_2 from joint_0: re-connecting the 3 joints makes a chain again.
    await page.selectOption('#joint-select', { label: 'joint_3' });
    await page.click('#joint-delete');
    await page.selectOption('#joint-select', { label: 'joint_2' });
    await page.click('#joint-parent');
    const j0 = await jointOnPage(page, 'joint_0');
    await page.mouse.click(j0.x, j0.y);
    await page.selectOption('#joint-select', { value: '' });
    const edited = await whole(page);
    expect(edited.seen.edited.parents).toEqual([-1, 0, 0]);
    expect(edited.seen.pending).toBe(true);
    expectBoundTo(edited, chain(4));

    await page.click('#update-reconnect');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready' && !document.querySelector<HTMLElement>('#edit-pending')!.checkVisibility());
    const after = await whole(page);
    expect(after.seen.edited.parents).toEqual([-1, 0, 1]);
    expectBoundTo(after, chain(3));
    expect(after.seen.bound.parents).toEqual([null, 'joint_0', 'joint_1']);

    await page.click('#edit-undo');
    expect(await page.getAttribute('#edit-redo', 'title')).toBe('Redo re-connect (Ctrl+Shift+Z)');
    expect(await whole(page)).toEqual(edited);
    expect(await movedByRoot(page)).toBeNull();
    await page.click('#edit-redo');
    expect(await whole(page)).toEqual(after);
    expect(await movedByRoot(page)).toEqual(chain(3).slice(1));
    for (let i = 0; i < 3; i++) await page.click('#edit-undo');  // the two edits too: the first rig as it came
    expect((await seen(page)).edited.parents).toEqual([-1, 0, 1, 2]);
    expect(await page.isVisible('#edit-pending')).toBe(false);
  });

  it('update weights (re-skin): undo brings back the old weights and binding with the edit pending; redo the new ones', async () => {
    const page = await rigged();
    await page.selectOption('#joint-select', { label: 'joint_3' });
    await page.click('#joint-delete');
    const edited = await whole(page);
    expect(edited.seen.edited.names).toEqual(chain(3));
    expectBoundTo(edited, chain(4));

    await page.click('#update-weights');
    await ready(page, 3);
    const after = await whole(page);
    expectBoundTo(after, chain(3));
    expect(after.seen.pending).toBe(false);

    await page.click('#edit-undo');
    expect(await page.getAttribute('#edit-redo', 'title')).toBe('Redo update weights (Ctrl+Shift+Z)');
    expect(await whole(page)).toEqual(edited);
    expect(await movedByRoot(page)).toBeNull();
    await page.click('#edit-redo');
    expect(await whole(page)).toEqual(after);
    expect(await movedByRoot(page)).toEqual(chain(3).slice(1));
  });

  it("a finding's re-detect fix: undo brings back the level of detail, the rig and its findings; redo the fix", async () => {
    const page = await rigged();
    await page.click('#findings-show');  // the list is drawn in the Problems look
    const before = await whole(page);
    expect(before.seen.findings).toBe('3');
    expect(before.seen.findingList.length).toBe(3);
    await page.locator('#findings-list li.finding .finding-fix', { hasText: 'Find fewer joints' }).click();
    await ready(page, 3);
    const after = await whole(page);
    expectBoundTo(after, chain(3));
    expect(after.seen.bandwidthShown).toBe('h = 0.063');

    await page.click('#edit-undo');
    expect(await whole(page)).toEqual(before);
    expect(await page.locator('#findings-list li.finding .finding-fix', { hasText: 'Find fewer joints' }).isEnabled()).toBe(true);
    await page.click('#edit-redo');
    expect(await whole(page)).toEqual(after);
  });

  it('the density threshold and symmetry re-detect too: undo sets them back with the rig', async () => {
    const page = await rigged();
    const before = await seen(page);
    await page.fill('#threshold', '-3');
    await page.dispatchEvent('#threshold', 'change');
    await ready(page, 5);  // an explicit threshold: the stub adds a joint
    await page.evaluate(() => { document.body.dataset.rig = ''; });
    await page.uncheck('#symmetry');
    await page.waitForFunction(() => document.body.dataset.rig === 'ready');
    const after = await seen(page);
    expect(after.symmetry).toBe(false);
    expect(after.threshold).toBe('-3');

    await page.click('#edit-undo');
    const between = await seen(page);
    expect(between.symmetry).toBe(true);
    expect(between.threshold).toBe('-3');
    expect(between.bound.names).toEqual(chain(5));
    await page.click('#edit-undo');
    expect(await seen(page)).toEqual(before);
    await page.click('#edit-redo');
    await page.click('#edit-redo');
    expect(await seen(page)).toEqual(after);
  });

  it('threw no uncaught errors', () => {
    expect(pageErrors).toEqual([]);
  });
});
