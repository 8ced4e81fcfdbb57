/**
 * The benchmark report: pipeline stage timings per input size (Node and browser), the core steps
 * inside each stage, the first rig after navigation in the built app, artefact sizes, and the core
 * steps one by one (wasm beside native). Pure; the CLI supplies the header and the measurements
 * and writes the files.
 */
import type { CoreStepTiming } from './coreStepsBench';
import type { MemoryRun } from './memoryBench';
import { STAGES, type PipelineTimings } from './pipelineBench';

export interface SizedTimings extends PipelineTimings {
  /** The size asked for. */
  target: number;
  /** Peak resident memory of the process that ran this size alone (Node), MiB. */
  peakRssMiB?: number;
  /** Browser: JS heap (and wasm memories, when the browser measured them) after the runs, MiB. */
  memoryMiB?: number;
  memoryNote?: string;
}

export interface BrowserBench {
  userAgent: string;
  crossOriginIsolated: boolean;
  ortThreads: number;
  sizes: SizedTimings[];
  notes: string[];
  /** The app itself on the largest input, given as a file (browserBenchRunner.ts runApp). */
  app?: AppBench;
}

/** The app path: a fresh profile opens the app (built-in sample shown), the file is given to its
 * picker, rigged by the networks in the app's worker, and the rigged model drawn. */
export interface AppBench {
  fileName: string;
  fileBytes: number;
  /** CSS pixels of the page (the canvas's backing store is part of the renderer's memory). */
  viewport: string;
  vertices: number;
  triangles: number;
  joints: number;
  /** Wall clock from handing over the file to the model shown, and from "Rig the model" to the rig drawn. */
  openMs: number;
  rigMs: number;
  /** Peak resident memory (VmHWM) of the page's renderer process (page + worker), MiB: after the
   * app opened its sample and its worker loaded the networks, after the file was shown, and after
   * the rig was drawn (the peak of it all). */
  startedMiB: number;
  openedMiB: number;
  peakMiB: number;
  /** Chromium's GPU process (software WebGL here), where it was found. */
  gpuPeakMiB?: number;
}

/** A visit of the built site (cli/firstRigBench.ts): page-clock times since its navigation start. */
export interface FirstRigVisit {
  /** The built-in sample drawn (data-state ready). */
  modelShownMs: number;
  /** The worker has the core and the networks (data-networks ready; NaN if never seen). */
  networksReadyMs: number;
  /** "Rig the model" clicked: as soon as the sample was shown. */
  clickMs: number;
  /** The frame with the rig drawn: the first rig after navigation. */
  rigShownMs: number;
  joints: number;
  /** The status line then ("Rigged: N joints in T s."). */
  status: string;
}

export interface FirstRigBench {
  visits: FirstRigVisit[];
  /** The median visit's rigShownMs: the figure. */
  rigShownMs: number;
  viewport: string;
  /** The machine's 1, 5 and 15-minute load averages as the visits began (os.loadavg()). */
  loadAverage: number[];
}

export interface BenchReport {
  header: string[];
  artefacts: { name: string; bytes: number }[];
  /** runtime: the onnxruntime the networks ran on (pipeline/nodeEnvironment.ts). */
  node?: { environmentMs: number; baselineRssMiB: number; sizes: SizedTimings[]; runtime: string };
  firstRig?: FirstRigBench;
  browser?: BrowserBench;
  core?: {
    wasm: CoreStepTiming[]; native: CoreStepTiming[]; nativeNote: string;
    /** The whole pipeline (wasm core + networks) on each scene, connectivity and skinning on its 40 bones. */
    scenes?: (PipelineTimings & { scene: string; vertexBudget: number })[];
  };
  notes: string[];
}

const ms = (x: number | undefined) => (x === undefined || !Number.isFinite(x) ? '–' : x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));
const mib = (bytes: number) => (bytes / 2 ** 20).toFixed(2);

