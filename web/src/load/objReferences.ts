/**
 * An OBJ's numbers checked before three's OBJLoader reads them: the loader turns a face corner
 * that names a missing vertex (index 0, past the end, a relative index reaching before the first
 * vertex, a non-number) and a coordinate that is not a number ("nan", "1e999") into NaN positions
 * without a word, and later stages would then refuse "vertex 2" of a mesh the user never wrote.
 * Here the message names the line. Same reading rules as OBJLoader: lines joined at a trailing
 * backslash, leading blanks ignored, "v x y z [r g b]", "f a/b/c ...", relative indices counting
 * back from the vertices defined so far.
 */
import { LoadError } from './loadError.ts';

const KINDS = [
  { tag: 'v', what: 'vertex', plural: 'vertices' },
  { tag: 'vt', what: 'texture coordinate', plural: 'texture coordinates' },
  { tag: 'vn', what: 'normal', plural: 'normals' },
] as const;

export function checkObjReferences(name: string, text: string): void {
  const lines = text.replace(/\r\n/g, '\n').replace(/\\\n/g, '').split('\n');
  const counts = [0, 0, 0]; // v, vt, vn defined so far
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i]!.trimStart();
    const first = line.charAt(0);
    if (first === 'v') {
      const data = line.split(/\s+/);
      const kind = KINDS.findIndex((k) => k.tag === data[0]);
      if (kind < 0) continue;
      counts[kind]!++;
      if (kind === 0) checkCoordinates(name, i + 1, counts[0]!, data);
    } else if (first === 'f') {
      const corners = line.slice(1).trim().split(/\s+/).filter((c) => c.length > 0);
      if (corners.length < 3) continue; // the loader makes no triangle of it
      for (const corner of corners) {
        const parts = corner.split('/');
        for (let k = 0; k < 3; k++) {
          const part = parts[k];
          if (part === undefined || (k > 0 && part === '')) continue; // "1//3": no texture coordinate
          if (!refersToDefined(part, counts[k]!)) {
            const kind = KINDS[k]!;
            const why = part === '0' ? ' (OBJ counts from 1)' : '';
            throw new LoadError(name, `line ${i + 1}: a face refers to ${kind.what} ${JSON.stringify(part)}${why}, but ${counts[k]} ${kind.plural} are defined before it`);
          }
        }
      }
    }
  }
}

/** OBJ indices are 1-based; -1 is the last one defined so far; 0 is no index at all. */
function refersToDefined(token: string, defined: number): boolean {
  if (!/^[+-]?\d+$/.test(token)) return false;
  const index = parseInt(token, 10);
  return index > 0 ? index <= defined : index < 0 && -index <= defined;
}

function checkCoordinates(name: string, lineNumber: number, vertex: number, data: string[]): void {
  for (let k = 1; k <= 3; k++) {
    const value = parseFloat(data[k]!); // as OBJLoader reads it
    if (!Number.isFinite(value)) {
      const shown = data[k] === undefined || data[k] === '' ? 'missing' : JSON.stringify(data[k]);
      throw new LoadError(name, `line ${lineNumber}: vertex ${vertex} has a coordinate that is not a finite number (${shown})`);
    }
  }
}
