/**
 * The names of the extra chains a fitted humanoid keeps beside its standard body (extraChains.ts):
 * `<Kind><tag><n>`, the joints numbered from the body outwards ("Tail1", "HairL2", "Skirt_F1"); a
 * second chain of the same kind and tag gets a letter ("HairL_b1"). The names say what the joint is
 * to a person and to the exports: the avatar keeps them (humanoidNames), the Mixamo file carries
 * them as extra bones, and the VRM export makes each chain a spring (vrmSprings.ts).
 */

/** What a chain is, read from where it hangs and where it goes. */
export const EXTRA_CHAIN_KINDS = ['Tail', 'Hair', 'Ear', 'Skirt', 'Wing', 'Cape', 'Extra'] as const;
export type ExtraChainKind = (typeof EXTRA_CHAIN_KINDS)[number];

/** Side or direction: '' central, L/R for a pair (ears, wings, hair), _F/_B/_L/_R around the hips (a skirt). */
export type ExtraChainTag = '' | 'L' | 'R' | '_F' | '_B' | '_L' | '_R';

const PATTERN = new RegExp(`^(?:mixamorig:)?(${EXTRA_CHAIN_KINDS.join('|')})(L|R|_[FBLR])?(_[b-z])?(\\d+)$`);

/** The n-th joint (from 1) of the `copy`-th chain (from 0) of a kind and tag. */
export function extraChainJointName(kind: ExtraChainKind, tag: ExtraChainTag, copy: number, n: number): string {
  return `${kind}${tag}${copy > 0 ? `_${String.fromCharCode(97 + Math.min(copy, 25))}` : ''}${n}`;
}

/** A joint's kind when its name (with or without Mixamo's prefix) is an extra chain's; else null. */
export function extraChainKind(name: string): ExtraChainKind | null {
  const m = PATTERN.exec(name);
  return m ? (m[1] as ExtraChainKind) : null;
}
