/**
 * The encoded bytes an image was decoded from, where they are known.
 *
 * GLTFExporter re-encodes every texture through a canvas, which Node does not have. Remembering
 * the original file bytes of each loaded image (nodeExportPolyfills.ts does, in Node) lets the
 * exporter embed them unchanged instead. Keyed weakly by the image object; browser-safe.
 */
export interface ImageBytes {
  bytes: ArrayBuffer;
  /** From the bytes' signature: 'image/png' or 'image/jpeg'; null for anything else. */
  mimeType: 'image/png' | 'image/jpeg' | null;
}

const originals = new WeakMap<object, ImageBytes>();

export function rememberImageBytes(image: object, bytes: ArrayBuffer): void {
  originals.set(image, { bytes, mimeType: sniffMimeType(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 8))) });
}

export function imageBytesOf(image: unknown): ImageBytes | undefined {
  return typeof image === 'object' && image !== null ? originals.get(image) : undefined;
}

function sniffMimeType(head: Uint8Array): ImageBytes['mimeType'] {
  if (head[0] === 0x89 && head[1] === 0x50 && head[2] === 0x4e && head[3] === 0x47) return 'image/png';
  if (head[0] === 0xff && head[1] === 0xd8 && head[2] === 0xff) return 'image/jpeg';
  return null;
}
