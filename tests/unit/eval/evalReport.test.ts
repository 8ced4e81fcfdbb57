// The evaluation report: means over valid models, invalid models counted with their reasons, the
// percentages of docs/EVALUATION.md (distances x 100) and the published rows beside ours.
import { describe, expect, it } from 'vitest';
import { formatEvalMarkdown, summariseEvaluations } from '../../../web/src/eval/evalReport';
import type { ModelEvaluation } from '../../../web/src/eval/evaluateModel';

function skeleton(iou: number, cdJ2J: number, grossFailure = 0) {
  return { valid: true as const, iou, precision: iou, recall: iou, cdJ2J, cdJ2B: cdJ2J / 2, cdB2B: cdJ2J / 4, matchedJoints: 10, predictedJoints: 20, referenceJoints: 20, grossFailure };
}
function skinning(avgL1: number) {
  return { valid: true as const, precision: 0.8, recall: 0.9, avgL1, avgDistance: 0.004, maxDistance: 0.03 };
}
const model = (name: string, methods: ModelEvaluation['methods']): ModelEvaluation => ({
  name, vertices: 1000, faces: 2000, referenceJoints: 20, fileJoints: 20, droppedVertices: 0, methods,
});

const models: ModelEvaluation[] = [
  model('a', { rignet: { skeleton: { metrics: skeleton(0.6, 0.04), seconds: 2 }, skinning: { metrics: skinning(0.4), seconds: 1 } } }),
  model('b', { rignet: { skeleton: { metrics: skeleton(0.4, 0.02, 1), seconds: 4 }, skinning: { metrics: skinning(0.2), seconds: 3 } } }),
  model('c', { rignet: { skeleton: { metrics: { valid: false, reason: 'NO_JOINTS: no joint found' }, seconds: 9 }, skinning: { metrics: skinning(0.3), seconds: 2 } } }),
];

describe('evaluation report', () => {
  const report = summariseEvaluations(models, ['# Quality'], 'toy set', ['a note']);

  it('averages valid models, counts the invalid one and takes the median seconds over all', () => {
    const s = report.skeleton.rignet!;
    expect(s.models).toBe(3);
    expect(s.invalidModels).toBe(1);
    expect(s.means!.iou).toBeCloseTo(0.5, 12);
    expect(s.means!.cdJ2J).toBeCloseTo(0.03, 12);
    expect(s.medianSeconds).toBe(4);
    expect(report.skinning.rignet!.means!.avgL1).toBeCloseTo(0.3, 12);
    expect(report.skinning.rignet!.invalidModels).toBe(0);
  });

  it('prints percentages, the published rows, the notes and the invalid reasons', () => {
    const md = formatEvalMarkdown(report);
    expect(md.startsWith('# Quality\n')).toBe(true);
    expect(md).toMatch(/\| rignet-web \(ours\) \| toy set \| 3 \| 1 \| 50\.0 \| 50\.0 \| 50\.0 \| 3\.00 \| 1\.50 \| 0\.75 \| 20\.0 \/ 20\.0 \| 50\.0 \| 4\.00 \|/);
    expect(md).toMatch(/\| rignet-web \(ours\) \| toy set \| 3 \| 0 \| 80\.0 \| 90\.0 \| 0\.300 \| 0\.0040 \| 0\.030 \| 2\.00 \|/);
    expect(md).toContain('| RigNet (published) |');
    expect(md).toContain('61.6 | 67.6 | 58.9 | 3.90 | 2.40 | 2.20');
    expect(md).toContain('| BBW (published) |');
    expect(md).toContain('- a note');
    expect(md).toContain('- rignet-web (ours), skeleton, c: NO_JOINTS: no joint found');
    expect(md).toMatch(/\| c \| 1000 \| 20 \| invalid \|/);
  });
});
