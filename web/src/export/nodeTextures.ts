/**
 * Textures for GLTFExporter where there is no canvas (Node): keep what can be embedded as is,
 * drop the rest with a warning, never crash.
 *
 * GLTFExporter draws every image onto a canvas to encode it. Without one, a texture survives only
 * when its original PNG/JPEG bytes are known (originalImages.ts); embedOriginalImages() then
 * writes those bytes. A texture stored upside down for three (flipY, as OBJ/FBX loaders make
 * them) gets a KHR_texture_transform flip instead of re-encoded pixels. Packing separate
 * metalness and roughness maps into one glTF texture needs pixels, so those two are dropped.
 */
import { CompressedTexture, type Material, type Texture } from 'three';
import type { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { imageBytesOf } from './originalImages.ts';

/** The material texture slots GLTFExporter writes. */
const EXPORTED_SLOTS = [
  'map', 'emissiveMap', 'normalMap', 'aoMap', 'metalnessMap', 'roughnessMap', 'bumpMap', 'anisotropyMap',
  'clearcoatMap', 'clearcoatRoughnessMap', 'clearcoatNormalMap', 'iridescenceMap', 'iridescenceThicknessMap',
  'transmissionMap', 'thicknessMap', 'specularIntensityMap', 'specularColorMap', 'sheenColorMap', 'sheenRoughnessMap',
] as const;

export function canEncodeImages(): boolean {
  return typeof document !== 'undefined' || typeof OffscreenCanvas !== 'undefined';
}

/** `material`, or a copy of it whose textures all have embeddable bytes; `warnings` says what went. */
export function embeddableMaterial(material: Material, warnings: string[]): Material {
  const slots = material as unknown as Record<string, Texture | null | undefined>;
  const replaced = new Map<string, Texture | null>();
  const label = material.name || material.type;
  if (slots.metalnessMap && slots.roughnessMap && slots.metalnessMap !== slots.roughnessMap) {
    replaced.set('metalnessMap', null).set('roughnessMap', null);
    warnings.push(`${label}: separate metalness and roughness maps dropped (packing them needs a browser)`);
  }
  for (const slot of EXPORTED_SLOTS) {
    const texture = slots[slot];
    if (!texture?.isTexture || replaced.has(slot)) continue;
    const kept = embeddableTexture(texture);
    if (kept === texture) continue;
    replaced.set(slot, kept);
    if (!kept) warnings.push(`${label}: ${slot} dropped (${whyNot(texture)})`);
  }
  if (replaced.size === 0) return material;
  const copy = material.clone();
  for (const [slot, texture] of replaced) (copy as unknown as Record<string, Texture | null>)[slot] = texture;
  return copy;
}

function embeddableTexture(texture: Texture): Texture | null {
  if (texture instanceof CompressedTexture || !imageBytesOf(texture.image)?.mimeType) return null;
  if (!texture.flipY) return texture;
  const untransformed =
    texture.offset.x === 0 && texture.offset.y === 0 && texture.repeat.x === 1 && texture.repeat.y === 1 && texture.rotation === 0;
  if (!untransformed) return null;
  // v -> 1 - v in glTF's top-left UV convention samples what three's flipped upload shows.
  const flipped = texture.clone();
  flipped.flipY = false;
  flipped.offset.set(0, 1);
  flipped.repeat.set(1, -1);
  return flipped;
}

function whyNot(texture: Texture): string {
  if (texture instanceof CompressedTexture) return 'compressed textures need a browser to re-encode';
  const original = imageBytesOf(texture.image);
  if (!original) return 'its image cannot be re-encoded outside a browser and its original file is not known';
  if (!original.mimeType) return 'its original image is neither PNG nor JPEG';
  return 'it has a texture transform and is stored flipped';
}

/** A GLTFExporter plugin that writes images from their original bytes instead of a canvas. */
export function embedOriginalImages(writer: GLTFWriterLike): object {
  const encode = writer.processImage.bind(writer);
  writer.processImage = (image, format, flipY, mimeType) => {
    const original = imageBytesOf(image);
    if (!original?.mimeType) return encode(image, format, flipY, mimeType);
    if (!writer.cache.images.has(image)) writer.cache.images.set(image, {});
    const cached = writer.cache.images.get(image)!;
    if (cached.original !== undefined) return cached.original;
    const imageDef: { mimeType: string; bufferView?: number } = { mimeType: original.mimeType };
    writer.pending.push(
      writer.processBufferViewImage(new Blob([original.bytes], { type: original.mimeType })).then((view) => {
        imageDef.bufferView = view;
      }),
    );
    writer.json.images ??= [];
    cached.original = writer.json.images.push(imageDef) - 1;
    return cached.original;
  };
  return { name: 'RIGNET_original_images' };
}

/** The part of GLTFExporter's (unexported) GLTFWriter that embedOriginalImages touches. */
export interface GLTFWriterLike {
  processImage(image: unknown, format: number, flipY: boolean, mimeType?: string): number;
  processBufferViewImage(blob: Blob): Promise<number>;
  cache: { images: Map<unknown, Record<string, number>> };
  json: { images?: object[] };
  pending: Promise<unknown>[];
}

export type ExporterPlugin = Parameters<GLTFExporter['register']>[0];
