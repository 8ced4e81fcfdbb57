// `rignet bench memory`'s section of docs/BENCHMARKS.md: per mesh and stage the measured peaks
// beside the estimate with their ratio, spliced into the file in place of its old section (or
// before the notes), the rest of the file kept.
import { describe, expect, it } from 'vitest';
import { formatMemorySection, keepOtherSections, MEMORY_HEADING, sectionOf, spliceSection } from '../../../web/src/bench/benchReport';
import type { MemoryRun } from '../../../web/src/bench/memoryBench';
import { estimateMemory, MEMORY_STAGES } from '../../../web/src/rig/memoryEstimate';

const MiB = 2 ** 20;

function run(vertices: number, joints: number, fixedJoints?: number): MemoryRun {
  const estimate = estimateMemory({ vertices, faces: 2 * vertices, joints });
  return {
    vertices, faces: 2 * vertices, fileBytes: 24 * vertices, netVertices: 3000, joints, fixedJoints,
    baseline: { rss: 400 * MiB, coreHeap: 32 * MiB, netsHeap: 20 * MiB, arrayBuffers: MiB },
    measured: MEMORY_STAGES.map((stage, i) => ({ stage, coreHeap: (32 + 100 * i) * MiB, netsHeap: 40 * MiB, js: 10 * MiB, v8: MiB, rss: (200 + 100 * i) * MiB })),
    estimate, seconds: 12.5,
  };
}

describe('memory section', () => {
  const section = formatMemorySection({ info: ['- command: `rignet bench memory`'], runs: [run(100_000, 47), run(100_000, 200, 200)] });

  it('has a row per mesh and stage, measured beside the estimate, and a summary with the ratios', () => {
    expect(section.slice(0, 3)).toEqual([MEMORY_HEADING, '', '- command: `rignet bench memory`']);
    const rows = section.filter((l) => /^\| (100,000 v[^|]*|) \| (load|preprocess|networks|skinning|export) \|/.test(l));
    expect(rows).toHaveLength(10);
    const e = estimateMemory({ vertices: 100_000, faces: 200_000, joints: 47 });
    const exportRow = rows[4]!;
    expect(exportRow).toContain(`| export | 432 / ${(e.stages[4]!.coreHeap / MiB).toFixed(0)} | 20 / `);
    expect(exportRow).toContain(`| 600 / ${(e.stages[4]!.total / MiB).toFixed(0)} | ${(e.stages[4]!.total / (600 * MiB)).toFixed(2)} |`);
    expect(rows[5]).toContain('200 joints (a chain)');
    expect(section.some((l) => l.startsWith(`| 100,000 v x 47 j | 12.5 | 600 | ${(e.total / MiB).toFixed(0)} | **${(e.total / (600 * MiB)).toFixed(2)}** |`))).toBe(true);
  });

  it('replaces its own section and keeps the rest; is added before the notes when new', () => {
    const doc = ['# Benchmarks', '', '## Pipeline', 'rows', '', '## Notes', '', '- shared', ''].join('\n');
    const added = spliceSection(doc, MEMORY_HEADING, section);
    expect(added.indexOf(MEMORY_HEADING)).toBeGreaterThan(added.indexOf('## Pipeline'));
    expect(added.indexOf(MEMORY_HEADING)).toBeLessThan(added.indexOf('## Notes'));
    expect(sectionOf(added, MEMORY_HEADING)).toEqual([...section]);
    const again = spliceSection(added, MEMORY_HEADING, [MEMORY_HEADING, '', 'new', '']);
    expect(sectionOf(again, MEMORY_HEADING)).toEqual([MEMORY_HEADING, '', 'new', '']);
    expect(again).toContain('## Pipeline\nrows');
    expect(again).toContain('## Notes\n\n- shared');
    expect(sectionOf(doc, MEMORY_HEADING)).toBeNull();
  });
});

describe('keepOtherSections', () => {
  const doc = ['# Benchmarks', '', '## Pipeline', 'old', '', '## Command line, wall clock', 'cli rows', '',
    '## First rig after navigation', 'first rig rows', '', MEMORY_HEADING, 'memory rows', '', '## Notes', ''].join('\n');
  it('keeps the sections a full run does not write, and replaces the ones it does', () => {
    const md = ['# Benchmarks', '', '## Pipeline', 'new', '', '## Notes', ''].join('\n');
    const out = keepOtherSections(md, doc, {});
    expect(out).toContain('new');
    expect(out).not.toContain('old');
    for (const kept of ['cli rows', 'first rig rows', 'memory rows']) expect(out).toContain(kept);
  });
  it('a first-rig section measured by this run wins over the file\'s', () => {
    const md = ['# Benchmarks', '', '## First rig after navigation', 'fresh', '', '## Notes', ''].join('\n');
    const out = keepOtherSections(md, doc, { firstRig: {} as never });
    expect(out).toContain('fresh');
    expect(out).not.toContain('first rig rows');
  });
});
