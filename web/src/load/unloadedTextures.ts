/**
 * Textures that never got an image: a map the drop lacked (droppedResources.ts serves it as an
 * empty data: URL) or one that would not decode. Left on its material, three draws it black and
 * GLTFExporter fails on it (an OBJ's or FBX's missing map: "Cannot read properties of null
 * (reading 'width')", "No valid image data found"); taken off, the material shows and exports its
 * own colour. The missing file is already a warning. Run once the loaders are idle.
 */
import type { Material, Object3D, Texture } from 'three';

export function dropUnloadedTextures(object: Object3D, missingUrl: string): void {
  object.traverse((node) => {
    const material = (node as { material?: Material | Material[] }).material;
    for (const m of Array.isArray(material) ? material : material ? [material] : []) {
      const slots = m as unknown as Record<string, unknown>;
      for (const [slot, value] of Object.entries(slots)) {
        const texture = value as Texture | null;
        if (!texture?.isTexture) continue;
        // Node's image placeholders keep the URL they stand for (load/nodePolyfills.ts).
        const image = texture.image as { src?: string } | null | undefined;
        if (image != null && image.src !== missingUrl) continue;
        slots[slot] = null;
        m.needsUpdate = true;
      }
    }
  });
}
