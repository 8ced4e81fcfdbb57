// Every case of tests/fixtures/badInputs.ts through `node bin/rignet.mjs rig FILE -o out.glb`, as a
// user runs it: exit 0 with a valid GLB holding no NaN, or exit 2 with exactly one stderr line
// "error: ..." naming the problem. Never exit 1 (a bug), never a stack trace. Files refused while
// loading need no networks (the CLI reads the model before it loads them); the rest skip without.
import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { validateGlb } from '../../../web/src/export/validateGlb.ts';
import { parseModel } from '../../../web/src/load/loadModel.ts';
import { readSkeleton } from '../../../web/src/load/readSkeleton.ts';
import { REFUSED_CASES, RIGGABLE_CASES, type InputFile } from '../../fixtures/badInputs.ts';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);
const dir = mkdtempSync(join(tmpdir(), 'rignet-robust-'));

interface Run { code: number | null; stdout: string; stderr: string }

function rignet(args: string[], timeoutMs: number): Promise<Run> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: timeoutMs, maxBuffer: 1 << 24 }, (error, stdout, stderr) => {
      resolve({ code: error ? (typeof error.code === 'number' ? error.code : null) : 0, stdout, stderr });
    });
  });
}

async function rigFile(file: InputFile, timeoutMs = 120_000): Promise<Run & { out: string }> {
  const input = join(dir, file.name), out = join(dir, `${file.name}.out.glb`);
  writeFileSync(input, new Uint8Array(file.data));
  return { ...(await rignet(['rig', input, '-o', out], timeoutMs)), out };
}

/** The refusal contract: exit 2, one line on stderr, "error: " + the case's message, no trace. */
function expectRefused(r: Run, message: RegExp) {
  expect(r.stderr).not.toMatch(/\n\s+at |Error:|\bNaN\b.*\n.*\bNaN\b/);
  const lines = r.stderr.split('\n').filter((l) => l !== '');
  expect(lines, r.stderr).toHaveLength(1);
  expect(lines[0]!.startsWith('error: ')).toBe(true);
  expect(lines[0]!.slice('error: '.length)).toMatch(message);
  expect(r.code, r.stderr).toBe(2);
}

describe.concurrent('refused while loading: exit 2 and one error line (no networks needed)', () => {
  it.each(REFUSED_CASES.filter((c) => c.stage === 'load'))('$title', async (c) => {
    expectRefused(await rigFile(await c.make(), 60_000), c.message);
  }, 60_000);
});

describe.skipIf(!haveModels)('after loading (needs models/onnx/*.onnx)', () => {
  it.each(REFUSED_CASES.filter((c) => c.stage === 'preprocess'))('refused: $title', async (c) => {
    expectRefused(await rigFile(await c.make()), c.message);
  }, 120_000);

  it.each(RIGGABLE_CASES)('rigged: $title', async (c) => {
    const file = await c.make();
    const r = await rigFile(file);
    if (c.mayRefuse && r.code === 2) return expectRefused(r, c.mayRefuse);
    expect(r.code, r.stderr).toBe(0);
    const lines = r.stderr.split('\n').filter((l) => l !== '');
    // Success may come with warnings and the skeleton's structural problems, one line each, and
    // nothing else: no error, no trace, no library's console note (GLTFExporter's go through
    // exportGlb's warnings).
    expect(r.stderr, r.stderr).not.toMatch(/^error|\n\s+at |Error:/m);
    for (const line of lines) expect(line, r.stderr).toMatch(/^(warning|problem): /);
    if (c.warns) expect(lines.some((l) => c.warns!.test(l.slice('warning: '.length))), r.stderr).toBe(true);
    const glb = readFileSync(r.out);
    expect((await validateGlb(glb)).errors).toBe(0); // the validator also rejects NaN / Inf floats
    // Read back: parseModel refuses a non-finite position; the skeleton and weights are checked here.
    const model = await parseModel([{ name: 'out.glb', data: glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength) as ArrayBuffer }]);
    const { skeleton, influences } = readSkeleton(model.object);
    for (const x of skeleton.joints) expect(Number.isFinite(x)).toBe(true);
    for (const w of influences.weights) expect(Number.isFinite(w) && w >= 0).toBe(true);
    const joints = Number(/: (\d+) joints/.exec(r.stdout)?.[1]);
    expect(skeleton.parents.length).toBe(joints);
    // `rig` ignores a rig already in the file: the output holds the predicted skeleton only.
    expect(skeleton.names.every((n) => /^joint_\d+$/.test(n)), skeleton.names.join(',')).toBe(true);
  }, 120_000);
});
