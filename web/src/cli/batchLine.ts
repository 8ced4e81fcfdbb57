/**
 * The batch form's report: one JSON line per file (`rignet rig DIR -o OUT`), the exit code of the
 * whole batch and its closing summary. The one place the line's fields are defined.
 *
 *   {"file":"in/a.glb","status":"ok","output":"out/a.glb","joints":22,"vertices":4968,"problems":0,"warnings":0,"seconds":3.031}
 *   {"file":"in/b.obj","status":"refused","output":"out/b.glb","joints":null,"vertices":null,"problems":null,"warnings":null,"seconds":0.004,"code":"LOAD","reason":"b.obj: file is empty"}
 *
 * status: ok (rigged, written), skipped (the output was already there; --force rigs it again),
 * refused (the input is bad: the single-file form's exit 2), failed (ours: an internal error, a
 * worker that crashed, or no result within the per-file time limit).
 */
import { RigError } from '../base/rigError.ts';
import { LoadError } from '../load/loadError.ts';
import { UsageError } from './cliArgs.ts';
import { errorLine, exitCodeFor } from './exitCode.ts';

export type BatchStatus = 'ok' | 'skipped' | 'refused' | 'failed';

/** One file of a batch: which model, and where its rigged file goes. */
export interface BatchFile {
  /** The model file, as listed (a path under a directory given, or a file given). */
  file: string;
  /** The rigged GLB (or VRM) it is written to. */
  output: string;
}

export interface BatchLine {
  file: string;
  status: BatchStatus;
  output: string;
  /** Joints of the rig (ok only; null otherwise). */
  joints: number | null;
  vertices: number | null;
  /** How many structural problems the check found in the rig (ok only). */
  problems: number | null;
  /** How many warnings the load, rig and export gave (ok only). */
  warnings: number | null;
  /** Seconds from the file's start to its line (0 for skipped). */
  seconds: number;
  /** Refused / failed: the error's code (a RigError code, LOAD, USAGE, TIMEOUT, WORKER_EXIT, WORKER_START, INTERNAL). */
  code?: string;
  /** Refused / failed / skipped: why, one line. */
  reason?: string;
}

/** Codes of the failures the batch itself detects (not the pipeline's). */
export type BatchFailure = 'TIMEOUT' | 'WORKER_EXIT' | 'WORKER_START';

const seconds = (s: number) => Math.round(s * 1000) / 1000;
const notRigged = { joints: null, vertices: null, problems: null, warnings: null } as const;

export function okLine(f: BatchFile, rig: { joints: number; vertices: number; problems: number; warnings: number }, s: number): BatchLine {
  return { file: f.file, status: 'ok', output: f.output, joints: rig.joints, vertices: rig.vertices, problems: rig.problems, warnings: rig.warnings, seconds: seconds(s) };
}

export function skippedLine(f: BatchFile): BatchLine {
  return { file: f.file, status: 'skipped', output: f.output, ...notRigged, seconds: 0, reason: 'the output exists (--force rigs it again)' };
}

/** The line of a file whose rig threw: refused where the single-file form would exit 2, else failed. */
export function errorToLine(f: BatchFile, error: unknown, s: number): BatchLine {
  const status = exitCodeFor(error) === 2 ? 'refused' : 'failed';
  const code = error instanceof RigError ? error.code : error instanceof LoadError ? 'LOAD' : error instanceof UsageError ? 'USAGE' : 'INTERNAL';
  return { file: f.file, status, output: f.output, ...notRigged, seconds: seconds(s), code, reason: errorLine(error).slice('error: '.length) };
}

export function failedLine(f: BatchFile, code: BatchFailure, reason: string, s: number): BatchLine {
  return { file: f.file, status: 'failed', output: f.output, ...notRigged, seconds: seconds(s), code, reason };
}

export function formatLine(line: BatchLine): string {
  return `${JSON.stringify(line)}\n`;
}

/** 0 when every file was rigged (now or before: skipped), 1 when any failed, else 2 when any was refused. */
export function batchExitCode(lines: readonly BatchLine[]): 0 | 1 | 2 {
  if (lines.some((l) => l.status === 'failed')) return 1;
  return lines.some((l) => l.status === 'refused') ? 2 : 0;
}

/** The closing stderr line: "rignet rig: 62 ok, 1 skipped, 1 refused, 0 failed of 64 files in 81.2 s (47.3 models/min)". */
export function batchSummary(lines: readonly BatchLine[], wallSeconds: number): string {
  const count = (s: BatchStatus) => lines.filter((l) => l.status === s).length;
  const rigged = count('ok');
  const rate = wallSeconds > 0 && rigged > 0 ? ` (${((60 * rigged) / wallSeconds).toFixed(1)} models/min)` : '';
  return `rignet rig: ${rigged} ok, ${count('skipped')} skipped, ${count('refused')} refused, ${count('failed')} failed of ${lines.length} file${lines.length === 1 ? '' : 's'} in ${wallSeconds.toFixed(1)} s${rate}`;
}
