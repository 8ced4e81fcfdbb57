/**
 * RigNet's rig_info text format, one record per line, fields separated by whitespace:
 *   joints <name> <x> <y> <z>      a joint and its position (the mesh's units and frame)
 *   root <name>                    the root joint
 *   skin <vertex> <joint> <weight> [<joint> <weight> ...]   the weights of one vertex
 *   hier <parent> <child>          a bone
 * The reference writes joints, root, skin, hier in that order; the parser takes any order. Names
 * cannot hold whitespace, so formatRigInfo writes them as boneNames() makes them.
 */
import { RigError } from '../base/rigError.ts';
import type { SkinInfluences, Skeleton } from '../base/types.ts';
import { boneNames } from '../load/boneNames.ts';

export interface RigInfo {
  skeleton: Skeleton;
  /** #V x k, V = 1 + the largest vertex with a skin line; empty (V = 0) when there are none. */
  influences: SkinInfluences;
}

/** skeleton + influences (#V x k, weight 0 slots skipped) -> rig_info text, one line each, "\n" ends. */
export function formatRigInfo(skeleton: Skeleton, influences: SkinInfluences): string {
  const names = boneNames(skeleton.names);
  const { joints } = skeleton;
  const lines: string[] = [];
  for (let j = 0; j < names.length; j++) {
    lines.push(`joints ${names[j]} ${num(joints[3 * j]!)} ${num(joints[3 * j + 1]!)} ${num(joints[3 * j + 2]!)}`);
  }
  lines.push(`root ${names[skeleton.root]}`);
  const { k } = influences;
  for (let v = 0; v < influences.weights.length / k; v++) {
    let line = `skin ${v}`;
    for (let s = 0; s < k; s++) {
      const w = influences.weights[v * k + s]!;
      if (w > 0) line += ` ${names[influences.joints[v * k + s]!]} ${w.toFixed(6)}`;
    }
    lines.push(line);
  }
  // Bones parents-first from the root, as the reference walks its tree.
  for (const j of breadthFirst(skeleton.parents, skeleton.root)) {
    const p = skeleton.parents[j]!;
    if (p >= 0) lines.push(`hier ${names[p]} ${names[j]}`);
  }
  return lines.join('\n') + '\n';
}

/** rig_info text -> skeleton + influences (weights sorted descending, renormalised to sum 1).
 * Throws a RigError naming the line for anything malformed or inconsistent. */
