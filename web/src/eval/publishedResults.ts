/**
 * The published figures the report puts beside ours (the RigNet paper, Xu et al. 2020, Tables 1 and 2:
 * ModelsResource test split of 270 models, and later systems on the same split). Percentages as
 * printed (distances x 100); avg L1, avg / max dist as printed (plain numbers).
 * Null: not published.
 */

export interface PublishedSkeletonRow {
  method: string;
  source: string;
  iou: number | null;
  precision: number | null;
  recall: number | null;
  cdJ2J: number;
  cdJ2B: number;
  cdB2B: number;
}

export interface PublishedSkinningRow {
  method: string;
  source: string;
  precision: number;
  recall: number;
  avgL1: number;
  avgDistance: number;
  maxDistance: number;
}

const PAPER = 'Xu et al. 2020, Table 1 (test split, 270 models)';

export const PUBLISHED_SKELETON: PublishedSkeletonRow[] = [
  { method: 'RigNet', source: PAPER, iou: 61.6, precision: 67.6, recall: 58.9, cdJ2J: 3.9, cdJ2B: 2.4, cdB2B: 2.2 },
  { method: 'Pinocchio', source: PAPER, iou: 36.5, precision: 38.7, recall: 35.9, cdJ2J: 7.2, cdJ2B: 5.5, cdB2B: 4.7 },
  { method: 'Xu et al. 2019', source: PAPER, iou: 53.7, precision: 53.9, recall: 55.2, cdJ2J: 4.5, cdJ2B: 2.9, cdB2B: 2.6 },
  { method: 'MagicArticulate', source: 'as reported on the same split', iou: null, precision: null, recall: null, cdJ2J: 4.0, cdJ2B: 3.03, cdB2B: 2.59 },
  { method: 'Puppeteer', source: 'as reported on the same split', iou: null, precision: null, recall: null, cdJ2J: 3.79, cdJ2B: 2.85, cdB2B: 2.43 },
];

const PAPER_SKIN = 'Xu et al. 2020, Table 2 (test split, reference skeleton)';

export const PUBLISHED_SKINNING: PublishedSkinningRow[] = [
  { method: 'RigNet', source: PAPER_SKIN, precision: 82.3, recall: 80.8, avgL1: 0.39, avgDistance: 0.0041, maxDistance: 0.032 },
  { method: 'BBW', source: PAPER_SKIN, precision: 68.3, recall: 77.6, avgL1: 0.69, avgDistance: 0.0061, maxDistance: 0.055 },
];
