// A seeded random-mutation property test of the file parsers (TypeScript over three's loaders, so
// libFuzzer cannot reach them): 525 buffers mutated from the built-in samples (GLB as shipped; the
// same as a .gltf with its .bin; OBJ, PLY, STL and ASCII FBX written from the same mesh) and from a
// BVH clip. Each model must either load, giving a mesh whose positions are finite and whose indices
// are in range, or be refused with a LoadError that names the file; each clip must read as a
// motion with finite values, or be refused with a RigError that names the file; never another
// exception, never a hang. Deterministic: the same seeds give the same buffers.
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { extractMesh } from '../../../web/src/load/extractMesh.ts';
import { LoadError, parseModel } from '../../../web/src/load/loadModel.ts';
import { motionFromFile } from '../../../web/src/avatar/modelClip.ts';
import { RigError } from '../../../web/src/base/rigError.ts';
import {
  bytes, joinGlb, meshObject, objText, plyText, sampleBytes, sampleMesh, splitGlb, stlBinary, type RawMesh,
} from '../../fixtures/badInputs.ts';
import { asciiFbx } from '../../fixtures/asciiFbx.ts';
import { toPly } from '../../fixtures/testModels.ts';

const PER_FORMAT = 75; // x 7 formats = 525 buffers
const TIME_LIMIT_MS = 3000; // per buffer; the slowest seen is recorded in the log line

/** xorshift32: small, seedable, the same everywhere. */
function rng(seed: number) {
  let s = seed >>> 0 || 1;
  const next = () => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return s; };
  return { int: (n: number) => next() % n, pick: <T>(a: readonly T[]) => a[next() % a.length]! };
}
type Rng = ReturnType<typeof rng>;

const INTERESTING_BYTES = [0x00, 0xff, 0x7f, 0x80, 0x2d, 0x39, 0x6e, 0x0a, 0x20, 0x2f];
const INTERESTING_U32 = [0, 1, 0xffffffff, 0x7fffffff, 0x80000000, 3, 1 << 20];
const TOKENS = ['nan', 'inf', '-0', '1e39', '-1e39', '0', '-1', '-99999', '99999', '/', ' f ', '\n', '\nf 1 2\n', '\nv 1 2\n', 'end_header\n', 'element face 9\n', '\\\n', '#', 'e'];

/** One to four byte-level edits: bit flips, interesting bytes, a random u32, cuts, deletions, copies. */
function mutateBytes(src: Uint8Array, r: Rng, u32Offsets: number[] = []): Uint8Array {
  let b = src.slice();
  for (let edits = 1 + r.int(4); edits > 0; edits--) {
    const at = r.int(Math.max(b.length, 1));
    switch (r.int(6)) {
      case 0: b[at] ^= 1 << r.int(8); break;
      case 1: b[at] = r.pick(INTERESTING_BYTES); break;
      case 2: { // a count or length field, where the format has one
        const off = u32Offsets.length && r.int(2) ? r.pick(u32Offsets) : at & ~3;
        if (off + 4 <= b.length) new DataView(b.buffer).setUint32(off, r.pick(INTERESTING_U32) ^ (r.int(2) ? r.int(1 << 16) : 0), true);
        break;
      }
      case 3: b = b.slice(0, at); break;
      case 4: { const n = 1 + r.int(64); b = Uint8Array.from([...b.subarray(0, at), ...b.subarray(at + n)]); break; }
      default: { const n = 1 + r.int(64), piece = b.slice(at, at + n); b = Uint8Array.from([...b.subarray(0, at), ...piece, ...b.subarray(at)]); }
    }
  }
  return b;
}

/** Token-level edits for the text formats: a token spliced in, a line dropped or repeated. */
function mutateText(src: string, r: Rng): string {
  let t = src;
  for (let edits = 1 + r.int(4); edits > 0; edits--) {
    const at = r.int(t.length);
    switch (r.int(3)) {
      case 0: t = t.slice(0, at) + r.pick(TOKENS) + t.slice(at); break;
      case 1: { const end = t.indexOf('\n', at); t = t.slice(0, at) + (end < 0 ? '' : t.slice(end)); break; }
      default: { const start = t.lastIndexOf('\n', at) + 1, end = t.indexOf('\n', at); t = t.slice(0, end < 0 ? t.length : end) + '\n' + t.slice(start); }
    }
  }
  return t;
}

/** A number in the GLB's JSON replaced (an accessor count, an offset, an index), chunks kept consistent. */
function mutateGlbJson(glb: ArrayBuffer, r: Rng): Uint8Array {
  const { json, bin } = splitGlb(glb);
  const text = JSON.stringify(json);
  const numbers = [...text.matchAll(/-?\d+(\.\d+)?(e[+-]?\d+)?/g)];
  let out = text;
  for (let edits = 1 + r.int(3); edits > 0; edits--) {
    const m = r.pick(numbers);
    const value = r.pick(['0', '-1', '1', '3', '65535', '4294967295', '1e9', '0.5', String(Number(m[0]) * 2 + 1)]);
    out = out.slice(0, m.index!) + value + out.slice(m.index! + m[0].length);
  }
  return new Uint8Array(joinGlb(out, bin));
}

