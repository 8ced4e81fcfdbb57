// `rignet eval` as a user runs it, on a flat folder holding the two built-in samples as rigged
// GLBs: a JSON with one row per model and the markdown tables. The baselines need no network; the
// full pipeline run needs the committed networks and skips with the reason when they are absent.
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const SAMPLES = fileURLToPath(new URL('../../../web/public/samples/', import.meta.url));
const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);

function dataset(): string {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-eval-'));
  for (const f of ['humanoid.glb', 'quadruped.glb']) copyFileSync(join(SAMPLES, f), join(dir, f));
  return dir;
}

function rignet(...args: string[]) {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 240_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('rignet eval', () => {
  it('scores the baselines on a flat folder: 2 rows, means and markdown', () => {
    const dir = dataset();
    const out = join(dir, 'report.json'), md = join(dir, 'report.md');
    const r = rignet('eval', '--data', dir, '--methods', 'geometric,inverse-distance', '--out', out, '--md', md, '--name', 'samples');
    expect(r.stderr).not.toMatch(/^error/m);
    expect(r.code).toBe(0);
    const report = JSON.parse(readFileSync(out, 'utf8'));
    expect(report.models.map((m: { name: string }) => m.name)).toEqual(['humanoid', 'quadruped']);
    expect(report.skeleton.geometric.models).toBe(2);
    expect(report.skinning.inverseDistance.invalidModels).toBe(0);
    expect(report.options.complete).toBe(true);
    const text = readFileSync(md, 'utf8');
    expect(text).toContain('- command: `rignet eval --data');
    expect(text).toContain('| Geometric baseline');
    expect(text).toContain('| RigNet (published) |');
  }, 120_000);

  it('counts an unreadable model as invalid with the reason and goes on', () => {
    const dir = dataset();
    copyFileSync(join(SAMPLES, 'humanoid_rig.txt'), join(dir, 'broken.glb'));
    const out = join(dir, 'report.json');
    const r = rignet('eval', '--data', dir, '--methods', 'inverse-distance', '--out', out);
    expect(r.code).toBe(0);
    const report = JSON.parse(readFileSync(out, 'utf8'));
    expect(report.models).toHaveLength(3);
    expect(report.skinning.inverseDistance.invalidModels).toBe(1);
    expect(report.skinning.inverseDistance.invalid[0].name).toBe('broken');
    expect(report.skinning.inverseDistance.invalid[0].reason).toMatch(/^reference: /);
  }, 120_000);

  it('refuses a missing --data with exit 2', () => {
    const r = rignet('eval');
    expect(r.code).toBe(2);
    expect(r.stderr).toBe('error: eval: --data DIR is required\n');
  });

  it.skipIf(!haveModels)('runs the full pipeline on both samples (needs models/onnx/*.onnx)', () => {
    const dir = dataset();
    const out = join(dir, 'report.json');
    const r = rignet('eval', '--data', dir, '--out', out);
    expect(r.code).toBe(0);
    const report = JSON.parse(readFileSync(out, 'utf8'));
    expect(report.models).toHaveLength(2);
    expect(report.skeleton.rignet.models).toBe(2);
    for (const m of report.models) {
      expect(m.methods.rignet.skinning.metrics.valid).toBe(true);
      expect(m.methods.rignet.skeleton.seconds).toBeGreaterThan(0);
    }
  }, 240_000);
});