export function formatBenchMarkdown(r: BenchReport): string {
  const out: string[] = [...r.header, ''];
  if (r.artefacts.length) {
    out.push('## Artefacts', '', '| file | bytes | MiB |', '|---|---|---|');
    for (const a of r.artefacts) out.push(`| ${a.name} | ${a.bytes.toLocaleString('en')} | ${mib(a.bytes)} |`);
    out.push('');
  }
  if (r.node) {
    out.push(`## Pipeline in Node (wasm core + ${r.node.runtime})`, '');
    out.push(`Core and networks loaded and compiled in ${ms(r.node.environmentMs)} ms by a process that does nothing else, which peaks at ${r.node.baselineRssMiB.toFixed(0)} MiB resident. Each size runs in a fresh process: its peak RSS includes that baseline.`, '');
    out.push(...stageTable(r.node.sizes, 'peak RSS MiB', (s) => s.peakRssMiB?.toFixed(0) ?? '–'), '');
    out.push('### Core calls inside each stage (ms, median)', '', ...coreCallTable(r.node.sizes), '');
  }
  if (r.firstRig) out.push(...formatFirstRigSection(r.firstRig), '');
  if (r.browser) out.push(...formatBrowserSection(r.browser), '');
  if (r.core) {
    out.push('## Core steps one by one (ms, median)', '');
    out.push(`The synthetic scenes of wasm/tools/rignet_core_bench.cpp (a sphere and 13 limbs, 40 joints), rebuilt identically for wasm. ${r.core.nativeNote}`, '');
    out.push(...coreStepTable(r.core.wasm, r.core.native), '');
    const scenes = r.core.scenes ?? [];
    if (scenes.length) {
      out.push('### The whole pipeline on the synthetic scenes, at their 40 bones (wasm, ms, median)', '');
      out.push(`The steps above run on the scene as given; the pipeline runs them on the network-resolution mesh (simplified to ${scenes[0]!.vertexBudget.toLocaleString('en')} vertices when larger) and its mean-shift on the displaced points the joint network makes, not on raw vertices. Here RigSession runs on each scene: the joint stage as in the app (networks, then the mean-shift on what they find), connectivity and skinning on the scene's own 40 joints. Core calls timed as in the pipeline tables; the core total is the geometric pipeline.`, '');
      out.push(`| scene | vertices | ${STAGES.join(' core ms | ')} core ms | **core total ms** | networks + JS ms |`, `|---|---|${STAGES.map(() => '---|').join('')}---|---|`);
      for (const s of scenes) {
        out.push(`| ${s.scene} | ${s.vertices.toLocaleString('en')} | ${STAGES.map((st) => ms(stageCoreMs(s, st))).join(' | ')} | **${ms(coreTotal(s))}** | ${ms(Math.max(0, s.totalMs - coreTotal(s)))} |`);
      }
      out.push('', ...coreCallTable(scenes), '');
    }
  }
  if (r.notes.length) out.push('## Notes', '', ...r.notes.map((n) => `- ${n}`), '');
  return out.join('\n');
}

/** The heading of the first-rig section, which `rignet bench first-rig --md` replaces on its own. */
/** One input and one CLI build of `rignet bench cli` (cli/cliWallClockBench.ts): medians of `runs` processes. */
export interface CliWallClockCase {
  input: string;
  vertices: number;
  /** 'built': the package's lib/node/cli.js; 'tsx': the repository's TypeScript through tsx. */
  cli: 'built' | 'tsx';
  /** The onnxruntime the networks ran on, as the CLI's summary names it. */
  runtime: string;
  joints: number;
  wallS: number;
  /** The CLI's own total (its --json summary). */
  totalS: number;
  runs: number;
}

export interface CliWallClockBench {
  cases: CliWallClockCase[];
  loadAverage: number[];
  node: string;
}

export const CLI_WALL_CLOCK_HEADING = '## Command line, wall clock';

