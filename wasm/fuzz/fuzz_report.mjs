#!/usr/bin/env node
// One fuzzing run's row in docs/ROBUSTNESS.md: scripts/fuzz calls it after each target with
// `--md FILE`, so the table of runs is written by the script that ran them. Reads libFuzzer's log
// (-print_final_stats=1: executions, exec/s, peak RSS; the last status line: coverage and corpus)
// and appends a row under RUNS_HEADING (the heading and the table head are added when absent).
// Plain Node, no dependencies.
//   node wasm/fuzz/fuzz_report.mjs FILE TARGET SECONDS LOG STATUS COMMIT
import { existsSync, readFileSync, writeFileSync } from 'node:fs';

const RUNS_HEADING = '### Fuzzing runs';
const TABLE_HEAD = [
  '| date (UTC) | commit | target | seconds | executions (per s) | coverage: edges / features | corpus | peak RSS | findings |',
  '|---|---|---|---|---|---|---|---|---|',
];

const [file, target, seconds, log, status, commit] = process.argv.slice(2);
if (!file || !target || !seconds || !log || status === undefined) {
  console.error('usage: fuzz_report.mjs FILE TARGET SECONDS LOG STATUS COMMIT');
  process.exit(2);
}
const text = existsSync(log) ? readFileSync(log, 'utf8') : '';
const stat = (name) => new RegExp(`^stat::${name}:\\s*(\\d+)`, 'm').exec(text)?.[1];
const done = [...text.matchAll(/^#(\d+)\s+DONE\s+cov: (\d+) ft: (\d+) corp: (\d+)\//gm)].at(-1);
const n = (x) => (x === undefined ? '–' : Number(x).toLocaleString('en'));
const row = `| ${new Date().toISOString().slice(0, 16).replace('T', ' ')} | ${(commit ?? '').slice(0, 7)} | \`${target}\` | ${n(seconds)} | ` +
  `${n(stat('number_of_executed_units'))} (${n(stat('average_exec_per_sec'))}) | ${done ? `${n(done[2])} / ${n(done[3])}` : '–'} | ` +
  `${done ? n(done[4]) : '–'} | ${stat('peak_rss_mb') ? `${n(stat('peak_rss_mb'))} MB` : '–'} | ` +
  `${status === '0' ? 'none' : `a crash (exit ${status}): its input is kept, a regression test is due`} |`;

const doc = readFileSync(file, 'utf8').replace(/\n+$/, '').split('\n');
let at = doc.indexOf(RUNS_HEADING);
if (at < 0) {
  doc.push('', RUNS_HEADING);
  at = doc.length - 1;
}
// The table: the first table row after the heading (blank lines between); made when there is none.
let start = at + 1;
while (start < doc.length && doc[start].trim() === '') start++;
if (start >= doc.length || !doc[start].startsWith('|')) {
  doc.splice(at + 1, 0, '', ...TABLE_HEAD);
  start = at + 2;
}
let end = start;
while (end < doc.length && doc[end].startsWith('|')) end++;
doc.splice(end, 0, row);
writeFileSync(file, doc.join('\n') + '\n');
console.log(row);
