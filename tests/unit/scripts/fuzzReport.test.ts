// wasm/fuzz/fuzz_report.mjs, which scripts/fuzz --md runs after each target: a row per run in the
// document's table of runs, read from libFuzzer's log, the table made when it is not there yet.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const REPORT = fileURLToPath(new URL('../../../wasm/fuzz/fuzz_report.mjs', import.meta.url));
const LOG = [
  '#1024\tpulse  cov: 10 ft: 12 corp: 3/100b exec/s: 512 rss: 40Mb',
  '#2048\tDONE   cov: 3543 ft: 19049 corp: 1472/5990Kb lim: 5245 exec/s: 5 rss: 525Mb',
  'stat::number_of_executed_units: 18827',
  'stat::average_exec_per_sec:     5',
  'stat::peak_rss_mb:              525',
].join('\n');

describe('fuzz_report.mjs', () => {
  const dir = mkdtempSync(join(tmpdir(), 'rignet-fuzz-report-'));
  const doc = join(dir, 'ROBUSTNESS.md');
  const log = join(dir, 'x_fuzzer.log');
  writeFileSync(log, LOG);
  const report = (status: string) => execFileSync(process.execPath, [REPORT, doc, 'x_fuzzer', '3600', log, status, 'abcdef0123'], { encoding: 'utf8' });

  it('makes the table under its heading, then adds a row per run below the last', () => {
    writeFileSync(doc, '# Robustness\n\nText.\n');
    report('0');
    report('77');
    const lines = readFileSync(doc, 'utf8').split('\n');
    const at = lines.indexOf('### Fuzzing runs');
    expect(at).toBeGreaterThan(0);
    const rows = lines.slice(at + 1).filter((l) => l.startsWith('|'));
    expect(rows).toHaveLength(4);  // head, rule, two runs
    expect(rows[2]).toMatch(/\| abcdef0 \| `x_fuzzer` \| 3,600 \| 18,827 \(5\) \| 3,543 \/ 19,049 \| 1,472 \| 525 MB \| none \|$/);
    expect(rows[3]).toMatch(/\| a crash \(exit 77\)/);
    expect(lines.slice(0, 3)).toEqual(['# Robustness', '', 'Text.']);
  });
});
