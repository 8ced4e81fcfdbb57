/**
 * A data set's row of the report (docs/EVALUATION.md): the mean of each figure over the valid models, how
 * many models were invalid (never silently dropped), and the median seconds per model.
 */
import { median } from '../base/median';
import type { InvalidModel } from './skeletonMetrics';

/** The numeric figures of a metrics record (SkeletonMetrics, SkinningMetrics, ...). */
export type Figures<M> = { [K in keyof M as M[K] extends number ? K : never]: number };

/** One model's outcome: its metrics (or why it is invalid) and how long the method took on it. */
export interface ModelOutcome<M extends { valid: true }> {
  name: string;
  metrics: M | InvalidModel;
  /** Wall-clock seconds of the method on this model (invalid models took time too). */
  seconds: number;
}

export interface DatasetAggregate<M extends { valid: true }> {
  models: number;
  invalidModels: number;
  /** Names and reasons of the invalid models, so the report can list them. */
  invalid: { name: string; reason: string }[];
  /** Mean over valid models of every numeric figure; null when no model is valid. */
  means: Figures<M> | null;
  /** Median over all models of the seconds per model; null for an empty data set. */
  medianSeconds: number | null;
}

/** Aggregates the per-model outcomes of one method on one data set. */
export function aggregateDataset<M extends { valid: true }>(
  outcomes: readonly ModelOutcome<M>[],
): DatasetAggregate<M> {
  const valid: M[] = [];
  const invalid: { name: string; reason: string }[] = [];
  for (const outcome of outcomes) {
    if (outcome.metrics.valid) valid.push(outcome.metrics);
    else invalid.push({ name: outcome.name, reason: outcome.metrics.reason });
  }

  let means: Figures<M> | null = null;
  if (valid.length > 0) {
    const sums: Record<string, number> = {};
    for (const [key, value] of Object.entries(valid[0])) if (typeof value === 'number') sums[key] = 0;
    for (const metrics of valid) {
      for (const key of Object.keys(sums)) {
        const value = (metrics as Record<string, unknown>)[key];
        if (typeof value !== 'number' || !Number.isFinite(value)) {
          throw new Error(`datasetAggregate: figure ${key} is ${String(value)} on a valid model`);
        }
        sums[key] += value;
      }
    }
    for (const key of Object.keys(sums)) sums[key] /= valid.length;
    means = sums as Figures<M>;
  }

  return {
    models: outcomes.length,
    invalidModels: invalid.length,
    invalid,
    means,
    medianSeconds: outcomes.length > 0 ? median(outcomes.map((o) => o.seconds)) : null,
  };
}
