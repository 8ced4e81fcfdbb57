// The benchmark report: one row per size with the stage medians, core calls grouped by stage with
// the rest of each stage ("not core"), and wasm beside native for the core steps.
import { describe, expect, it } from 'vitest';
import { formatBenchMarkdown } from '../../web/src/bench/benchReport';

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
    node: { environmentMs: 812.3, baselineRssMiB: 150, sizes: [size(1000, 1000), size(5000, 4968)] },
    core: {
      wasm: [{ step: 'repair_mesh', mesh: 'sphere', n: 4902, joints: 40, ms: 22.2 }],
      native: [{ step: 'repair_mesh', mesh: 'sphere', n: 4902, joints: 40, ms: 3.56 }],
      nativeNote: 'Native: measured.',
    },
    notes: ['shared machine'],
  });

  it('has a row per size with stage medians, total and peak memory', () => {
    expect(md).toContain('| 5,000 | 4,968 | 9,936 | 21 | 100 | 200 | 50.0 | 400 | 750 | 321 |');
    expect(md).toContain('| models/onnx/joint.onnx | 1,619,464 | 1.54 |');
  });

  it('lists core calls per stage and what of each stage is not the core', () => {
    expect(md).toContain('| preprocess | repairMesh | 30.0 | 30.0 |');
    expect(md).toContain('| preprocess | *not core (networks, JS)* | 50.0 | 50.0 |');
    expect(md).toContain('| skinning | *not core (networks, JS)* | 250 | 250 |');
    expect(md).toContain('| joints | *not core (networks, JS)* | 200 | 200 |');
  });

  it('puts wasm beside native for each core step', () => {
    expect(md).toContain('| step | sphere 4,902 v: wasm / native |');
    expect(md).toContain('| repair_mesh | 22.2 / 3.56 |');
    expect(md).toContain('- shared machine');
  });
});
