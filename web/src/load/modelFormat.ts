/**
 * Which of the supported formats a file is: from its extension, checked against its first bytes.
 * The bytes win where they are unambiguous (a GLB renamed .gltf still loads, with a warning).
 */
import { LoadError } from './loadError.ts';

export type ModelFormat = 'glb' | 'gltf' | 'obj' | 'fbx' | 'stl' | 'ply';

export const SUPPORTED_FORMATS_TEXT = 'OBJ, GLB/glTF, FBX, STL or PLY';

/** File extensions the picker and drop zone accept, model files and their side files. */
export const ACCEPTED_EXTENSIONS = ['.obj', '.mtl', '.glb', '.gltf', '.bin', '.fbx', '.stl', '.ply',
  '.png', '.jpg', '.jpeg', '.webp', '.tga', '.bmp', '.gif', '.ktx2'];

const MODEL_EXTENSIONS: Record<string, ModelFormat> = {
  glb: 'glb', gltf: 'gltf', obj: 'obj', fbx: 'fbx', stl: 'stl', ply: 'ply',
};

/** Model files first in this order when several are dropped together (a .gltf before its .bin). */
const FORMAT_PRIORITY: ModelFormat[] = ['glb', 'gltf', 'fbx', 'obj', 'ply', 'stl'];

export function extensionOf(name: string): string {
  const base = baseName(name);
  const dot = base.lastIndexOf('.');
  return dot < 0 ? '' : base.slice(dot + 1).toLowerCase();
}

/** The last path component, for names with either slash (FBX files carry Windows paths). */
export function baseName(path: string): string {
  const parts = path.split(/[\\/]/);
  return parts[parts.length - 1] ?? path;
}

export function formatFromExtension(name: string): ModelFormat | undefined {
  return MODEL_EXTENSIONS[extensionOf(name)];
}

/** The format the first bytes prove, if they prove one. */
export function formatFromMagic(data: ArrayBuffer): ModelFormat | undefined {
  const head = new Uint8Array(data, 0, Math.min(data.byteLength, 64));
  const text = String.fromCharCode(...head);
  if (text.startsWith('glTF')) return 'glb';
  if (text.startsWith('Kaydara FBX Binary')) return 'fbx';
  if (/^ply\r?\n/.test(text)) return 'ply';
  if (/^\s*;\s*FBX \d/.test(text)) return 'fbx';
  if (/^\s*\{/.test(text) && /"asset"|"scenes?"|"meshes"|"buffers"/.test(textHead(data, 4096))) return 'gltf';
  return undefined;
}

function textHead(data: ArrayBuffer, n: number): string {
  return new TextDecoder().decode(new Uint8Array(data, 0, Math.min(data.byteLength, n)));
}

/** The model file of a drop (the rest are its resources), or a LoadError if there is none. */
export function pickModelFile<T extends { name: string; data: ArrayBuffer }>(files: T[]): T {
  if (files.length === 0) throw new LoadError('(no file)', 'nothing to load');
  const models = files.filter((f) => formatFromExtension(f.name) !== undefined);
  if (models.length === 0) {
    // An unknown extension with a recognisable header still loads (e.g. "scan.bin" that is a GLB).
    const sniffed = files.find((f) => f.data.byteLength > 0 && formatFromMagic(f.data) !== undefined);
    if (sniffed) return sniffed;
    const first = files[0]!;
    throw new LoadError(baseName(first.name), `unsupported format; use ${SUPPORTED_FORMATS_TEXT}`);
  }
  const rank = (f: T) => FORMAT_PRIORITY.indexOf(formatFromExtension(f.name)!);
  return models.slice().sort((a, b) => rank(a) - rank(b))[0]!;
}

/**
 * The format to parse `file` as, plus a warning where extension and content disagree.
 * Throws a LoadError for an empty file or one no supported format claims.
 */
export function detectFormat(file: { name: string; data: ArrayBuffer }): { format: ModelFormat; warning?: string } {
  const name = baseName(file.name);
  if (file.data.byteLength === 0) throw new LoadError(name, 'file is empty');
  const byExtension = formatFromExtension(name);
  const byMagic = formatFromMagic(file.data);
  if (byExtension === undefined) {
    if (byMagic === undefined) throw new LoadError(name, `unsupported format; use ${SUPPORTED_FORMATS_TEXT}`);
    return { format: byMagic, warning: `${name}: read as ${byMagic.toUpperCase()} from its contents` };
  }
  // glb vs gltf and ASCII vs binary FBX are told apart by content; other clashes mean a misnamed file.
  if (byMagic !== undefined && byMagic !== byExtension) {
    return { format: byMagic, warning: `${name}: content is ${byMagic.toUpperCase()}, not ${byExtension.toUpperCase()}; read as ${byMagic.toUpperCase()}` };
  }
  return { format: byExtension };
}
