/**
 * The pure classification of scripts/skin-breakdown.ts: a bone's kind from its name and its place
 * in the tree, a bone's place in the tree, the rigid bones of a multi-shell mesh (bones whose
 * weighted vertices are whole separate shells), and the skeleton-size bin of a model.
 *
 * Names are read as words (camelCase, digits and separators split: "LeftHandIndex1" -> left, hand,
 * index, 1), so "ring" matches Ring1L but not "Earring", and "back" (a spine word) loses to "leg"
 * in BackLegR. Order of precedence: finger words, props, then the descendants of a hand (palm,
 * wrist, paw) bone, then extra chains, limbs, root / hips, spine / neck / head; a bone with none
 * of these words is the root when it is the tree's root, else unnamed. A bone found rigid by
 * geometry (rigidShellBones) is 'rigid' whatever its name.
 */

export const BONE_KINDS = ['finger', 'spine', 'limb', 'extra', 'rigid', 'root', 'unnamed'] as const;
export type BoneKind = (typeof BONE_KINDS)[number];

export const BONE_KIND_LABELS: Record<BoneKind, string> = {
  finger: 'fingers (finger/thumb/index/middle/ring/pinky, hand children)',
  spine: 'spine / neck / head / torso',
  limb: 'limbs (arm, leg, hand, foot, shoulder, toe)',
  extra: 'extra chains (tail, ear, hair, wing, fin, jaw/mouth, tongue, eye)',
  rigid: 'rigid / prop (prop names, or bound to a whole separate shell)',
  root: 'root / hips',
  unnamed: 'unnamed (Bone001, ...)',
};

const FINGER = new Set(['finger', 'fingers', 'thumb', 'index', 'middle', 'ring', 'pinky', 'pinkie', 'little', 'digit', 'digits', 'knuckle', 'phalanx']);
const HAND = new Set(['hand', 'palm', 'wrist', 'paw']);
const PROP = new Set(['weapon', 'prop', 'sword', 'shield', 'axe', 'gun', 'bow', 'staff', 'spear', 'hammer', 'blade', 'knife', 'helmet', 'hat', 'bag', 'backpack']);
const EXTRA = new Set([
  'tail', 'ear', 'ears', 'hair', 'ponytail', 'braid', 'wing', 'wings', 'jaw', 'cape', 'cloak', 'skirt', 'mouth', 'tongue', 'lip', 'eye', 'eyes',
  'eyelid', 'brow', 'eyebrow', 'fin', 'fins', 'flipper', 'antenna', 'horn', 'beak', 'tentacle', 'sting', 'stinger', 'crest', 'teeth', 'tooth',
  'trunk', 'whisker', 'mane', 'scarf',
]);
const LIMB = new Set([
  'arm', 'forearm', 'upperarm', 'leg', 'upleg', 'thigh', 'calf', 'shin', 'knee', 'elbow', 'hand', 'palm', 'wrist', 'paw', 'foot', 'feet', 'toe',
  'toes', 'ankle', 'heel', 'shoulder', 'clavicle', 'collar', 'hip', 'hoof',
]);
const ROOT = new Set(['root', 'hips', 'pelvis', 'armature', 'master']);
const SPINE = new Set([
  'spine', 'chest', 'torso', 'abdomen', 'thorax', 'back', 'neck', 'head', 'headtop', 'body', 'face', 'shoulders', 'belly', 'waist', 'ribs',
  'skull', 'stomach',
]);

