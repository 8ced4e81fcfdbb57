// The floors of web/src (README.md, Architecture): a folder may import from its own floor or any
// floor below, never from one above; the entry points never import each other; and the import
// graph of the folders has no cycle. Every import of every .ts under web/src is checked, type-only
// and dynamic ones included; a new folder must be given a floor here before it can be used.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

/** Lowest first. Folders on one floor may use each other (without a cycle), except the entry points. */
const FLOORS: readonly (readonly string[])[] = [
  ['base'],
  ['load'],
  ['core'],
  ['nets'],
  ['rig', 'check'],
  ['view', 'export', 'avatar'],
  ['pipeline'],
  ['eval', 'bench'],
  ['app', 'cli', 'embed', 'worker'],
];
const ENTRY_POINTS = new Set(['app', 'cli', 'embed', 'worker']);

interface ModuleImports {
  /** Path under web/src, e.g. "rig/rig.ts". */
  file: string;
  /** Relative specifiers as written, each with the web/src path it resolves to (null: outside web/src). */
  imports: { specifier: string; target: string | null }[];
}

const SRC = fileURLToPath(new URL('../../web/src/', import.meta.url));

function tsFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    return e.isDirectory() ? tsFiles(path) : e.name.endsWith('.ts') ? [path] : [];
  });
}

/** Every relative import of every module under web/src (static, type-only, re-exports, import()). */
function sourceModules(): ModuleImports[] {
  return tsFiles(SRC).map((path) => {
    const { importedFiles } = ts.preProcessFile(readFileSync(path, 'utf8'), true, true);
    const imports = importedFiles.filter((f) => f.fileName.startsWith('.')).map((f) => {
      const target = relative(SRC, resolve(dirname(path), f.fileName));
      return { specifier: f.fileName, target: target.startsWith('..') ? null : target.split(sep).join('/') };
    });
    return { file: relative(SRC, path).split(sep).join('/'), imports };
  });
}

function folderOf(path: string): string {
  return path.includes('/') ? path.slice(0, path.indexOf('/')) : '';
}

/** The problems of a set of modules, one line each naming the file and the import. */
function architectureProblems(modules: readonly ModuleImports[], floors = FLOORS, entryPoints = ENTRY_POINTS): string[] {
  const floorOf = new Map(floors.flatMap((folders, floor) => folders.map((f) => [f, floor] as const)));
  const problems: string[] = [];
  const edges = new Map<string, Map<string, string>>();  // folder -> folder it imports -> first file:import doing so
  for (const m of modules) {
    const from = folderOf(m.file);
    const fromFloor = floorOf.get(from);
    if (fromFloor === undefined) {
      problems.push(`${m.file}: the folder "${from || '(web/src itself)'}" is on no floor`);
      continue;
    }
    for (const { specifier, target } of m.imports) {
      if (target === null) continue;
      const to = folderOf(target);
      if (to === from) continue;
      const toFloor = floorOf.get(to);
      const where = `${m.file} imports '${specifier}'`;
      if (toFloor === undefined) problems.push(`${where}: the folder "${to || '(web/src itself)'}" is on no floor`);
      else if (toFloor > fromFloor) problems.push(`${where}: ${to}/ is on a higher floor than ${from}/`);
      else if (toFloor === fromFloor && entryPoints.has(from)) problems.push(`${where}: entry points do not import each other`);
      if (!edges.has(from)) edges.set(from, new Map());
      if (!edges.get(from)!.has(to)) edges.get(from)!.set(to, where);
    }
  }
  for (const cycle of folderCycles(edges)) {
    const steps = cycle.map((f, i) => edges.get(f)!.get(cycle[(i + 1) % cycle.length]!)!);
    problems.push(`folder cycle ${[...cycle, cycle[0]].join(' -> ')}: ${steps.join('; ')}`);
  }
  return problems;
}

