// `rignet rig DIR -o OUT` as a user runs it (a child process): worker threads over a directory with
// good and broken files, the re-run that skips what is done, --force, --shard, and a worker that
// crashes or hangs on a file (RIGNET_BATCH_FAULT, honoured only by the batch's worker entry).
// Needs the committed networks; skips with the reason when they are absent.
import { execFile } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { BatchLine } from '../../../web/src/cli/batchLine';
import { validateGlb } from '../../../web/src/export/validateGlb';
import { box, stlBinary } from '../../fixtures/badInputs';

const BIN = fileURLToPath(new URL('../../../bin/rignet.mjs', import.meta.url));
const SAMPLES = fileURLToPath(new URL('../../../web/public/samples/', import.meta.url));
const MODELS = ['joint', 'bone', 'root', 'skin'].map((n) => fileURLToPath(new URL(`../../../models/onnx/${n}.onnx`, import.meta.url)));
const haveModels = MODELS.every(existsSync);

interface Run { code: number | null; stdout: string; stderr: string }

function rignet(args: string[], env: Record<string, string> = {}): Promise<Run> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], { encoding: 'utf8', timeout: 240_000, env: { ...process.env, ...env } }, (error, stdout, stderr) => {
      resolve({ code: error ? (typeof error.code === 'number' ? error.code : null) : 0, stdout, stderr });
    });
  });
}

const parseLines = (text: string): BatchLine[] => text.split('\n').filter((l) => l !== '').map((l) => JSON.parse(l) as BatchLine);
const byName = (lines: BatchLine[]) => Object.fromEntries(lines.map((l) => [l.file.split('/').pop()!, l]));