/** The words of a bone name, lower case: camelCase, digit runs and separators split. */
export function nameTokens(name: string): string[] {
  return (name.match(/[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+/g) ?? []).map((t) => t.toLowerCase());
}

const hasAny = (tokens: string[], words: Set<string>) => tokens.some((t) => words.has(t));

/** The kind of every bone of a skeleton (names, parents) by name and tree; rigid[j] marks the bones
 * rigidShellBones found (optional). */
export function boneKinds(names: readonly string[], parents: ArrayLike<number>, rigid?: ArrayLike<number>): BoneKind[] {
  const tokens = names.map(nameTokens);
  const handLike = tokens.map((t) => hasAny(t, HAND));
  const belowHand = (j: number): boolean => {
    const seen = new Set<number>();
    for (let a = parents[j]; a >= 0 && !seen.has(a); a = parents[a]) {
      seen.add(a);
      if (handLike[a]) return true;
    }
    return false;
  };
  return tokens.map((t, j): BoneKind => {
    if (rigid?.[j]) return 'rigid';
    if (hasAny(t, FINGER)) return 'finger';
    if (hasAny(t, PROP)) return 'rigid';
    if (!handLike[j] && belowHand(j)) return 'finger';
    if (hasAny(t, EXTRA)) return 'extra';
    if (hasAny(t, LIMB)) return 'limb';
    if (hasAny(t, ROOT)) return 'root';
    if (hasAny(t, SPINE)) return 'spine';
    return parents[j] < 0 ? 'root' : 'unnamed';
  });
}

export const TREE_PLACES = ['root', 'chain', 'branch', 'leaf', 'connector'] as const;
export type TreePlace = (typeof TREE_PLACES)[number];

export const TREE_PLACE_LABELS: Record<TreePlace, string> = {
  root: 'root',
  chain: 'chain (one child)',
  branch: 'branch (2+ children)',
  leaf: 'leaf, weighted (no child: its bone is a point for the network)',
  connector: 'connector (no reference weight: kept to join the tree)',
};

/** Per bone: its place in the tree; a bone without reference weight (weighted[j] = 0) is a connector. */
export function treePlaces(parents: ArrayLike<number>, weighted: ArrayLike<number>): TreePlace[] {
  const n = parents.length;
  const children = new Array<number>(n).fill(0);
  for (let j = 0; j < n; j++) if (parents[j] >= 0) children[parents[j]]++;
  return Array.from({ length: n }, (_, j): TreePlace => {
    if (!weighted[j]) return 'connector';
    if (parents[j] < 0) return 'root';
    return children[j] === 0 ? 'leaf' : children[j] === 1 ? 'chain' : 'branch';
  });
}

/**
 * Bones bound rigidly to whole separate shells: in a mesh of two or more connected components, the
 * bone (if any) that holds at least `bound` of the weight on at least `share` of a component's
 * vertices owns that component; a bone is rigid when the shells it owns hold at least half of the
 * vertices it influences (reference weight > minWeight). A one-shell mesh has no rigid bone.
 * weights: #V x #J, component: #V component ids (-1: vertex left out), count: #components.
 */
export function rigidShellBones(weights: ArrayLike<number>, nJ: number, component: ArrayLike<number>, count: number,
  o: { bound?: number; share?: number; minWeight?: number } = {}): Uint8Array {
  const bound = o.bound ?? 0.99, share = o.share ?? 0.95, minWeight = o.minWeight ?? 1e-4;
  const nV = component.length;
  const size = new Array<number>(count).fill(0);
  for (let v = 0; v < nV; v++) if (component[v] >= 0) size[component[v]]++;
  if (size.filter((n) => n > 0).length < 2) return new Uint8Array(nJ);
  // boundCount[c * nJ + j]: vertices of c that bone j holds at >= bound.
  const boundCount = new Float64Array(count * nJ);
  const influenced = new Float64Array(nJ);
  for (let v = 0; v < nV; v++) {
    const c = component[v];
    if (c < 0) continue;
    for (let j = 0; j < nJ; j++) {
      const w = weights[v * nJ + j];
      if (w > minWeight) influenced[j]++;
      if (w >= bound) boundCount[c * nJ + j]++;
    }
  }
  const owned = new Float64Array(nJ);
  for (let c = 0; c < count; c++) {
    if (size[c] === 0) continue;
    for (let j = 0; j < nJ; j++) if (boundCount[c * nJ + j] >= share * size[c]) owned[j] += size[c];
  }
  return Uint8Array.from({ length: nJ }, (_, j) => (influenced[j] > 0 && owned[j] >= 0.5 * influenced[j] ? 1 : 0));
}

export const SIZE_BINS = ['<10', '10-19', '20-39', '40+'] as const;

/** The skeleton-size bin of a model with this many (deforming) joints. */
export function sizeBin(joints: number): (typeof SIZE_BINS)[number] {
  return joints < 10 ? '<10' : joints < 20 ? '10-19' : joints < 40 ? '20-39' : '40+';
}

/** How a predicted bone p relates to the reference bone r it took weight from. */
export const RELATIONS = ['parent', 'child', 'sibling', 'ancestor', 'descendant', 'other'] as const;
export type Relation = (typeof RELATIONS)[number];

export function relation(parents: ArrayLike<number>, r: number, p: number): Relation {
  if (parents[r] === p) return 'parent';
  if (parents[p] === r) return 'child';
  if (parents[r] >= 0 && parents[r] === parents[p]) return 'sibling';
  const isAncestor = (a: number, of: number) => {
    for (let x = parents[of], steps = 0; x >= 0 && steps <= parents.length; x = parents[x], steps++) if (x === a) return true;
    return false;
  };
  if (isAncestor(p, r)) return 'ancestor';
  if (isAncestor(r, p)) return 'descendant';
  return 'other';
}

// The leaf tails of the skin-breakdown experiment are the pipeline's (the rigid pieces use them too).
export { withLeafTails } from '../../web/src/base/leafTails.ts';
