/**
 * The human proportions fitHumanoid (web/src/avatar/fitHumanoid.ts) places joints by where the
 * geometry shows no feature (a straight limb, the spine), measured on the reference rigs of a data
 * set's humanoids, so the constants are fitted on train.txt and only reported on val.txt and CC0.
 *
 * A model counts when its own rig, prepared as an avatar (prepareAvatar: Y up, facing +Z), is read
 * as a humanoid; only the joints of the file itself are used (none the preparation inserted). Per
 * proportion: the number of models with the joints it needs, the median, the quartiles, and the
 * constant as fitHumanoid has it.
 *   npx tsx scripts/humanoid-proportions.ts [--data DIR] [--list train.txt] [--limit N] [--md FILE]
 * (default: the data root's rignet-v1 with train.txt; --md writes the report to FILE, docs/HUMAN-PROPORTIONS.md).
 */
import { existsSync, writeFileSync } from 'node:fs';
import { prepareAvatar } from '../web/src/avatar/avatarRig.ts';
import { HUMAN_PROPORTIONS } from '../web/src/avatar/fitHumanoid.ts';
import type { HumanBoneName } from '../web/src/avatar/humanoidLabels.ts';
import type { Skeleton } from '../web/src/base/types.ts';
import { datasetEntries } from '../web/src/cli/evalDataset.ts';
import { openModelFiles } from '../web/src/cli/modelFiles.ts';
import { formatRunHeader, runInfo } from '../web/src/cli/runHeader.ts';
import { referenceAsRigResult, referenceRig } from '../web/src/eval/referenceRig.ts';
import { installNodePolyfills } from '../web/src/load/nodePolyfills.ts';
import { dataPath } from '../tests/fixtures/sharedData.ts';

const arg = (name: string) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1]! : undefined;
};
const data = arg('--data') ?? dataPath('rignet-v1');
const list = arg('--list') ?? (arg('--data') ? undefined : 'train.txt');
const limit = arg('--limit') === undefined ? undefined : Number(arg('--limit'));
const md = arg('--md');
if (!existsSync(data)) {
  console.error(`humanoid-proportions: ${data} not found (set RIGNET_DATA to the data root, or --data DIR)`);
  process.exit(2);
}
installNodePolyfills();

type P3 = [number, number, number];
const at = (s: Skeleton, j: number): P3 => [s.joints[3 * j]!, s.joints[3 * j + 1]!, s.joints[3 * j + 2]!];
const sub = (a: P3, b: P3): P3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: P3, b: P3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** Where p projects on a -> b, as a fraction of it. */
const along = (p: P3, a: P3, b: P3) => dot(sub(p, a), sub(b, a)) / Math.max(dot(sub(b, a), sub(b, a)), 1e-12);

const samples: Record<keyof typeof HUMAN_PROPORTIONS, number[]> = {
  knee: [], elbow: [], spine: [], chest: [], upperChest: [], pelvisAboveHips: [], ankle: [], clavicle: [],
};
let models = 0, humanoids = 0;
for (const entry of datasetEntries(data, list, limit)) {
  models++;
  let avatar;
  try {
    avatar = prepareAvatar(referenceAsRigResult(referenceRig(await openModelFiles([entry.path]))));
  } catch {
    continue;
  }
  if (!avatar.humanoid) continue;
  humanoids++;
  const s = avatar.result.skeleton;
  // A labelled joint of the file itself (not one the preparation inserted).
  const joint = (bone: HumanBoneName) => {
    const j = avatar.labels.indexOf(bone);
    return j >= 0 && avatar.inputNames[j] ? at(s, j) : undefined;
  };
  let minY = Infinity, maxY = -Infinity;
  const v = avatar.result.mesh.positions;
  for (let i = 1; i < v.length; i += 3) [minY, maxY] = [Math.min(minY, v[i]!), Math.max(maxY, v[i]!)];
  const H = maxY - minY;
  const hips = joint('hips'), neck = joint('neck');
  for (const side of ['left', 'right'] as const) {
    const cap = side === 'left' ? 'left' : 'right';
    const [upLeg, knee, foot] = [joint(`${cap}UpperLeg`), joint(`${cap}LowerLeg`), joint(`${cap}Foot`)];
    if (upLeg && knee && foot) samples.knee.push(along(knee, upLeg, foot));
    if (foot) samples.ankle.push((foot[1] - minY) / H);
    const [arm, elbow, hand] = [joint(`${cap}UpperArm`), joint(`${cap}LowerArm`), joint(`${cap}Hand`)];
    if (arm && elbow && hand) samples.elbow.push(along(elbow, arm, hand));
    const shoulder = joint(`${cap}Shoulder`);
    if (shoulder && arm && hips && Math.abs(arm[0] - hips[0]) > 1e-6) samples.clavicle.push((shoulder[0] - hips[0]) / (arm[0] - hips[0]));
  }
  if (hips && neck && neck[1] > hips[1]) {
    for (const bone of ['spine', 'chest', 'upperChest'] as const) {
      const p = joint(bone);
      if (p) samples[bone].push((p[1] - hips[1]) / (neck[1] - hips[1]));
    }
  }
  const legs = [joint('leftUpperLeg'), joint('rightUpperLeg')];
  if (hips && legs[0] && legs[1]) samples.pelvisAboveHips.push((hips[1] - (legs[0][1] + legs[1][1]) / 2) / H);
}

const quantile = (xs: number[], q: number) => {
  const s = [...xs].sort((a, b) => a - b);
  if (s.length === 0) return NaN;
  const i = q * (s.length - 1), lo = Math.floor(i), hi = Math.ceil(i);
  return s[lo]! + (s[hi]! - s[lo]!) * (i - lo);
};
const f = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '–');
const lines = [
  ...formatRunHeader('Human proportions of the reference rigs', { ...runInfo(), command: `npx tsx scripts/humanoid-proportions.ts ${process.argv.slice(2).join(' ')}` }), '',
  `${data}${list ? `, ${list}` : ''}: ${humanoids} of ${models} models read as humanoids (their own rigs, prepared as avatars). The proportions fitHumanoid (web/src/avatar/fitHumanoid.ts) uses where the geometry shows no joint; its constants are these medians, rounded.`, '',
  '| proportion | what | samples (limbs: one a side) | median | quartiles | fitHumanoid |',
  '|---|---|---|---|---|---|',
  ...Object.entries(HUMAN_PROPORTIONS).map(([key, { what, value }]) => {
    const xs = samples[key as keyof typeof samples];
    return `| ${key} | ${what} | ${xs.length} | ${f(quantile(xs, 0.5))} | ${f(quantile(xs, 0.25))} – ${f(quantile(xs, 0.75))} | ${f(value)} |`;
  }),
];
if (md) writeFileSync(md, lines.join('\n') + '\n');
console.log(lines.join('\n'));