describe.skipIf(!haveModels)('rignet rig over a directory (needs models/onnx/*.onnx)', () => {
  const root = mkdtempSync(join(tmpdir(), 'rignet-batch-'));
  const input = join(root, 'in'), out = join(root, 'out');
  mkdirSync(input);
  for (const name of ['humanoid.glb', 'quadruped.glb', 'humanoid_rig.txt']) copyFileSync(join(SAMPLES, name), join(input, name));
  writeFileSync(join(input, 'empty.glb'), '');
  writeFileSync(join(input, 'garbage.obj'), Uint8Array.from({ length: 3000 }, (_, i) => (i * 7919) % 251));

  it('rigs every good file with --jobs 2: two outputs, a line per model with its status, exit 2 for the refused', async () => {
    const r = await rignet(['rig', input, '-o', out, '--jobs', '2']);
    expect(r.code, r.stderr).toBe(2);
    const lines = parseLines(r.stdout);
    expect(lines).toHaveLength(4); // the rig .txt is no model
    const l = byName(lines);
    for (const name of ['humanoid.glb', 'quadruped.glb']) {
      expect(l[name]).toMatchObject({ status: 'ok', output: join(out, name) });
      expect(l[name]!.joints).toBeGreaterThanOrEqual(2);
      expect(l[name]!.vertices).toBeGreaterThan(3000);
      expect(typeof l[name]!.problems).toBe('number');
      expect(l[name]!.seconds).toBeGreaterThan(0);
      expect(l[name]!.reason).toBeUndefined();
    }
    expect(l['empty.glb']).toMatchObject({ status: 'refused', code: 'LOAD', reason: 'empty.glb: file is empty', joints: null });
    expect(l['garbage.obj']).toMatchObject({ status: 'refused', code: 'LOAD', output: join(out, 'garbage.glb') });
    expect(l['garbage.obj']!.reason).toMatch(/^garbage\.obj: /);
    expect(readdirSync(out).sort()).toEqual(['humanoid.glb', 'quadruped.glb']); // no half-written file left
    expect((await validateGlb(readFileSync(join(out, 'humanoid.glb')))).errors).toBe(0);
    expect(r.stderr.trim().split('\n').pop()).toMatch(/^rignet rig: 2 ok, 0 skipped, 2 refused, 0 failed of 4 files in [\d.]+ s/);
  }, 240_000);

  it('a re-run skips the files already rigged (status "skipped") and tries the refused again; --results takes the lines', async () => {
    const before = statSync(join(out, 'humanoid.glb')).mtimeMs;
    const results = join(root, 'lines.jsonl');
    const r = await rignet(['rig', input, '-o', out, '--results', results]);
    expect(r.code, r.stderr).toBe(2);
    expect(r.stdout).toBe('');
    const l = byName(parseLines(readFileSync(results, 'utf8')));
    expect(Object.keys(l).sort()).toEqual(['empty.glb', 'garbage.obj', 'humanoid.glb', 'quadruped.glb']);
    expect(l['humanoid.glb']).toMatchObject({ status: 'skipped', seconds: 0 });
    expect(l['quadruped.glb']!.status).toBe('skipped');
    expect(l['empty.glb']!.status).toBe('refused');
    expect(statSync(join(out, 'humanoid.glb')).mtimeMs).toBe(before);
  }, 240_000);

  it('--force rigs a done file again; --shard 0/2 takes the 1st and 3rd of the sorted list', async () => {
    const before = statSync(join(out, 'humanoid.glb')).mtimeMs;
    // Sorted: empty.glb, garbage.obj, humanoid.glb, quadruped.glb.
    const r = await rignet(['rig', input, '-o', out, '--force', '--shard', '0/2']);
    expect(r.code, r.stderr).toBe(2);
    const l = byName(parseLines(r.stdout));
    expect(Object.keys(l).sort()).toEqual(['empty.glb', 'humanoid.glb']);
    expect(l['humanoid.glb']!.status).toBe('ok');
    expect(statSync(join(out, 'humanoid.glb')).mtimeMs).toBeGreaterThan(before);
    const rest = await rignet(['rig', input, '-o', out, '--shard', '1/2']);
    expect(parseLines(rest.stdout).map((x) => [x.file.split('/').pop(), x.status]).sort()).toEqual([['garbage.obj', 'refused'], ['quadruped.glb', 'skipped']]);
  }, 240_000);

  it('a file whose worker crashes or hangs is reported failed, a new worker rigs the rest: exit 1', async () => {
    const dir = join(root, 'faults'), faultOut = join(root, 'faults-out');
    mkdirSync(dir);
    for (const name of ['a-crash.stl', 'b-hang.stl', 'c-good.stl']) writeFileSync(join(dir, name), new Uint8Array(stlBinary(box())));
    const r = await rignet(['rig', dir, '-o', faultOut, '--jobs', '1', '--timeout', '15'], { RIGNET_BATCH_FAULT: 'crash:a-crash.stl,hang:b-hang.stl' });
    expect(r.code, r.stderr).toBe(1);
    const lines = parseLines(r.stdout);
    // One worker at a time: the lines come in list order.
    expect(lines.map((x) => [x.file.split('/').pop(), x.status, x.code])).toEqual([
      ['a-crash.stl', 'failed', 'WORKER_EXIT'],
      ['b-hang.stl', 'failed', 'TIMEOUT'],
      ['c-good.stl', 'ok', undefined],
    ]);
    expect(lines[0]!.reason).toMatch(/its worker stopped while rigging it \(injected crash on a-crash\.stl\)/);
    expect(lines[1]!.reason).toBe('no result within the per-file time limit of 15 s; its worker was stopped');
    expect(lines[1]!.seconds).toBeGreaterThanOrEqual(15);
    expect(readdirSync(faultOut)).toEqual(['c-good.glb']);
  }, 240_000);

  it('workers that cannot start (as without the networks) fail every file once, without a respawn loop: exit 1', async () => {
    const dir = join(root, 'nostart');
    mkdirSync(dir);
    for (const name of ['p.stl', 'q.stl', 'r.stl']) writeFileSync(join(dir, name), new Uint8Array(stlBinary(box())));
    const r = await rignet(['rig', dir, '-o', join(root, 'nostart-out'), '--jobs', '2'], { RIGNET_BATCH_FAULT: 'start' });
    expect(r.code, r.stderr).toBe(1);
    const lines = parseLines(r.stdout);
    expect(lines.map((x) => [x.file.split('/').pop(), x.status, x.code]).sort()).toEqual([
      ['p.stl', 'failed', 'WORKER_START'], ['q.stl', 'failed', 'WORKER_START'], ['r.stl', 'failed', 'WORKER_START'],
    ]);
    expect(lines[0]!.reason).toBe('the rigging worker could not start: injected start failure');
  }, 240_000);

  it('refuses batch usage errors before any work, with one error line and exit 2', async () => {
    const none = join(root, 'none');
    mkdirSync(none);
    writeFileSync(join(none, 'notes.txt'), '');
    for (const [args, message] of [
      [[input, '-o', join(root, 'x.glb'), '--jobs', '2'], 'error: rig: a batch writes one file per model into a directory: --out DIR, not ' + join(root, 'x.glb')],
      [[input, '-o', out, '--jobs', '0'], 'error: rig: --jobs must be a number >= 1 and <= 256, not "0"'],
      [[input, '-o', out, '--shard', '3/3'], 'error: rig: --shard must be I/N with 0 <= I < N (e.g. 0/4), not "3/3"'],
      [[input, '-o', out, '--json', 's.json'], 'error: rig: --json is for one model; a batch writes a JSON line per file (stdout or --results FILE)'],
      [[none, '-o', out], `error: rig: no model files (OBJ, GLB/glTF, FBX, STL or PLY) in ${none}`],
    ] as const) {
      const r = await rignet(['rig', ...args]);
      expect(r.code).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr).toBe(`${message}\n`);
    }
  }, 240_000);
});
