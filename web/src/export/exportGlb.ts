/**
 * exportGlb: a rigged object (buildSkinnedObject's group) -> a binary glTF 2.0 file.
 *
 * Skinning is written with 4 influences per vertex (JOINTS_0/WEIGHTS_0, the top 4 renormalised:
 * what every engine reads) or 8 (adding JOINTS_1/WEIGHTS_1). An optional clip (the motion test)
 * is baked in as a glTF animation. Nodes are written as translation/rotation/scale, as glTF
 * requires of animated nodes. The children of an untransformed group (buildSkinnedObject's) become
 * the roots of the glTF scene, which takes the group's name: the validator warns about skinned
 * meshes below another node (NODE_SKINNED_MESH_NON_ROOT), since glTF ignores their parents.
 *
 * Runs in the browser and in Node. In Node (after installNodeExportPolyfills) textures are
 * embedded from their original bytes where known and otherwise dropped with a warning
 * (nodeTextures.ts). The object is left as it was: attributes and materials swapped for the
 * export are put back, also when it fails.
 */
import { Matrix4, Scene, type AnimationClip, type BufferAttribute, type BufferGeometry, type InterleavedBufferAttribute, type Material, type Mesh, type Object3D, type SkinnedMesh } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { RigError } from '../base/rigError.ts';
import { canEncodeImages, embeddableMaterial, embedOriginalImages, type ExporterPlugin, type GLTFWriterLike } from './nodeTextures.ts';
import { attributeInfluences, rememberedInfluences, skinAttributes, type InfluenceSlots } from './skinAttributes.ts';

export interface ExportGlbOptions {
  /** Influences per vertex: 4 (default) or 8. */
  influences?: InfluenceSlots;
  /** A clip to bake in, its tracks named after the object's bones. */
  animation?: AnimationClip;
  /** Problems that did not stop the export (textures dropped) are pushed here. */
  warnings?: string[];
}

type AnyAttribute = BufferAttribute | InterleavedBufferAttribute;
const IDENTITY = new Matrix4();
const SKIN_ATTRIBUTE = /^(skinIndex|skinWeight|joints_\d+|weights_\d+)$/;

export async function exportGlb(object: Object3D, options: ExportGlbOptions = {}): Promise<ArrayBuffer> {
  const slots = options.influences ?? 4;
  if (slots !== 4 && slots !== 8) throw new RigError('export', 'BAD_OPTION', `Influences per vertex must be 4 or 8, not ${String(slots)}.`);
  const warnings = options.warnings ?? [];
  const undo: (() => void)[] = [];
  try {
    object.traverse((node) => {
      const mesh = node as SkinnedMesh;
      if (mesh.isSkinnedMesh && mesh.geometry.getAttribute('skinIndex')) undo.push(swapSkinAttributes(mesh.geometry, slots));
    });
    const exporter = new GLTFExporter();
    if (!canEncodeImages()) {
      object.traverse((node) => {
        if ((node as Mesh).isMesh) undo.push(swapMaterials(node as Mesh, warnings));
      });
      exporter.register(((writer: GLTFWriterLike) => embedOriginalImages(writer)) as unknown as ExporterPlugin);
    }
    const result = await withExporterNotes(warnings, () => exporter.parseAsync(asScene(object), {
      binary: true,
      trs: true,
      animations: options.animation ? [options.animation] : [],
    }));
    if (!(result instanceof ArrayBuffer)) throw new Error('the exporter returned no binary');
    return result;
  } catch (cause) {
    if (cause instanceof RigError) throw cause;
    const message = cause instanceof Error ? cause.message : String(cause);
    throw new RigError('export', 'GLB_EXPORT_FAILED', `Could not write the GLB: ${message.replace(/^THREE\.GLTFExporter:\s*/, '')}`);
  } finally {
    for (const restore of undo.reverse()) restore();
  }
}

/** Notes GLTFExporter writes about what it did by itself to write a right file, nothing for the
 * user to act on: non-unit normals renormalised (an STL's zero facet normals), an index type
 * widened, a Phong or Lambert material (OBJ, FBX) written as glTF's PBR one, as every exporter must. */
const NOTHING_TO_ACT_ON = [
  /^Creating normalized normal attribute/, /^Attribute ".*" converted to type/, /^Use MeshStandardMaterial or MeshBasicMaterial/,
];
const EXPORTER_NOTE = /^(?:THREE\.)?GLTFExporter:\s*/;

/**
 * GLTFExporter writes to the console as it goes (non-unit normals from an STL, userData it cannot
 * serialise, a track it cannot write). While it runs, its messages (only those: anything else goes
 * through) are taken off the console: those of NOTHING_TO_ACT_ON are dropped, the rest become
 * `warnings` ("GLB export: ..."), once each, so the app shows them and the CLI prints them as
 * warning lines instead of stray stderr lines.
 */
async function withExporterNotes<T>(warnings: string[], run: () => Promise<T>): Promise<T> {
  const saved = { warn: console.warn, error: console.error };
  const hold = (original: (...args: unknown[]) => void) => (...args: unknown[]) => {
    const first = String(args[0]);
    if (!EXPORTER_NOTE.test(first)) return original.apply(console, args);
    const rest = args.slice(1);
    const text = first.replace(EXPORTER_NOTE, '').replace(/%[sdo]/g, (m) => (rest.length ? String(rest.shift()) : m));
    // Objects passed along (a light, an image) do not fit on a line: the text says what it is about.
    const message = [text, ...rest.filter((a) => a === null || typeof a !== 'object')].join(' ').split('\n')[0]!.trim();
    if (NOTHING_TO_ACT_ON.some((r) => r.test(message))) return;
    const warning = `GLB export: ${message}`;
    if (!warnings.includes(warning)) warnings.push(warning);
  };
  console.warn = hold(saved.warn);
  console.error = hold(saved.error);
  try {
    return await run();
  } finally {
    Object.assign(console, saved);
  }
}

/** An untransformed group's children as the roots of a scene, without re-parenting them. */
function asScene(object: Object3D): Object3D {
  if (object.matrixAutoUpdate) object.updateMatrix();
  if ((object as Scene).isScene || !object.matrix.equals(IDENTITY)) return object;
  const scene = new Scene();
  scene.name = object.name;
  scene.children.push(...object.children);
  return scene;
}

/** Puts the export's skin attributes on a geometry; returns how to put the old ones back. */
function swapSkinAttributes(geometry: BufferGeometry, slots: InfluenceSlots): () => void {
  const influences = rememberedInfluences(geometry) ?? attributeInfluences(geometry);
  const saved = new Map<string, AnyAttribute>();
  for (const [name, attribute] of Object.entries(geometry.attributes)) {
    if (SKIN_ATTRIBUTE.test(name)) saved.set(name, attribute);
  }
  for (const name of saved.keys()) geometry.deleteAttribute(name);
  const written = skinAttributes(influences, slots);
  for (const [name, attribute] of Object.entries(written)) geometry.setAttribute(name, attribute);
  return () => {
    for (const name of Object.keys(written)) geometry.deleteAttribute(name);
    for (const [name, attribute] of saved) geometry.setAttribute(name, attribute);
  };
}

function swapMaterials(mesh: Mesh, warnings: string[]): () => void {
  const original = mesh.material;
  const swap = (m: Material) => embeddableMaterial(m, warnings);
  mesh.material = Array.isArray(original) ? original.map(swap) : swap(original);
  return () => {
    mesh.material = original;
  };
}