export function parseRigInfo(text: string): RigInfo {
  const jointIndex = new Map<string, number>();
  const positions: number[] = [];
  const jointLine: number[] = [];
  let root: { name: string; line: number } | null = null;
  const bones: { parent: string; child: string; line: number }[] = [];
  const skin = new Map<number, { line: number; pairs: [string, number][] }>();

  const rows = text.split(/\r?\n/);
  for (let i = 0; i < rows.length; i++) {
    const raw = rows[i]!;
    const line = i + 1;
    const fields = raw.trim().split(/\s+/);
    if (fields[0] === '') continue;
    const fail = (why: string): never => {
      throw rigInfoError(line, `${why} (read "${raw.trim().slice(0, 80)}")`);
    };
    switch (fields[0]) {
      case 'joints': {
        if (fields.length !== 5) fail('a joints line is "joints <name> <x> <y> <z>"');
        const name = fields[1]!;
        if (jointIndex.has(name)) fail(`joint ${name} is already defined on line ${jointLine[jointIndex.get(name)!]}`);
        const xyz = fields.slice(2).map(Number);
        if (!xyz.every(Number.isFinite)) fail(`joint ${name} has a position that is not three numbers`);
        jointIndex.set(name, jointLine.length);
        jointLine.push(line);
        positions.push(...xyz);
        break;
      }
      case 'root':
        if (fields.length !== 2) fail('a root line is "root <name>"');
        if (root) fail(`the root is already given on line ${root.line}`);
        root = { name: fields[1]!, line };
        break;
      case 'hier':
        if (fields.length !== 3) fail('a hier line is "hier <parent> <child>"');
        bones.push({ parent: fields[1]!, child: fields[2]!, line });
        break;
      case 'skin': {
        if (fields.length < 4 || fields.length % 2 !== 0) fail('a skin line is "skin <vertex> <joint> <weight> [<joint> <weight> ...]"');
        const v = Number(fields[1]);
        if (!Number.isInteger(v) || v < 0) fail(`"${fields[1]}" is not a vertex index`);
        if (skin.has(v)) fail(`vertex ${v} already has a skin line (line ${skin.get(v)!.line})`);
        const pairs: [string, number][] = [];
        for (let f = 2; f < fields.length; f += 2) {
          const w = Number(fields[f + 1]);
          if (!Number.isFinite(w) || w < 0) fail(`weight "${fields[f + 1]}" of joint ${fields[f]} is not a number >= 0`);
          pairs.push([fields[f]!, w]);
        }
        skin.set(v, { line, pairs });
        break;
      }
      default:
        fail(`unknown record "${fields[0]}"; expected joints, root, hier or skin`);
    }
  }

  const jointCount = jointLine.length;
  if (jointCount === 0) throw rigInfoError(null, 'no joints lines');
  if (!root) throw rigInfoError(null, 'no root line');
  const rootLine = root;
  const rootIndex = jointIndex.get(rootLine.name);
  if (rootIndex === undefined) throw rigInfoError(rootLine.line, `root ${rootLine.name} is not a joint`);

  const parents = new Int32Array(jointCount).fill(-1);
  const parentLine = new Int32Array(jointCount);
  for (const { parent, child, line } of bones) {
    const p = jointIndex.get(parent);
    const c = jointIndex.get(child);
    if (p === undefined || c === undefined) throw rigInfoError(line, `bone ${parent} -> ${child} names an unknown joint ${p === undefined ? parent : child}`);
    if (c === rootIndex) throw rigInfoError(line, `the root ${child} cannot have a parent`);
    if (parents[c] !== -1) throw rigInfoError(line, `joint ${child} already has parent on line ${parentLine[c]}`);
    parents[c] = p;
    parentLine[c] = line;
  }
  for (let j = 0; j < jointCount; j++) {
    if (j === rootIndex) continue;
    if (parents[j] === -1) throw rigInfoError(jointLine[j]!, `joint ${nameOf(jointIndex, j)} has no parent (no hier line) and is not the root`);
    // Every joint must reach the root; a cycle never does.
    let steps = 0;
    for (let a: number = j; a !== rootIndex; a = parents[a]!) {
      if (++steps > jointCount) throw rigInfoError(parentLine[j]!, `joint ${nameOf(jointIndex, j)} is in a loop of hier lines`);
    }
  }

  const vertexCount = skin.size === 0 ? 0 : Math.max(...skin.keys()) + 1;
  let k = 1;
  for (const { pairs } of skin.values()) k = Math.max(k, pairs.length);
  const joints = new Uint16Array(vertexCount * k);
  const weights = new Float32Array(vertexCount * k);
  for (let v = 0; v < vertexCount; v++) {
    const entry = skin.get(v);
    if (!entry) throw rigInfoError(null, `vertex ${v} has no skin line (skin lines go up to vertex ${vertexCount - 1})`);
    const merged = new Map<number, number>();
    for (const [name, w] of entry.pairs) {
      const j = jointIndex.get(name);
      if (j === undefined) throw rigInfoError(entry.line, `vertex ${v} is weighted to unknown joint ${name}`);
      merged.set(j, (merged.get(j) ?? 0) + w);
    }
    const sorted = [...merged].sort((a, b) => b[1] - a[1] || a[0] - b[0]);
    const sum = sorted.reduce((s, [, w]) => s + w, 0);
    if (!(sum > 0)) throw rigInfoError(entry.line, `vertex ${v} has weights summing to 0`);
    sorted.forEach(([j, w], s) => {
      joints[v * k + s] = j;
      weights[v * k + s] = w / sum;
    });
  }

  return {
    skeleton: { joints: new Float32Array(positions), parents, names: [...jointIndex.keys()], root: rootIndex },
    influences: { k, joints, weights },
  };
}

function num(x: number): string {
  // Enough digits for a float32 to come back exactly, without the noise of toString().
  return Number(x.toPrecision(9)).toString();
}

function* breadthFirst(parents: Int32Array, root: number): Generator<number> {
  const children: number[][] = Array.from({ length: parents.length }, () => []);
  parents.forEach((p, j) => p >= 0 && children[p]!.push(j));
  const queue = [root];
  for (let q = 0; q < queue.length; q++) {
    yield queue[q]!;
    queue.push(...children[queue[q]!]!);
  }
}

function nameOf(jointIndex: Map<string, number>, j: number): string {
  for (const [name, i] of jointIndex) if (i === j) return name;
  return `#${j}`;
}

function rigInfoError(line: number | null, problem: string): RigError {
  return new RigError('load', 'BAD_RIG_INFO', `rig_info${line === null ? '' : ` line ${line}`}: ${problem}.`);
}
