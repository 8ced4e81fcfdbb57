/**
 * The benchmark report: pipeline stage timings per input size (Node and browser), the core steps
 * inside each stage, artefact sizes, and the core steps one by one (wasm beside native). Pure; the
 * CLI supplies the header and the measurements and writes the files.
 */
import type { CoreStepTiming } from './coreStepsBench';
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
  /** Since navigation start: page and modules loaded, core + networks downloaded and compiled. */
  environmentReadyMs: number;
  /** Since navigation start: the end of the first rig of the built-in sample. */
  firstRigMs: number;
  firstRigVertices: number;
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
   * app opened its sample, after the file was shown, and after the rig was drawn (the peak of it all). */
  startedMiB: number;
  openedMiB: number;
  peakMiB: number;
  /** Chromium's GPU process (software WebGL here), where it was found. */
  gpuPeakMiB?: number;
}

export interface BenchReport {
  header: string[];
  artefacts: { name: string; bytes: number }[];
  node?: { environmentMs: number; baselineRssMiB: number; sizes: SizedTimings[] };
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
    out.push('## Pipeline in Node (wasm core + onnxruntime-web)', '');
    out.push(`Core and networks loaded and compiled in ${ms(r.node.environmentMs)} ms by a process that does nothing else, which peaks at ${r.node.baselineRssMiB.toFixed(0)} MiB resident. Each size runs in a fresh process: its peak RSS includes that baseline.`, '');
    out.push(...stageTable(r.node.sizes, 'peak RSS MiB', (s) => s.peakRssMiB?.toFixed(0) ?? '–'), '');
    out.push('### Core calls inside each stage (ms, median)', '', ...coreCallTable(r.node.sizes), '');
  }
  if (r.browser) {
    const b = r.browser;
    out.push('## Pipeline in headless Chromium', '');
    out.push(`${b.userAgent}; cross-origin isolated: ${b.crossOriginIsolated}; onnxruntime threads: ${b.ortThreads}.`, '');
    out.push(`- **first rig after page load: ${(b.firstRigMs / 1000).toFixed(2)} s** from navigation start to the end of the first rig of the built-in sample (${b.firstRigVertices} vertices), fresh browser profile: page, modules, wasm core and the four networks downloaded and compiled (${(b.environmentReadyMs / 1000).toFixed(2)} s of it), then preprocess, joints, connectivity and skinning.`);
    for (const n of b.notes) out.push(`- ${n}`);
    out.push('', ...stageTable(b.sizes, 'memory MiB', (s) => (s.memoryMiB === undefined ? '–' : `${s.memoryMiB.toFixed(0)}${s.memoryNote ? ` (${s.memoryNote})` : ''}`)), '');
    if (b.app) out.push(...appSection(b.app), '');
    out.push('### Core calls inside each stage (ms, median)', '', ...coreCallTable(b.sizes), '');
  }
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

function appSection(a: AppBench): string[] {
  const n = (x: number) => (Number.isFinite(x) ? x.toLocaleString('en') : '–');
  return [
    `### The app on a dropped ${n(a.vertices)}-vertex file`, '',
    `A fresh profile opens the app (index.html, viewport ${a.viewport}: it shows the built-in sample), ${a.fileName} (${n(a.vertices)} vertices, ${n(a.triangles)} triangles, ${mib(a.fileBytes)} MiB; the largest input above with vertex normals) goes to its file picker from disk, as a drop gives it (the same open()), "Rig the model" runs the networks in the app's worker (${n(a.joints)} joints), and the rigged model is built and drawn. Memory: peak resident memory of the page's renderer process (the page and its worker; its VmHWM sampled every 100 ms), MiB, the peak up to the end of each step.`, '',
    '| step | wall ms | renderer peak MiB |',
    '|---|---|---|',
    `| app opened, sample shown | – | ${a.startedMiB.toFixed(0)} |`,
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