interface Sources { glb: Uint8Array[]; gltf: { json: string; bin: Uint8Array }; obj: string; ply: string; plyBinary: Uint8Array; stl: Uint8Array; fbx: string; bvh: string }

/** A small BVH clip in CMU's names (so it reads as a humanoid): legs, spine, neck and head, arms;
 * 12 frames of swaying. */
function bvhText(): string {
  type Joint = [name: string, offset: string, children: Joint[]];
  const limb = (names: string[], step: string): Joint[] => (names.length ? [[names[0]!, step, limb(names.slice(1), step)]] : []);
  const side = (s: 'Left' | 'Right', x: number): Joint[] => [
    [`${s}UpLeg`, `${x} -5 0`, limb([`${s}Leg`, `${s}Foot`], '0 -40 0')],
  ];
  const arm = (s: 'Left' | 'Right', x: number): Joint => [`${s}Shoulder`, `${x / 3} 15 0`, limb([`${s}Arm`, `${s}ForeArm`, `${s}Hand`], `${x} 0 0`)];
  const tree: Joint[] = [...side('Left', 9), ...side('Right', -9),
    ['Spine', '0 10 0', [['Spine1', '0 15 0', [['Neck', '0 20 0', limb(['Head'], '0 8 0')], arm('Left', 15), arm('Right', -15)]]]]];
  let joints = 0;
  const write = ([name, offset, children]: Joint, indent: string): string => {
    joints++;
    const inner = children.length ? children.map((c) => write(c, indent + '  ')).join('') : `${indent}  End Site\n${indent}  {\n${indent}    OFFSET 0 5 0\n${indent}  }\n`;
    return `${indent}JOINT ${name}\n${indent}{\n${indent}  OFFSET ${offset}\n${indent}  CHANNELS 3 Zrotation Xrotation Yrotation\n${inner}${indent}}\n`;
  };
  const body = tree.map((j) => write(j, '  ')).join('');
  const hierarchy = `HIERARCHY\nROOT Hips\n{\n  OFFSET 0 90 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n${body}}\n`;
  // Per frame: the hips' position and rotation, then three rotations for each other joint.
  const frames = Array.from({ length: 12 }, (_, f) => [0, 90, f, ...Array.from({ length: 3 + 3 * joints }, (_, c) => (10 * Math.sin(f + c)).toFixed(3))].join(' '));
  return `${hierarchy}MOTION\nFrames: 12\nFrame Time: 0.0333333\n${frames.join('\n')}\n`;
}
let sources: Sources;
let mesh: RawMesh;
const outcomes = { parsed: 0, refused: 0, slowestMs: 0 };

beforeAll(async () => {
  // The loaders' own console chatter ("THREE.OBJLoader: Unexpected line") is not under test here.
  vi.spyOn(console, 'warn').mockImplementation(() => {});
  vi.spyOn(console, 'error').mockImplementation(() => {});
  mesh = await sampleMesh('quadruped');
  sources = {
    glb: [new Uint8Array(sampleBytes('humanoid')), new Uint8Array(sampleBytes('quadruped'))],
    gltf: (() => {
      const { json, bin } = splitGlb(sampleBytes('quadruped'));
      json.buffers[0].uri = 'mesh.bin';
      return { json: JSON.stringify(json, null, 1), bin };
    })(),
    obj: objText(mesh),
    ply: plyText(mesh),
    plyBinary: new Uint8Array(toPly(meshObject(mesh), true)),
    stl: new Uint8Array(stlBinary(mesh)),
    fbx: asciiFbx({
      vertices: Array.from(mesh.positions),
      polygons: Array.from({ length: mesh.faces.length / 3 }, (_, f) => Array.from(mesh.faces.subarray(3 * f, 3 * f + 3))),
    }),
    bvh: bvhText(),
  };
});

afterAll(() => {
  vi.restoreAllMocks();
  console.log(`parser fuzz: ${outcomes.parsed} loaded, ${outcomes.refused} refused (LoadError; RigError for the clips), slowest ${outcomes.slowestMs.toFixed(0)} ms`);
});

const arrayBuffer = (data: Uint8Array) => data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer;

/** The property: loads to a sound mesh, or a LoadError naming the file; and quickly. `others`: the
 * files beside it (a .gltf's .bin). */
async function check(name: string, data: Uint8Array, others: { name: string; data: Uint8Array }[] = []): Promise<void> {
  const started = performance.now();
  let model;
  try {
    model = await parseModel([{ name, data: arrayBuffer(data) }, ...others.map((o) => ({ name: o.name, data: arrayBuffer(o.data) }))]);
  } catch (error) {
    if (!(error instanceof LoadError)) throw new Error(`${name}: ${String(error)} is not a LoadError`, { cause: error });
    expect(error.message.startsWith(`${name}: `)).toBe(true);
    outcomes.refused++;
  }
  if (model) {
    const e = extractMesh(model.object, { weld: 'all' });
    const nV = e.positions.length / 3;
    for (let i = 0; i < e.positions.length; i++) if (!Number.isFinite(e.positions[i])) throw new Error(`${name}: position ${i} is ${e.positions[i]}`);
    for (let i = 0; i < e.faces.length; i++) if (e.faces[i]! >= nV) throw new Error(`${name}: index ${i} is ${e.faces[i]} of ${nV} vertices`);
    outcomes.parsed++;
  }
  const ms = performance.now() - started;
  outcomes.slowestMs = Math.max(outcomes.slowestMs, ms);
  expect(ms, name).toBeLessThan(TIME_LIMIT_MS);
}

