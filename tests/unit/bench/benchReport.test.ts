// The benchmark report: one row per size with the stage medians, core calls grouped by stage with
// the rest of each stage ("not core"), wasm beside native for the core steps, and the first rig
// after navigation; the browser section on its own, put in place of a report's.
import { describe, expect, it } from 'vitest';
import { BROWSER_HEADING, formatBenchMarkdown, formatBrowserSection, formatFirstRigSection, spliceSection } from '../../../web/src/bench/benchReport';

const size = (target: number, vertices: number) => ({
  target, vertices, faces: 2 * vertices, runs: 3, joints: 21,
  stageMs: { preprocess: 100, joints: 200, connectivity: 50, skinning: 400 },
  totalMs: 750, coreMs: { 'preprocess.repairMesh': 30, 'preprocess.simplify': 20, 'skinning.volumetricGeodesic': 150 },
  peakRssMiB: 321.4,
});

describe('bench report', () => {
  const md = formatBenchMarkdown({
    header: ['# Benchmarks'],
    artefacts: [{ name: 'models/onnx/joint.onnx', bytes: 1619464 }],
    node: { environmentMs: 812.3, baselineRssMiB: 150, sizes: [size(1000, 1000), size(5000, 4968)], runtime: 'onnxruntime-node' },
    core: {
      wasm: [{ step: 'repair_mesh', mesh: 'sphere', n: 4902, joints: 40, ms: 22.2 }],
      native: [{ step: 'repair_mesh', mesh: 'sphere', n: 4902, joints: 40, ms: 3.56 }],
      nativeNote: 'Native: measured.',
      scenes: [{ ...size(0, 5018), scene: 'limbs', vertexBudget: 3000, joints: 40 }],
    },
    notes: ['shared machine'],
  });

  it('has a row per size with stage medians, total and peak memory, under a heading naming the runtime', () => {
    expect(md).toContain('## Pipeline in Node (wasm core + onnxruntime-node)');
    expect(md).toContain('| 5,000 | 4,968 | 9,936 | 21 | 100 | 200 | 50.0 | 400 | 750 | 321 |');
    expect(md).toContain('| models/onnx/joint.onnx | 1,619,464 | 1.54 |');
  });

  it('lists core calls per stage and what of each stage is not the core', () => {
    expect(md).toContain('| preprocess | repairMesh | 30.0 | 30.0 |');
    expect(md).toContain('| preprocess | *not core (networks, JS)* | 50.0 | 50.0 |');
    expect(md).toContain('| skinning | *not core (networks, JS)* | 250 | 250 |');
    expect(md).toContain('| joints | *not core (networks, JS)* | 200 | 200 |');
  });

  it('sums the core calls of the whole pipeline on a synthetic scene, per stage and in all', () => {
    // core 30 + 20 (preprocess) + 150 (skinning) = 200; networks and JS: 750 - 200.
    expect(md).toContain('| limbs | 5,018 | 50.0 | 0.00 | 0.00 | 150 | **200** | 550 |');
    expect(md).toContain('| all | **core total** | **200** | **200** |');
    expect(md).toContain('simplified to 3,000 vertices when larger');
  });

  it('puts wasm beside native for each core step', () => {
    expect(md).toContain('| step | sphere 4,902 v: wasm / native |');
    expect(md).toContain('| repair_mesh | 22.2 / 3.56 |');
    expect(md).toContain('- shared machine');
  });

  it("states the app path's peak: the app opened, the file shown, the rig drawn", () => {
    const browser = {
      userAgent: 'HeadlessChrome', crossOriginIsolated: true, ortThreads: 2,
      sizes: [{ ...size(100000, 100000), memoryMiB: 370.2 }], notes: ['served by vite'],
      app: {
        fileName: 'bench-100000.glb', fileBytes: 4800956, viewport: '1280 x 800', vertices: 100000, triangles: 199996, joints: 39,
        openMs: 742.4, rigMs: 8953.1, startedMiB: 197.4, openedMiB: 219.6, peakMiB: 450.7, gpuPeakMiB: 185.9,
      },
    };
    const out = formatBenchMarkdown({ header: ['# Benchmarks'], artefacts: [], browser, notes: [] });
    expect(out).toContain('### The app on a dropped 100,000-vertex file');
    expect(out).toContain('opens the app (index.html, viewport 1280 x 800: it shows the built-in sample while its worker loads the networks, which is waited for)');
    expect(out).toContain('bench-100000.glb (100,000 vertices, 199,996 triangles, 4.58 MiB;');
    expect(out).toContain('| app opened, sample shown, networks loaded | – | 197 |');
    expect(out).toContain('| file read, parsed, shown | 742 | 220 |');
    expect(out).toContain('| rigged, rig built and drawn | 8953 | **451** |');
    expect(out).toContain("Besides the page: Chromium's GPU process (WebGL drawn in software, SwiftShader, as --disable-gpu makes it) peaked at 186 MiB.");
    // The stage rows stay, the app section after them.
    expect(out.indexOf('| 100,000 | 100,000 |')).toBeLessThan(out.indexOf('### The app on'));
  });

  it('gives the first rig after navigation as the median visit, each visit with its milestones, before the browser pipeline', () => {
    const visit = (rigShownMs: number) => ({
      modelShownMs: 640, networksReadyMs: 1850, clickMs: 660, rigShownMs, joints: 22, status: 'Rigged: 22 joints in 1.9 s (1.1 s of it loading the networks).',
    });
    const firstRig = { visits: [visit(2600), visit(2410), visit(2480)], rigShownMs: 2480, viewport: '1280 x 800', loadAverage: [0.52, 1.4, 2] };
    const browser = { userAgent: 'HeadlessChrome', crossOriginIsolated: true, ortThreads: 2, sizes: [], notes: [] };
    const out = formatBenchMarkdown({ header: ['# Benchmarks'], artefacts: [], firstRig, browser, notes: [] });
    expect(out).toContain('## First rig after navigation\n\n**2.48 s** (the median of 3 visits) from navigation start to the rig of the built-in sample drawn');
    expect(out).toContain('load average 0.52 / 1.40 / 2.00 (1 / 5 / 15 min)');
    expect(out).toContain('| 2 | 0.64 | 1.85 | 0.66 | **2.41** | 22 | Rigged: 22 joints in 1.9 s (1.1 s of it loading the networks). |');
    expect(out.indexOf('## First rig after navigation')).toBeLessThan(out.indexOf('## Pipeline in headless Chromium'));
    // On its own (`rignet bench first-rig`), with the run's facts under the heading.
    expect(formatFirstRigSection(firstRig, ['- command: `rignet bench first-rig`']).slice(0, 3)).toEqual(['## First rig after navigation', '', '- command: `rignet bench first-rig`']);
  });

  it('gives the browser section on its own (`rignet bench browser`), which replaces only that section of a report', () => {
    const browser = { userAgent: 'HeadlessChrome', crossOriginIsolated: true, ortThreads: 1, sizes: [{ ...size(5000, 4968), memoryMiB: 300 }], notes: [] };
    const section = formatBrowserSection(browser, ['- command: `rignet bench browser`']);
    expect(section.slice(0, 5)).toEqual([BROWSER_HEADING, '', '- command: `rignet bench browser`', '', 'HeadlessChrome; cross-origin isolated: true; onnxruntime threads: 1.']);
    const report = formatBenchMarkdown({ header: ['# Benchmarks'], artefacts: [], browser: { ...browser, ortThreads: 2 }, notes: ['kept'] });
    const spliced = spliceSection(report, BROWSER_HEADING, section);
    expect(spliced).toContain('| 5,000 | 4,968 |');
    expect(spliced).toContain('onnxruntime threads: 1.');
    expect(spliced).not.toContain('onnxruntime threads: 2.');
    expect(spliced).toContain('## Notes\n\n- kept');
  });
});
