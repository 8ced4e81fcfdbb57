/**
 * `rignet rig` over many files: `rignet rig DIR... MODEL... -o OUT_DIR [--jobs N]`. The batch form
 * is chosen by a directory among the inputs, a batch option (--jobs --shard --force --results
 * --timeout) or an --out that is a directory (exists, or ends in "/"); anything else is the
 * single-file form of rigCommand.ts, unchanged.
 *
 * Lists the models (batchInputs.ts), keeps this shard's, skips those whose output exists (unless
 * --force), rigs the rest in worker threads (batchRig.ts) and writes one JSON line per file
 * (batchLine.ts) to stdout or --results FILE, then one summary line on stderr. Exit 0 when every
 * file was rigged (now or by an earlier run), 1 when any failed, else 2 when any was refused.
 */
import { closeSync, existsSync, openSync, statSync, writeSync } from 'node:fs';
import { mkdir } from 'node:fs/promises';
import { dirname } from 'node:path';
import { SUPPORTED_FORMATS_TEXT } from '../load/modelFormat.ts';
import { numberOption, UsageError, type OptionSpec, type ParsedCommand } from './cliArgs.ts';
import { listBatchInputs, shardOf } from './batchInputs.ts';
import { batchExitCode, batchSummary, formatLine, skippedLine, type BatchLine } from './batchLine.ts';
import { runBatch } from './batchRig.ts';
import { avatarRequest, rigOptions } from './rigCommand.ts';

export const BATCH_OPTIONS: OptionSpec = {
  jobs: { type: 'string', short: 'j' },
  shard: { type: 'string' },
  force: { type: 'boolean' },
  results: { type: 'string' },
  timeout: { type: 'string' },
};

export const BATCH_DETAILS = [
  'many files (a directory among the inputs, an --out directory or any option below; docs/BATCH.md):',
  '                        one JSON line per file on stdout; exit 0 all rigged, 2 some refused, 1 some failed',
  '  -j, --jobs N          rig N files at a time, one worker thread each (default 1; about one per core)',
  '  --shard I/N           only the files I, I+N, I+2N, ... of the sorted list (0 <= I < N; one pod of N)',
  '  --force               rig again the files whose output exists (default: skip them, status "skipped")',
  '  --results FILE        write the JSON lines to FILE instead of stdout',
  '  --timeout S           per-file time limit in seconds (default 600): past it the file fails, its worker is replaced',
];

const DEFAULT_TIMEOUT_S = 600;

const isDirectory = (path: string) => statSync(path, { throwIfNoEntry: false })?.isDirectory() ?? false;

export function isBatchRig(args: ParsedCommand): boolean {
  const v = args.values;
  if (Object.keys(BATCH_OPTIONS).some((o) => v[o] !== undefined)) return true;
  if (typeof v.out === 'string' && v.out !== '' && (/[\\/]$/.test(v.out) || isDirectory(v.out))) return true;
  return args.positionals.some(isDirectory);
}

function integerOption(name: string, value: unknown, fallback: number, min: number, max: number): number {
  const n = numberOption('rig', name, value, fallback, min, max);
  if (!Number.isInteger(n)) throw new UsageError(`rig: --${name} must be a whole number, not "${String(value)}"`);
  return n;
}

/** --shard I/N, e.g. "--shard $JOB_COMPLETION_INDEX/8". */
export function parseShard(value: unknown): { index: number; count: number } | undefined {
  if (value === undefined) return undefined;
  const m = typeof value === 'string' ? /^(\d+)\/(\d+)$/.exec(value.trim()) : null;
  const shard = m ? { index: Number(m[1]), count: Number(m[2]) } : undefined;
  if (!shard || shard.count < 1 || shard.index >= shard.count) {
    throw new UsageError(`rig: --shard must be I/N with 0 <= I < N (e.g. 0/4), not "${String(value)}"`);
  }
  return shard;
}

export async function runBatchRig(args: ParsedCommand): Promise<number> {
  const started = performance.now();
  const v = args.values;
  const out = v.out;
  if (typeof out !== 'string' || out === '') throw new UsageError('rig: a batch needs --out DIR, the directory the rigged files go in');
  if (/\.(glb|vrm)$/i.test(out)) throw new UsageError(`rig: a batch writes one file per model into a directory: --out DIR, not ${out}`);
  if (v.json !== undefined) throw new UsageError('rig: --json is for one model; a batch writes a JSON line per file (stdout or --results FILE)');
  if (args.positionals.length === 0) throw new UsageError('rig: give the model files or directories to rig');
  const jobs = integerOption('jobs', v.jobs, 1, 1, 256);
  const timeoutMs = 1000 * numberOption('rig', 'timeout', v.timeout, DEFAULT_TIMEOUT_S, 0.001, 7 * 24 * 3600);
  const shard = parseShard(v.shard);
  // Bad options are a usage error now, not one refused line per file.
  rigOptions(args);
  await avatarRequest('rig', { values: v, positionals: args.positionals.slice(0, 1) });

  const all = await listBatchInputs(args.positionals, out, v.profile === 'vrm' ? '.vrm' : '.glb');
  if (all.length === 0) throw new UsageError(`rig: no model files (${SUPPORTED_FORMATS_TEXT}) in ${args.positionals.join(' ')}`);
  const mine = shard ? shardOf(all, shard) : all;
  await mkdir(out, { recursive: true });

  if (typeof v.results === 'string') await mkdir(dirname(v.results), { recursive: true });
  const results = typeof v.results === 'string' ? openSync(v.results, 'w') : undefined;
  const lines: BatchLine[] = [];
  const write = (line: BatchLine) => {
    lines.push(line);
    if (results === undefined) process.stdout.write(formatLine(line));
    else writeSync(results, formatLine(line));
  };
  try {
    const todo = mine.filter((input) => {
      if (v.force || !existsSync(input.output)) return true;
      write(skippedLine(input));
      return false;
    });
    await runBatch(todo, { jobs, timeoutMs, setup: { values: v }, onLine: write });
  } finally {
    if (results !== undefined) closeSync(results);
  }
  process.stderr.write(`${batchSummary(lines, (performance.now() - started) / 1000)}\n`);
  return batchExitCode(lines);
}
