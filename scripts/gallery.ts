/**
 * The gallery: every CC0 game character's predicted skeleton beside its own (reference, deforming)
 * skeleton, drawn over the mesh in headless Chromium, on contact sheets of small thumbnails with
 * the joint counts and the structural findings under each pair, so a reader sees the quality at a
 * glance. The predicted skeleton and its findings are rig()'s, as the app and `rignet rig` give
 * them; the reference gets the same check on the same prepared mesh (RigSession.check).
 *   npx tsx scripts/gallery.ts [--data DIR] [--limit N] [--out DIR] [--size PX]
 * (default $RIGNET_DATA/quaternius-cc0, the data root defaulting to ../shared/data; --out docs/gallery:
 * cc0-1.png, cc0-2.png, ... and README.md with the run's header; --size: the thumbnails' side, 180,
 * larger to look closely at a few). Chromium is /usr/bin/chromium ($CHROMIUM_PATH), never downloaded.
 */
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Finding } from '../web/src/base/finding.ts';
import type { Skeleton } from '../web/src/base/types.ts';
import { datasetEntries, type DatasetEntry } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { nodeEnvironment } from '../web/src/pipeline/nodeEnvironment.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { rig, RigSession } from '../web/src/rig/rig.ts';
import { launchBrowser } from '../tests/e2e/harness.ts';
import { dataPath } from '../tests/fixtures/sharedData.ts';
import { captionLines, chooseView, extentOf, fitFrame, flagged, sheetsOf, toPixels, toView, type CaptionInput } from './gallery/galleryLayout.ts';
import { FLAGGED_COLOUR, OURS_COLOUR, REFERENCE_COLOUR, sheetHtml, type CellDraw, type PanelDraw } from './gallery/sheetPage.ts';

const MARGIN = 8;
const COLUMNS = 4;  // pairs a row
const PER_SHEET = 16;
const REPO = fileURLToPath(new URL('..', import.meta.url));
const THREE_BUILD = join(REPO, 'node_modules/three/build');

function option(name: string): string | undefined {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : undefined;
}
const data = option('--data') ?? dataPath('quaternius-cc0');
const out = option('--out') ?? join(REPO, 'docs/gallery');
const limit = option('--limit') !== undefined ? Number(option('--limit')) : undefined;
const SIZE = Number(option('--size') ?? 180);  // thumbnail side, pixels
for (const [name, value] of [['--limit', limit], ['--size', SIZE]] as const) {
  if (value !== undefined && !(Number.isInteger(value) && value > 0)) {
    console.error(`gallery: ${name} wants a positive whole number`);
    process.exit(2);
  }
}
const chromium = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';  // as tests/e2e/harness.ts finds it
if (!existsSync(chromium)) {
  console.error(`gallery: no Chromium at ${chromium} (set CHROMIUM_PATH; it is never downloaded)`);
  process.exit(2);
}
if (!existsSync(data) || !statSync(data).isDirectory()) {
  console.error(`gallery: ${data} not found (set RIGNET_DATA to the data root, or --data DIR)`);
  process.exit(2);
}

interface Character {
  id: string;
  caption: CaptionInput;
  draw?: CellDraw;
}

const started = Date.now();
installNodePolyfills();
const env = await nodeEnvironment();
const characters: Character[] = [];
const tally = { models: 0, oursFlagged: 0, referenceFlagged: 0, failed: 0 };

let entries: DatasetEntry[];
try {
  entries = datasetEntries(data, undefined, limit);
} catch (e) {
  console.error(`gallery: ${firstLine(e).replace(/^eval: /, '')}`);
  process.exit(2);
}
for (const [index, entry] of entries.entries()) {
  const id = `m${index}`;
  tally.models++;
  let ref;
  try {
    ref = referenceRig(await openModelFiles([entry.path]), 'deforming');
  } catch (e) {
    tally.failed++;
    const error = firstLine(e);
    characters.push({ id, caption: { name: entry.name, view: 'front', ours: { error }, reference: { error } } });
    console.log(`${entry.name}: failed to open: ${error}`);
    continue;
  }
  let ours: { skeleton: Skeleton; findings: Finding[] } | { error: string };
  try {
    const predicted = await rig(env, ref.mesh);
    ours = { skeleton: predicted.skeleton, findings: predicted.findings };
  } catch (e) {
    tally.failed++;
    ours = { error: firstLine(e) };
  }
  // The same check on the reference, on the same prepared mesh (RigSession.check, as rig() does).
  let refFindings: Finding[] = [];
  try {
    refFindings = RigSession.create(env, ref.mesh).check(ref.skeleton);
  } catch (e) {
    console.log(`${entry.name}: the reference could not be checked: ${firstLine(e)}`);
  }
  if ('findings' in ours && ours.findings.length > 0) tally.oursFlagged++;
  if (refFindings.length > 0) tally.referenceFlagged++;

  const skeletons = [ref.skeleton, ...('skeleton' in ours ? [ours.skeleton] : [])];
  const view = chooseView(extentOf(ref.mesh.positions));
  const viewMesh = toView(view, ref.mesh.positions);
  const framing = fitFrame(view, SIZE, MARGIN, viewMesh, ...skeletons.map((s) => toView(view, s.joints)));
  const pixels = (points: ArrayLike<number>) => Array.from(toPixels(framing, toView(view, points)));
  const panel = (canvas: string, label: string, colour: string, s: Skeleton | undefined, findings: Finding[]): PanelDraw => {
    const marks = flagged(findings);
    return {
      canvas, label, colour,
      joints: s ? pixels(s.joints) : [], parents: s ? Array.from(s.parents) : [], root: s?.root ?? -1,
      flaggedJoints: marks.joints, flaggedBones: marks.bones,
    };
  };
  const caption: CaptionInput = {
    name: entry.name,
    view,
    ours: 'skeleton' in ours ? { joints: ours.skeleton.parents.length, findings: ours.findings } : ours,
    reference: { joints: ref.skeleton.parents.length, findings: refFindings },
  };
  characters.push({
    id,
    caption,
    draw: {
      positions: Array.from(toPixels(framing, viewMesh)),
      faces: Array.from(ref.mesh.faces),
      panels: [
        panel(`${id}-ours`, 'ours', OURS_COLOUR, 'skeleton' in ours ? ours.skeleton : undefined, 'findings' in ours ? ours.findings : []),
        panel(`${id}-ref`, 'reference', REFERENCE_COLOUR, ref.skeleton, refFindings),
      ],
    },
  });
  console.log(captionLines(caption).join(' | '));
}

