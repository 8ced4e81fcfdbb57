/**
 * A glTF's internal references checked before GLTFLoader follows them: every index names an
 * element that exists, every accessor fits in its buffer view and every view in its buffer, and
 * the node graph is a forest. GLTFLoader meets these faults as "Cannot read properties of
 * undefined", "Invalid typed array length" or a stack overflow (a node cycle), or not at all: a
 * buffer view past the end of its buffer is silently cut short. glTF 2.0 spec, section 3.6.
 */
import { LoadError } from './loadError.ts';
import type { GltfJson } from './gltfContainer.ts';

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
/** Deepest node tree accepted: a real rig is tens of levels deep; three's recursion overflows at a few thousand. */
const MAX_NODE_DEPTH = 1000;

interface Accessor { bufferView?: number; byteOffset?: number; componentType?: number; count?: number; type?: string; sparse?: unknown }
interface BufferView { buffer?: number; byteOffset?: number; byteLength?: number; byteStride?: number }
interface Primitive { attributes?: Record<string, number>; indices?: number }
interface GltfNode { mesh?: number; children?: number[]; skin?: number }

export function checkGltfReferences(name: string, json: GltfJson): void {
  const bad = (why: string) => new LoadError(name, `not a valid glTF (${why})`);
  const list = <T>(key: string): T[] => {
    const value = json[key];
    if (value === undefined) return [];
    if (!Array.isArray(value)) throw bad(`"${key}" is not a list`);
    return value as T[];
  };
  const buffers = list<{ byteLength?: number }>('buffers');
  const views = list<BufferView>('bufferViews');
  const accessors = list<Accessor>('accessors');
  const meshes = list<{ primitives?: Primitive[] }>('meshes');
  const nodes = list<GltfNode>('nodes');
  const isIndex = (i: unknown, n: number) => Number.isInteger(i) && (i as number) >= 0 && (i as number) < n;
  const count = (n: number, what: string) => `${n} ${what}${n === 1 ? '' : 's'}`;

  views.forEach((v, i) => {
    if (!isIndex(v.buffer, buffers.length)) throw bad(`buffer view ${i} refers to buffer ${v.buffer}; the file has ${count(buffers.length, 'buffer')}`);
    const end = (v.byteOffset ?? 0) + (v.byteLength ?? 0);
    const size = buffers[v.buffer!]!.byteLength;
    if (typeof size === 'number' && !(end <= size)) throw bad(`buffer view ${i} runs past the end of buffer ${v.buffer} (byte ${end} of ${size})`);
  });

  accessors.forEach((a, i) => {
    const bytes = COMPONENT_BYTES[a.componentType as number];
    const components = TYPE_COMPONENTS[a.type as string];
    if (!bytes) throw bad(`accessor ${i} has unknown component type ${a.componentType}`);
    if (!components) throw bad(`accessor ${i} has unknown type ${JSON.stringify(a.type)}`);
    if (!Number.isInteger(a.count) || a.count! < 1) throw bad(`accessor ${i} has count ${a.count}`);
    if (a.bufferView === undefined) return; // all zeros (or sparse values only)
    if (!isIndex(a.bufferView, views.length)) throw bad(`accessor ${i} refers to buffer view ${a.bufferView}; the file has ${count(views.length, 'buffer view')}`);
    const view = views[a.bufferView]!;
    const element = bytes * components;
    const end = (a.byteOffset ?? 0) + (view.byteStride ?? element) * (a.count! - 1) + element;
    if (typeof view.byteLength === 'number' && !(end <= view.byteLength)) throw bad(`accessor ${i} runs past the end of buffer view ${a.bufferView} (byte ${end} of ${view.byteLength})`);
  });

  meshes.forEach((m, i) => {
    for (const p of m.primitives ?? []) {
      const refs = [...Object.entries(p.attributes ?? {}), ...(p.indices === undefined ? [] : [['indices', p.indices] as const])];
      for (const [what, a] of refs) {
        if (!isIndex(a, accessors.length)) throw bad(`mesh ${i}: ${what} refers to accessor ${a}; the file has ${count(accessors.length, 'accessor')}`);
      }
    }
  });

  const parent = new Array<number>(nodes.length).fill(-1);
  nodes.forEach((n, i) => {
    if (n.mesh !== undefined && !isIndex(n.mesh, meshes.length)) throw bad(`node ${i} refers to mesh ${n.mesh}; the file has ${count(meshes.length, 'mesh')}`);
    for (const c of n.children ?? []) {
      if (!isIndex(c, nodes.length)) throw bad(`node ${i} has child ${c}; the file has ${count(nodes.length, 'node')}`);
      if (parent[c] !== -1 || c === i) throw bad(`node ${c} has more than one parent or is its own child`);
      parent[c] = i;
    }
  });
  list<{ nodes?: number[] }>('scenes').forEach((scene, i) => {
    for (const n of scene.nodes ?? []) if (!isIndex(n, nodes.length)) throw bad(`scene ${i} refers to node ${n}; the file has ${count(nodes.length, 'node')}`);
  });
  // One parent each, but a cycle (0 -> 1 -> 0) is still possible: walk up from every node,
  // stopping at a node already known to reach a root, so the whole walk stays linear.
  const reachesRoot = new Uint8Array(nodes.length);
  const onPath = new Int32Array(nodes.length).fill(-1);
  for (let i = 0; i < nodes.length; i++) {
    let k = i;
    while (k !== -1 && !reachesRoot[k]) {
      if (onPath[k] === i) throw bad(`node ${k} is its own ancestor (a cycle in the node tree)`);
      onPath[k] = i;
      k = parent[k]!;
    }
    for (k = i; k !== -1 && !reachesRoot[k]; k = parent[k]!) reachesRoot[k] = 1;
  }
  // three's loader and scene graph recurse once per level: a chain thousands deep overflows the
  // call stack. Depths are memoised walking up, so this stays linear too.
  const depth = new Int32Array(nodes.length).fill(-1);
  const path: number[] = [];
  for (let i = 0; i < nodes.length; i++) {
    let k = i;
    for (; k !== -1 && depth[k] === -1; k = parent[k]!) path.push(k);
    let d = k === -1 ? 0 : depth[k]!;
    while (path.length) depth[path.pop()!] = ++d;
    if (d > MAX_NODE_DEPTH) throw bad(`node ${i} is ${d} levels deep in the node tree; at most ${MAX_NODE_DEPTH} are supported`);
  }
}