export function formatCliWallClockSection(b: CliWallClockBench, info: string[] = []): string[] {
  const lines = [
    CLI_WALL_CLOCK_HEADING, '', ...(info.length ? [...info, ''] : []),
    `\`rignet rig FILE -o OUT.glb\` timed from outside the process (a fresh \`node bin/rignet.mjs\` per run, Node ${b.node}; the median of ${b.cases[0]?.runs ?? 0} runs each), load average ${b.loadAverage.map((l) => l.toFixed(2)).join(' / ')} (1 / 5 / 15 min) as the runs began. "built": the package's CLI (lib/node/cli.js, what an installed \`rignet\` runs); "tsx": the repository's TypeScript, transpiled as it loads. The runtime: onnxruntime-node (native) when installed, else onnxruntime-web's wasm build (\`RIGNET_ORT=web\` forces it). "CLI total" is the time the CLI itself reports (from loading the file to writing the GLB, the core and the networks included); the rest of the wall clock is Node starting and the modules loading.`, '',
    '| input | vertices | CLI | runtime | joints | **wall clock s** | CLI total s |',
    '|---|---|---|---|---|---|---|',
  ];
  for (const c of b.cases) lines.push(`| ${c.input} | ${c.vertices.toLocaleString('en')} | ${c.cli} | ${c.runtime} | ${c.joints} | **${c.wallS.toFixed(2)}** | ${c.totalS.toFixed(2)} |`);
  return lines;
}

/** The heading of the browser section, which `rignet bench browser --md` replaces on its own. */
export const BROWSER_HEADING = '## Pipeline in headless Chromium';

/** The pipeline in headless Chromium (cli/browserBenchRunner.ts); `info`: the run's facts, when the
 * section stands in a report made by another run. */
export function formatBrowserSection(b: BrowserBench, info: string[] = []): string[] {
  const out = [BROWSER_HEADING, '', ...(info.length ? [...info, ''] : [])];
  out.push(`${b.userAgent}; cross-origin isolated: ${b.crossOriginIsolated}; onnxruntime threads: ${b.ortThreads}.`, '');
  for (const n of b.notes) out.push(`- ${n}`);
  out.push('', ...stageTable(b.sizes, 'memory MiB', (s) => (s.memoryMiB === undefined ? '–' : `${s.memoryMiB.toFixed(0)}${s.memoryNote ? ` (${s.memoryNote})` : ''}`)), '');
  if (b.app) out.push(...appSection(b.app), '');
  out.push('### Core calls inside each stage (ms, median)', '', ...coreCallTable(b.sizes));
  return out;
}

export const FIRST_RIG_HEADING = '## First rig after navigation';

/** The first rig after navigation (cli/firstRigBench.ts); `info`: the run's facts, when the section
 * stands in a report made by another run. */
export function formatFirstRigSection(f: FirstRigBench, info: string[] = []): string[] {
  const s = (x: number) => (Number.isFinite(x) ? (x / 1000).toFixed(2) : '–');
  const lines = [
    FIRST_RIG_HEADING, '', ...(info.length ? [...info, ''] : []),
    `**${s(f.rigShownMs)} s** (the median of ${f.visits.length} visit${f.visits.length === 1 ? '' : 's'}) from navigation start to the rig of the built-in sample drawn, in the app as a visitor gets it: the production build (vite build) served statically (vite preview), a fresh headless Chromium profile per visit (nothing cached: page, modules, wasm core, onnxruntime and the four networks downloaded and compiled), viewport ${f.viewport}, load average ${f.loadAverage.map((l) => l.toFixed(2)).join(' / ')} (1 / 5 / 15 min) as the visits began. The app's worker starts loading the core and the networks from the page's first frame, and preprocesses the sample as soon as it is shown (while the networks load); "Rig the model" is clicked as soon as the sample is shown. Seconds since navigation start, on the page's clock:`, '',
    '| visit | sample shown | networks ready | Rig clicked | **rig drawn** | joints | status line |',
    '|---|---|---|---|---|---|---|',
  ];
  f.visits.forEach((v, i) => lines.push(`| ${i + 1} | ${s(v.modelShownMs)} | ${s(v.networksReadyMs)} | ${s(v.clickMs)} | **${s(v.rigShownMs)}** | ${v.joints} | ${v.status} |`));
  return lines;
}