// The sheets: a page per sheet, three.js served from node_modules on a made-up origin.
mkdirSync(out, { recursive: true });
for (const old of readdirSync(out).filter((f) => /^cc0-\d+\.png$/.test(f))) rmSync(join(out, old));
const ORIGIN = 'http://gallery.invalid';
const browser = await launchBrowser({ width: 1600, height: 1200 });
const sheets = sheetsOf(characters, PER_SHEET);
const sheetFiles: { file: string; names: string[]; bytes: number }[] = [];
try {
  let html = '';
  await browser.page.route(`${ORIGIN}/**`, async (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/') return route.fulfill({ contentType: 'text/html', body: html });
    const three = /^\/three\/([\w.]+\.js)$/.exec(path);
    if (three && existsSync(join(THREE_BUILD, three[1]!))) {
      return route.fulfill({ contentType: 'text/javascript', body: readFileSync(join(THREE_BUILD, three[1]!)) });
    }
    return route.fulfill({ status: 404, body: '' });
  });
  const pageErrors: string[] = [];
  browser.page.on('pageerror', (e) => pageErrors.push(e.message));
  for (const [s, sheet] of sheets.entries()) {
    const title = `rignet-web on the CC0 characters, sheet ${s + 1} of ${sheets.length}: ours (blue) beside the reference (green)`;
    html = sheetHtml(title, sheet.map((c) => ({ id: c.id, captions: captionLines(c.caption) })), SIZE, COLUMNS);
    await browser.page.goto(`${ORIGIN}/`);
    await browser.page.waitForFunction(() => (window as unknown as { galleryReady?: boolean }).galleryReady === true, undefined, { timeout: 30_000 })
      .catch(() => { throw new Error(`gallery: the sheet page did not start${pageErrors.length ? `: ${pageErrors.join('; ')}` : ''}`); });
    for (const c of sheet) {
      if (c.draw) await browser.page.evaluate((d) => (window as unknown as { drawCell(d: CellDraw): void }).drawCell(d), c.draw);
    }
    if (pageErrors.length) throw new Error(`gallery: the sheet page failed: ${pageErrors.join('; ')}`);
    const file = `cc0-${s + 1}.png`;
    const png = await browser.page.locator('#sheet').screenshot({ path: join(out, file) });
    sheetFiles.push({ file, names: sheet.map((c) => c.caption.name), bytes: png.length });
    console.log(`${join(out, file)}: ${sheet.length} characters, ${(png.length / 1024).toFixed(0)} KiB`);
  }
} finally {
  await browser.close();
}

const seconds = (Date.now() - started) / 1000;
const summary = `${tally.models} characters: ours with findings ${tally.oursFlagged}, reference with findings ${tally.referenceFlagged}, ${tally.failed} failed`;
const info = { ...runInfo(), command: `npx tsx scripts/gallery.ts ${process.argv.slice(2).join(' ')}`.trim() };
writeFileSync(join(out, 'README.md'), [
  ...formatRunHeader('Gallery: the CC0 characters rigged', info), '',
  `Every model in \`${basename(data)}\` (CC0 game characters by Quaternius): the skeleton rignet-web predicts for the bare mesh (**ours**, left, blue) beside the file's own deforming skeleton (**reference**, right, green), drawn over the mesh (flat grey, orthographic, looking along the bounding box's thinnest side: from the front, +z, unless the model is clearly thinner across x, then seen from +x (a quadruped's side, or the front of a character that faces +x), or flat, then seen from above). Under each pair: the joint counts and the structural findings of each skeleton (web/src/check; the same check on both), their kinds with counts.`, '',
  `Legend: lines are bones, dots joints, the ringed dot the root; red marks the joints and bones a finding names (${FLAGGED_COLOUR}).`, '',
  `**${summary}.** The run took ${seconds.toFixed(0)} s.`, '',
  ...sheetFiles.flatMap(({ file, names }) => [`![${names[0]} to ${names.at(-1)}](${file})`, '']),
].join('\n'));
console.log(`\n${summary}; ${sheetFiles.reduce((a, f) => a + f.bytes, 0) / 1024 | 0} KiB of sheets in ${out}; ${seconds.toFixed(0)} s`);

function firstLine(e: unknown): string {
  return (e instanceof Error ? e.message : String(e)).split('\n')[0]!;
}