const seeds = Array.from({ length: PER_FORMAT }, (_, i) => i + 1);

describe('mutated model files load soundly or fail with a LoadError', () => {
  it.each(seeds)('GLB #%i', async (seed) => {
    const r = rng(seed * 7919);
    const glb = sources.glb[seed % 2]!;
    // Half the time a JSON-level edit (re-chunked, so it reaches GLTFLoader), else raw bytes with the
    // header's length fields and the JSON chunk length as favoured targets.
    const data = seed % 2 ? mutateGlbJson(glb.buffer.slice(0) as ArrayBuffer, r) : mutateBytes(glb, r, [8, 12]);
    await check(`mutant-${seed}.glb`, data);
  });

  it.each(seeds)('OBJ #%i', async (seed) => {
    const r = rng(seed * 104729);
    const data = seed % 3 ? bytes(mutateText(sources.obj, r)) : mutateBytes(new Uint8Array(bytes(sources.obj)), r);
    await check(`mutant-${seed}.obj`, new Uint8Array(data));
  });

  it.each(seeds)('PLY #%i', async (seed) => {
    const r = rng(seed * 15485863);
    const data = seed % 2 ? new Uint8Array(bytes(mutateText(sources.ply, r))) : mutateBytes(sources.plyBinary, r);
    await check(`mutant-${seed}.ply`, data);
  });

  it.each(seeds)('STL #%i', async (seed) => {
    const r = rng(seed * 32452843);
    await check(`mutant-${seed}.stl`, mutateBytes(sources.stl, r, [80]));
  });

  it('the unmutated glTF and BVH read (the mutants start from files the loaders read)', async () => {
    const model = await parseModel([{ name: 'source.gltf', data: bytes(sources.gltf.json) }, { name: 'mesh.bin', data: arrayBuffer(sources.gltf.bin) }]);
    expect(extractMesh(model.object, { weld: 'all' }).faces.length).toBe(mesh.faces.length);
    const motion = await motionFromFile({ name: 'source.bvh', data: bytes(sources.bvh) });
    expect(motion.labels.filter(Boolean).length).toBeGreaterThanOrEqual(15);
    expect(motion.clip.duration).toBeGreaterThan(0.3);
  });

  it.each(seeds)('glTF + bin #%i', async (seed) => {
    const r = rng(seed * 86028121);
    // Mostly the JSON, token by token; now and then the binary buffer's bytes.
    const json = seed % 4 ? bytes(mutateText(sources.gltf.json, r)) : bytes(sources.gltf.json);
    const bin = seed % 4 ? sources.gltf.bin : mutateBytes(sources.gltf.bin, r);
    await check(`mutant-${seed}.gltf`, new Uint8Array(json), [{ name: 'mesh.bin', data: bin }]);
  });

  it.each(seeds)('BVH #%i', async (seed) => {
    const r = rng(seed * 15485867);
    const name = `mutant-${seed}.bvh`;
    const data = seed % 3 ? bytes(mutateText(sources.bvh, r)) : mutateBytes(new Uint8Array(bytes(sources.bvh)), r);
    const started = performance.now();
    try {
      const motion = await motionFromFile({ name, data: arrayBuffer(new Uint8Array(data)) });
      for (const x of motion.skeleton.joints) if (!Number.isFinite(x)) throw new Error(`${name}: a joint position is ${x}`);
      outcomes.parsed++;
    } catch (error) {
      if (!(error instanceof RigError) || !error.message.includes(name)) throw new Error(`${name}: ${String(error)} is not a RigError naming the file`, { cause: error });
      outcomes.refused++;
    }
    expect(performance.now() - started, name).toBeLessThan(TIME_LIMIT_MS);
  });

  it('the unmutated FBX loads (the mutants start from a file the loader reads)', async () => {
    const model = await parseModel([{ name: 'source.fbx', data: bytes(sources.fbx) }]);
    expect(extractMesh(model.object, { weld: 'all' }).faces.length).toBe(mesh.faces.length);
  });

  it.each(seeds)('FBX #%i', async (seed) => {
    const r = rng(seed * 49979687);
    const data = seed % 3 ? bytes(mutateText(sources.fbx, r)) : mutateBytes(new Uint8Array(bytes(sources.fbx)), r);
    await check(`mutant-${seed}.fbx`, new Uint8Array(data));
  });

  it('the mutants are varied: some still load, most are refused', () => {
    expect(outcomes.parsed + outcomes.refused).toBe(7 * PER_FORMAT);
    expect(outcomes.parsed).toBeGreaterThan(20);
    expect(outcomes.refused).toBeGreaterThan(20);
  });
});
