/**
 * A finding's fix as the app offers it: the words on its button, and for a re-detect the level of
 * detail it asks for. The workspace applies a fix with the actions the panels already have (Set
 * parent, Make root, Re-connect, the level-of-detail slider).
 */
import type { FindingFix } from '../base/finding.ts';
import type { Skeleton } from '../base/types.ts';

/** One level of detail, as a factor on the mean-shift bandwidth h: the joints along a chain drop by
 * about a fifth per step, enough to merge joints found twice without skipping past the right count. */
export const DETAIL_STEP = 1.25;

/** The button's words; joint names as the skeleton being edited has them. */
export function fixLabel(fix: FindingFix, skeleton: Skeleton): string {
  const name = (j: number) => skeleton.names[j] ?? `joint ${j}`;
  switch (fix.action) {
    case 'set-parent': return `Hang ${name(fix.joint)} from ${name(fix.parent)}`;
    case 'set-root': return `Make ${name(fix.joint)} the root`;
    case 'reconnect': return 'Re-connect the bones';
    case 'redetect': return `Find ${fix.detail === 'lower' ? 'fewer' : 'more'} joints${fix.symmetry ? ', left/right symmetric' : ''}`;
  }
}

/**
 * The bandwidth one level of detail lower (larger h: fewer joints) or higher (smaller h: more)
 * than h, kept within the slider's [min, max]; h itself when it is already at that end.
 */
export function steppedBandwidth(h: number, detail: 'lower' | 'higher', min: number, max: number): number {
  return Math.min(max, Math.max(min, detail === 'lower' ? h * DETAIL_STEP : h / DETAIL_STEP));
}
