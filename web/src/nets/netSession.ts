/**
 * The four RigNet networks as onnxruntime sessions. The caller supplies the onnxruntime module
 * (browser: 'onnxruntime-web/wasm'; Node: onnxruntime-node, or 'onnxruntime-web', which resolves
 * to its Node build; all share onnxruntime-common's API) and a way to get each model's bytes, so this file runs unchanged in a worker, a page or the CLI.
 * The geometric feature settings (neighbour counts, radius, skin k) travel inside each model's
 * metadata (feature_config), so the app always computes what the network was trained on.
 */
import type * as Ort from 'onnxruntime-web';
import { RigError } from '../base/rigError';

export type OrtModule = typeof Ort;
export const NET_NAMES = ['joint', 'bone', 'root', 'skin'] as const;
export type NetName = (typeof NET_NAMES)[number];

/** The training-time settings of the features (models/rignet/features.py FeatureConfig). */
export interface FeatureConfig {
  vertex_budget: number;
  ring_k: number;
  geo_radius: number;
  geo_k: number;
  seed: number;
  attn_rays: number;
  attn_radius: number;
  skin_k: number;
  outside_samples: number;
  surface_max_thickness: number;
  /** SkinNet's leaf bones (rn_leaf_tails): absent or 0 length, leaves are points. */
  leaf_tail_surface?: number;
  leaf_tail_length?: number;
}

export const DEFAULT_FEATURES: FeatureConfig = {
  vertex_budget: 3000, ring_k: 10, geo_radius: 0.06, geo_k: 11, seed: 0,
  attn_rays: 14, attn_radius: 0.02, skin_k: 5, outside_samples: 10,
  surface_max_thickness: 1,
};

export interface Nets {
  ort: OrtModule;
  sessions: Record<NetName, Ort.InferenceSession>;
  features: FeatureConfig;
}

export async function createNets(
  ort: OrtModule,
  modelBytes: (net: NetName) => Promise<Uint8Array>,
  sessionOptions: Ort.InferenceSession.SessionOptions = {},
): Promise<Nets> {
  const sessions = {} as Record<NetName, Ort.InferenceSession>;
  let features: FeatureConfig | undefined, tails: FeatureConfig | undefined;
  // All four asked for at once: each session is made as its bytes arrive, while the others still
  // download (the first one also starts onnxruntime's own wasm).
  const allBytes = NET_NAMES.map((net) => modelBytes(net).catch((e: unknown) => {
    throw new RigError('load', 'MODEL_MISSING', `cannot load the ${net} network: ${(e as Error).message}`);
  }));
  for (const p of allBytes) p.catch(() => {});  // awaited in order below: the first failure is the one thrown
  for (const [i, net] of NET_NAMES.entries()) {
    const bytes = await allBytes[i]!;
    sessions[net] = await ort.InferenceSession.create(bytes, { executionProviders: ['wasm'], ...sessionOptions });
    features ??= featureConfigOf(bytes);
    // The leaf tails are the skin network's own input convention.
    if (net === 'skin') tails = featureConfigOf(bytes);
  }
  return { ort, sessions, features: { ...(features ?? DEFAULT_FEATURES), leaf_tail_surface: tails?.leaf_tail_surface, leaf_tail_length: tails?.leaf_tail_length } };
}

/** Read metadata_props["feature_config"] from the ONNX protobuf without a protobuf library:
 * the JSON value is stored verbatim, so find it after its key. */
export function featureConfigOf(bytes: Uint8Array): FeatureConfig | undefined {
  const text = new TextDecoder('latin1').decode(bytes.subarray(Math.max(0, bytes.length - 65536)));
  const at = text.lastIndexOf('feature_config');
  if (at < 0) return undefined;
  const start = text.indexOf('{', at);
  if (start < 0) return undefined;
  let depth = 0;
  for (let i = start; i < text.length; i++) {
    if (text[i] === '{') depth++;
    else if (text[i] === '}' && --depth === 0) {
      try {
        return { ...DEFAULT_FEATURES, ...JSON.parse(text.slice(start, i + 1)) };
      } catch {
        return undefined;
      }
    }
  }
  return undefined;
}

/** Run one network; inputs are plain typed arrays with their shapes. */
export async function runNet(
  nets: Nets,
  net: NetName,
  inputs: Record<string, { data: Float32Array | Int32Array; dims: number[] }>,
): Promise<Record<string, Float32Array>> {
  const feeds: Record<string, Ort.Tensor> = {};
  for (const [name, { data, dims }] of Object.entries(inputs)) {
    feeds[name] = new nets.ort.Tensor(data instanceof Int32Array ? 'int32' : 'float32', data, dims);
  }
  const out = await nets.sessions[net].run(feeds);
  const result: Record<string, Float32Array> = {};
  for (const [name, tensor] of Object.entries(out)) {
    const data = tensor.data as Float32Array;
    for (let i = 0; i < data.length; i++) {
      if (!Number.isFinite(data[i])) throw new RigError('validate', 'NET_NON_FINITE', `${net} network produced a non-finite ${name}`);
    }
    result[name] = data;
  }
  return result;
}