function appSection(a: AppBench): string[] {
  const n = (x: number) => (Number.isFinite(x) ? x.toLocaleString('en') : '–');
  return [
    `### The app on a dropped ${n(a.vertices)}-vertex file`, '',
    `A fresh profile opens the app (index.html, viewport ${a.viewport}: it shows the built-in sample while its worker loads the networks, which is waited for), ${a.fileName} (${n(a.vertices)} vertices, ${n(a.triangles)} triangles, ${mib(a.fileBytes)} MiB; the largest input above with vertex normals) goes to its file picker from disk, as a drop gives it (the same open()), "Rig the model" runs the networks in the app's worker (${n(a.joints)} joints), and the rigged model is built and drawn. Memory: peak resident memory of the page's renderer process (the page and its worker; its VmHWM sampled every 100 ms), MiB, the peak up to the end of each step.`, '',
    '| step | wall ms | renderer peak MiB |',
    '|---|---|---|',
    `| app opened, sample shown, networks loaded | – | ${a.startedMiB.toFixed(0)} |`,
    `| file read, parsed, shown | ${ms(a.openMs)} | ${a.openedMiB.toFixed(0)} |`,
    `| rigged, rig built and drawn | ${ms(a.rigMs)} | **${a.peakMiB.toFixed(0)}** |`,
    ...(a.gpuPeakMiB === undefined ? [] : ['', `Besides the page: Chromium's GPU process (WebGL drawn in software, SwiftShader, as --disable-gpu makes it) peaked at ${a.gpuPeakMiB.toFixed(0)} MiB.`]),
  ];
}

function stageTable(sizes: SizedTimings[], memoryTitle: string, memory: (s: SizedTimings) => string): string[] {
  const lines = [
    `| target | vertices | faces | joints found | ${STAGES.join(' ms | ')} ms | total ms | ${memoryTitle} |`,
    `|---|---|---|---|${STAGES.map(() => '---|').join('')}---|---|`,
  ];
  for (const s of sizes) {
    lines.push(`| ${s.target.toLocaleString('en')} | ${s.vertices.toLocaleString('en')} | ${s.faces.toLocaleString('en')} | ${s.joints} | ${STAGES.map((st) => ms(s.stageMs[st])).join(' | ')} | ${ms(s.totalMs)} | ${memory(s)} |`);
  }
  return lines;
}

function coreCallTable(sizes: PipelineTimings[]): string[] {
  const keys = [...new Set(sizes.flatMap((s) => Object.keys(s.coreMs)))];
  const lines = [`| stage | core call | ${sizes.map((s) => `${s.vertices.toLocaleString('en')} v`).join(' | ')} |`, `|---|---|${sizes.map(() => '---|').join('')}`];
  for (const stage of STAGES) {
    for (const k of keys.filter((key) => key.startsWith(`${stage}.`))) {
      lines.push(`| ${stage} | ${k.slice(stage.length + 1)} | ${sizes.map((s) => ms(s.coreMs[k])).join(' | ')} |`);
    }
    // What is not in the core: networks (onnxruntime) and the TypeScript around them.
    lines.push(`| ${stage} | *not core (networks, JS)* | ${sizes.map((s) => ms(Math.max(0, s.stageMs[stage] - stageCoreMs(s, stage)))).join(' | ')} |`);
  }
  lines.push(`| all | **core total** | ${sizes.map((s) => `**${ms(coreTotal(s))}**`).join(' | ')} |`);
  return lines;
}

/** Milliseconds of the core calls made in one stage ("stage.function" keys). */
function stageCoreMs(s: PipelineTimings, stage: string): number {
  return Object.entries(s.coreMs).filter(([k]) => k.startsWith(`${stage}.`)).reduce((t, [, v]) => t + v, 0);
}

