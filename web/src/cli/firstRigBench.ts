/**
 * The first rig after navigation, as a visitor of the site gets it: the production build (vite
 * build, as `npm run build`) served statically (vite preview: the built files with the isolation
 * headers, no server logic), each visit in a fresh headless Chromium profile (empty HTTP, Cache API
 * and compiled-wasm caches). The app opens the built-in sample and, from its first frame on, its
 * rigging worker loads the core and the networks, and preprocesses the sample once it is shown;
 * "Rig the model" is clicked as soon as the sample is shown, and the visit ends when the rig has
 * been drawn. Times are the page's own clock from its
 * navigation start, marked by an observer of the app's data- attributes (main.ts, rigRequests.ts).
 * `rignet bench first-rig` measures only this (and can replace only its section of the report);
 * `rignet bench --browser` measures it with the rest.
 */
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { median } from '../base/median.ts';
import { FIRST_RIG_HEADING, formatFirstRigSection, spliceSection, type FirstRigBench, type FirstRigVisit } from '../bench/benchReport.ts';
import { CHROMIUM, CHROMIUM_ARGS, freePort } from './browserBenchRunner.ts';
import { writeOutput } from './modelFiles.ts';
import { runInfo, runInfoLines } from './runHeader.ts';

const REPO_ROOT = fileURLToPath(new URL('../../..', import.meta.url));
const VIEWPORT = { width: 1280, height: 800 };

/** Runs in the page before its own scripts: window.rignetMarks gets the time each milestone is
 * first seen. A string, not a function: the page gets it as written, without the helpers the
 * TypeScript loader would add to a function's source. */
const MARK_MILESTONES = `
  const marks = window.rignetMarks = {};
  const mark = (key) => { if (marks[key] === undefined) marks[key] = performance.now(); };
  new MutationObserver(() => {
    const d = document.body.dataset;
    if (d.state === 'ready' && d.model) mark('modelShownMs');
    if (d.networks === 'ready') mark('networksReadyMs');
    // Shown: the frame after the rig was put in the view has been drawn.
    if (d.rig === 'ready') requestAnimationFrame(() => requestAnimationFrame(() => mark('rigShownMs')));
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-state', 'data-networks', 'data-rig'] });
  document.addEventListener('click', (e) => { if (e.target.closest && e.target.closest('#rig-run')) mark('clickMs'); }, { capture: true });
`;

type Marks = Partial<Record<'modelShownMs' | 'networksReadyMs' | 'clickMs' | 'rigShownMs', number>>;

/** One visit of the site at `url` in a fresh profile. */
export async function firstRigVisit(url: string, timeoutMs = 300_000): Promise<FirstRigVisit> {
  const { chromium } = await import('playwright-core');
  const profile = await mkdtemp(join(tmpdir(), 'rignet-first-rig-'));
  const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, args: CHROMIUM_ARGS, viewport: VIEWPORT });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    page.setDefaultTimeout(timeoutMs);
    page.on('pageerror', (e) => process.stderr.write(`browser: ${e.message}\n`));
    await page.addInitScript(MARK_MILESTONES);
    await page.goto(url);
    // Functions, not strings: the site's policy allows no eval.
    await page.waitForFunction(() => (window as unknown as { rignetMarks: Marks }).rignetMarks.modelShownMs !== undefined);
    await page.click('#rig-run');
    await page.waitForFunction(() => document.body.dataset.rig === 'error' || (window as unknown as { rignetMarks: Marks }).rignetMarks.rigShownMs !== undefined);
    const status = (await page.textContent('#status')) ?? '';
    const { rig, joints, marks: m } = await page.evaluate(() => ({
      rig: document.body.dataset.rig, joints: Number(document.body.dataset.joints), marks: (window as unknown as { rignetMarks: Marks }).rignetMarks,
    }));
    if (rig !== 'ready') throw new Error(`bench first rig: rigging failed: ${status}`);
    return {
      modelShownMs: m.modelShownMs!, networksReadyMs: m.networksReadyMs ?? Number.NaN, clickMs: m.clickMs!, rigShownMs: m.rigShownMs!, joints, status,
    };
  } finally {
    await context.close();
    await rm(profile, { recursive: true, force: true });
  }
}

/** `visits` visits of a fresh production build, one after another; their median is the figure. */
export async function benchFirstRig(visits: number): Promise<FirstRigBench> {
  const { build, preview } = await import('vite');
  const dist = await mkdtemp(join(tmpdir(), 'rignet-bench-dist-'));
  const configFile = join(REPO_ROOT, 'vite.config.ts');
  try {
    process.stderr.write('bench: building the site (vite build)...\n');
    await build({ configFile, logLevel: 'warn', build: { outDir: dist, emptyOutDir: true } });
    const port = await freePort();
    const server = await preview({ configFile, logLevel: 'warn', build: { outDir: dist }, preview: { host: '127.0.0.1', port, strictPort: true, open: false } });
    try {
      const url = `http://127.0.0.1:${port}/`;
      const loadAverage = loadavg();
      const done: FirstRigVisit[] = [];
      for (let i = 0; i < visits; i++) {
        process.stderr.write(`bench: first rig after navigation, visit ${i + 1} of ${visits}...\n`);
        done.push(await firstRigVisit(url));
      }
      return { visits: done, rigShownMs: median(done.map((v) => v.rigShownMs)), viewport: `${VIEWPORT.width} x ${VIEWPORT.height}`, loadAverage };
    } finally {
      await server.close();
    }
  } finally {
    await rm(dist, { recursive: true, force: true });
  }
}

/** `rignet bench first-rig`: the section alone; with `md`, put in place of that file's own (the rest
 * of the file is kept). */
export async function runFirstRigBench(visits: number, md?: string, json?: string): Promise<number> {
  const info = runInfo();
  const firstRig = await benchFirstRig(visits);
  if (json !== undefined) await writeOutput(json, JSON.stringify({ info, firstRig }, null, 1) + '\n');
  const section = formatFirstRigSection(firstRig, runInfoLines(info));
  if (md === undefined) process.stdout.write(section.join('\n') + '\n');
  else await writeOutput(md, spliceSection(existsSync(md) ? readFileSync(md, 'utf8') : '# Benchmarks\n', FIRST_RIG_HEADING, section));
  return 0;
}