/** One cycle per strongly connected component of more than one folder (Tarjan), in import order. */
function folderCycles(edges: Map<string, Map<string, string>>): string[][] {
  const index = new Map<string, number>(), low = new Map<string, number>();
  const stack: string[] = [], onStack = new Set<string>(), cycles: string[][] = [];
  const visit = (v: string) => {
    index.set(v, index.size);
    low.set(v, index.get(v)!);
    stack.push(v);
    onStack.add(v);
    for (const w of edges.get(v)?.keys() ?? []) {
      if (!index.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) !== index.get(v)) return;
    const component: string[] = [];
    for (let w = stack.pop()!; ; w = stack.pop()!) {
      onStack.delete(w);
      component.push(w);
      if (w === v) break;
    }
    if (component.length > 1) cycles.push(pathThrough(new Set(component), v, edges));
  };
  for (const v of [...edges.keys()].sort()) if (!index.has(v)) visit(v);
  return cycles;
}

/** A cycle from `start` back to it inside one component (breadth first: the shortest). */
function pathThrough(component: Set<string>, start: string, edges: Map<string, Map<string, string>>): string[] {
  const previous = new Map<string, string>();
  const queue = [start];
  while (queue.length) {
    const v = queue.shift()!;
    for (const w of edges.get(v)?.keys() ?? []) {
      if (!component.has(w)) continue;
      if (w === start) {
        const path = [v];
        while (path[0] !== start) path.unshift(previous.get(path[0]!)!);
        return path;
      }
      if (!previous.has(w)) {
        previous.set(w, v);
        queue.push(w);
      }
    }
  }
  return [start];
}

describe('architecture', () => {
  it('every folder of web/src is on a floor, and every floor is a folder', () => {
    const folders = readdirSync(SRC, { withFileTypes: true }).filter((e) => e.isDirectory()).map((e) => e.name).sort();
    expect(folders).toEqual(FLOORS.flat().slice().sort());
  });

  it('no module imports from a higher floor or a sibling entry point, and the folders have no cycle', () => {
    const modules = sourceModules();
    expect(modules.length).toBeGreaterThan(100);
    expect(architectureProblems(modules)).toEqual([]);
  });

  it('reports a back-arrow, an entry point importing another, an unknown folder and a cycle', () => {
    const floors = [['base'], ['load', 'export'], ['app', 'cli']];
    const entries = new Set(['app', 'cli']);
    const m = (file: string, ...targets: string[]) => ({ file, imports: targets.map((t) => ({ specifier: `../${t}`, target: t })) });
    expect(architectureProblems([m('base/a.ts', 'base/b.ts'), m('load/x.ts', 'base/a.ts'), m('app/main.ts', 'load/x.ts', 'base/a.ts')], floors, entries)).toEqual([]);
    expect(architectureProblems([m('base/types.ts', 'load/x.ts')], floors, entries))
      .toEqual(["base/types.ts imports '../load/x.ts': load/ is on a higher floor than base/"]);
    expect(architectureProblems([m('app/main.ts', 'cli/args.ts')], floors, entries))
      .toEqual(["app/main.ts imports '../cli/args.ts': entry points do not import each other"]);
    expect(architectureProblems([m('lab/try.ts', 'base/a.ts'), m('base/a.ts', 'lab/try.ts')], floors, entries)).toEqual([
      'lab/try.ts: the folder "lab" is on no floor',
      "base/a.ts imports '../lab/try.ts': the folder \"lab\" is on no floor",
    ]);
    expect(architectureProblems([m('load/x.ts', 'export/y.ts'), m('export/y.ts', 'load/z.ts')], floors, entries)).toEqual([
      "folder cycle export -> load -> export: export/y.ts imports '../load/z.ts'; load/x.ts imports '../export/y.ts'",
    ]);
  });

  it('reads the imports as written: a back-arrow put into the real graph is found', () => {
    const modules = sourceModules();
    const base = modules.find((m) => m.file === 'base/types.ts')!;
    const broken = modules.map((m) => (m === base ? { ...m, imports: [...m.imports, { specifier: '../rig/rig.ts', target: 'rig/rig.ts' }] } : m));
    const problems = architectureProblems(broken);
    expect(problems).toContain("base/types.ts imports '../rig/rig.ts': rig/ is on a higher floor than base/");
    expect(problems.filter((p) => p.startsWith('folder cycle base -> rig -> base'))).toHaveLength(1);
  });
});
