import { describe, expect, it } from 'vitest';
import { aggregateDataset, type ModelOutcome } from '../../../web/src/eval/datasetAggregate';
import type { SkinningMetrics } from '../../../web/src/eval/skinningMetrics';

const skin = (precision: number, avgL1: number): SkinningMetrics => ({
  valid: true,
  precision,
  recall: 1,
  avgL1,
  avgDistance: 0,
  maxDistance: 0,
});

describe('aggregateDataset', () => {
  it('averages valid models, counts invalid ones and takes the median seconds of all', () => {
    const outcomes: ModelOutcome<SkinningMetrics>[] = [
      { name: 'a', metrics: skin(0.5, 0.2), seconds: 3 },
      { name: 'b', metrics: { valid: false, reason: 'no predicted joint' }, seconds: 100 },
      { name: 'c', metrics: skin(1, 0.4), seconds: 1 },
      { name: 'd', metrics: skin(0.75, 0.6), seconds: 2 },
    ];
    const row = aggregateDataset(outcomes);
    expect(row.models).toBe(4);
    expect(row.invalidModels).toBe(1);
    expect(row.invalid).toEqual([{ name: 'b', reason: 'no predicted joint' }]);
    expect(row.means?.precision).toBeCloseTo(0.75, 12);
    expect(row.means?.avgL1).toBeCloseTo(0.4, 12);
    expect(row.means?.recall).toBe(1);
    expect(row.medianSeconds).toBe(2.5);
  });

  it('has no means, not NaN, when every model is invalid', () => {
    const row = aggregateDataset<SkinningMetrics>([
      { name: 'x', metrics: { valid: false, reason: 'r' }, seconds: 1 },
    ]);
    expect(row.means).toBeNull();
    expect(row.invalidModels).toBe(1);
    expect(aggregateDataset([]).medianSeconds).toBeNull();
  });
});