function coreTotal(s: PipelineTimings): number {
  return Object.values(s.coreMs).reduce((t, v) => t + v, 0);
}

function coreStepTable(wasm: CoreStepTiming[], native: CoreStepTiming[]): string[] {
  const scenes = [...new Map(wasm.map((w) => [`${w.mesh}/${w.n}`, w])).values()];
  const lines = [
    `| step | ${scenes.map((s) => `${s.mesh} ${s.n.toLocaleString('en')} v: wasm / native`).join(' | ')} |`,
    `|---|${scenes.map(() => '---|').join('')}`,
  ];
  const steps = [...new Set(wasm.map((w) => w.step))];
  for (const step of steps) {
    lines.push(`| ${step} | ${scenes.map((s) => {
      const w = wasm.find((x) => x.step === step && x.mesh === s.mesh && x.n === s.n);
      const n = native.find((x) => x.step === step && x.mesh === s.mesh && x.n === s.n);
      return `${ms(w?.ms)} / ${ms(n?.ms)}`;
    }).join(' | ')} |`);
  }
  return lines;
}

/** The heading of the memory section (`rignet bench memory`), which the other bench runs keep. */
export const MEMORY_HEADING = '## Memory: the estimate against the real peak';

export interface MemoryReport {
  /** The run's facts as markdown bullets (runHeader.ts runInfoLines). */
  info: string[];
  runs: MemoryRun[];
}

const mibOf = (bytes: number) => { const m = bytes / 2 ** 20; return m < 10 ? m.toFixed(1) : m.toFixed(0); };
const ratio = (estimate: number, measured: number) => (measured > 0 ? (estimate / measured).toFixed(2) : '–');

/** The memory section: per mesh and stage, each wasm memory, the arrays and the resident peak,
 * measured beside the estimate (rig/memoryEstimate.ts). */
export function formatMemorySection(r: MemoryReport): string[] {
  const out = [MEMORY_HEADING, '', ...r.info, ''];
  out.push(
    'Each mesh is opened from a GLB, rigged and written again as `rignet rig` does it (web/src/bench/memoryBench.ts), in a fresh process of its own, after the core and the networks were loaded. Measured at the end of each stage: the geometry core\'s wasm memory (it only grows: the peak so far), onnxruntime\'s wasm memory above its size before the rig, the ArrayBuffers (process.memoryUsage().arrayBuffers, the largest seen at any core call or inference of the stage, above the baseline), and the peak resident memory (getrusage maxRSS) above the resident memory before the file was read. Estimate: `estimateMemory` of the mesh\'s counts (web/src/rig/memoryEstimate.ts); its total is the core\'s need so far + onnxruntime\'s + the stage\'s arrays + a JS heap allowance, what the budget check compares with RigEnvironment.memory. MiB; ratio = estimate / measured.',
    '',
    '| mesh | stage | core heap: measured / estimate | onnxruntime heap | JS arrays | V8 heap (measured) | peak RSS rise: measured / estimate total | ratio (total) |',
    '|---|---|---|---|---|---|---|---|',
  );
  for (const run of r.runs) {
    const name = `${run.vertices.toLocaleString('en')} v, ${run.faces.toLocaleString('en')} f, ${run.joints} joints${run.fixedJoints ? ' (a chain)' : ''}`;
    run.measured.forEach((m, i) => {
      const e = run.estimate.stages[i]!;
      const netsRise = Math.max(0, m.netsHeap - run.baseline.netsHeap);
      out.push(`| ${i === 0 ? name : ''} | ${m.stage} | ${mibOf(m.coreHeap)} / ${mibOf(e.coreHeap)} | ${mibOf(netsRise)} / ${mibOf(e.netsSoFar)} | ${mibOf(m.js)} / ${mibOf(e.js)} | ${mibOf(m.v8)} | ${mibOf(m.rss)} / ${mibOf(e.total)} | ${ratio(e.total, m.rss)} |`);
    });
  }
  const peaks = r.runs.map((run) => ({ run, rss: Math.max(...run.measured.map((m) => m.rss)), core: Math.max(...run.measured.map((m) => m.coreHeap)) }));
  out.push('', '| mesh | seconds | peak RSS rise MiB | estimate MiB | ratio | core heap MiB | estimate MiB | ratio |', '|---|---|---|---|---|---|---|---|');
  for (const { run, rss, core } of peaks) {
    out.push(`| ${run.vertices.toLocaleString('en')} v x ${run.joints} j | ${run.seconds.toFixed(1)} | ${mibOf(rss)} | ${mibOf(run.estimate.total)} | **${ratio(run.estimate.total, rss)}** | ${mibOf(core)} | ${mibOf(run.estimate.coreHeap)} | **${ratio(run.estimate.coreHeap, core)}** |`);
  }
  if (peaks.length) {
    const range = (xs: number[]) => `${Math.min(...xs).toFixed(2)}-${Math.max(...xs).toFixed(2)}`;
    const totals = peaks.map(({ run, rss }) => run.estimate.total / rss), cores = peaks.map(({ run, core }) => run.estimate.coreHeap / core);
    const under = peaks.filter(({ run, rss, core }) => run.estimate.total < rss || run.estimate.coreHeap < core).map(({ run }) => `${run.vertices.toLocaleString('en')} v x ${run.joints} j`);
    out.push('', `Estimate / measured peak: ${range(totals)} for the whole run, ${range(cores)} for the core's heap; ${under.length ? `**below the measured peak for ${under.join(', ')}**` : 'at or above the measured peak for every mesh'}. Small meshes are dominated by the fixed allowance for the JavaScript heap (64 MiB); the core's heap of preprocessing is sized for the largest simplification measured (the subdivided sample, whose flat patches make the queue of collapses grow; a smooth mesh of as many vertices needs about 40% of it: the notes on SIMPLIFY_PER_FACE in web/src/rig/memoryEstimate.ts).`);
  }
  out.push('');
  return out;
}

/** `doc` with its section under `heading` (up to the next "## " heading) replaced by `section`, or
 * the section added before "## Notes" (or at the end) when it has none. */
export function spliceSection(doc: string, heading: string, section: string[]): string {
  const lines = doc.split('\n');
  const start = lines.indexOf(heading);
  const body = section.at(-1) === '' ? section : [...section, ''];
  if (start >= 0) {
    let end = lines.findIndex((l, i) => i > start && l.startsWith('## '));
    if (end < 0) end = lines.length;
    return [...lines.slice(0, start), ...body, ...lines.slice(end)].join('\n');
  }
  const notes = lines.indexOf('## Notes');
  const at = notes >= 0 ? notes : lines.length;
  return [...lines.slice(0, at), ...body, ...lines.slice(at)].join('\n');
}

/** The section under `heading` of `doc` (to the next "## " heading), or null. */
export function sectionOf(doc: string, heading: string): string[] | null {
  const lines = doc.split('\n');
  const start = lines.indexOf(heading);
  if (start < 0) return null;
  let end = lines.findIndex((l, i) => i > start && l.startsWith('## '));
  if (end < 0) end = lines.length;
  return lines.slice(start, end);
}

/** The full report `md` with the sections of `doc` (the file it replaces) that other commands write,
 * or that this run did not measure, kept: memory, the CLI's wall clock, and first rig / browser
 * when `report` has none. */
export function keepOtherSections(md: string, doc: string, report: Pick<BenchReport, 'firstRig' | 'browser'>): string {
  const others = [MEMORY_HEADING, CLI_WALL_CLOCK_HEADING, ...(report.firstRig ? [] : [FIRST_RIG_HEADING]), ...(report.browser ? [] : [BROWSER_HEADING])];
  for (const heading of others) {
    const kept = sectionOf(doc, heading);
    if (kept) md = spliceSection(md, heading, kept);
  }
  return md;
}
