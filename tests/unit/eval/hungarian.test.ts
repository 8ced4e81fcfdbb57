import { describe, expect, it } from 'vitest';
import { mulberry32 } from '../../../web/src/base/seededRandom';
import { hungarian } from '../../../web/src/eval/hungarian';

/** Minimum total cost over all injective maps of the smaller side into the larger (brute force). */
function bruteForceMinimum(cost: Float64Array, rows: number, columns: number): number {
  const small = Math.min(rows, columns);
  const large = Math.max(rows, columns);
  const at = (s: number, l: number) => (rows <= columns ? cost[s * columns + l] : cost[l * columns + s]);
  let best = Number.POSITIVE_INFINITY;
  const used = new Array<boolean>(large).fill(false);
  const walk = (s: number, sum: number) => {
    if (s === small) {
      best = Math.min(best, sum);
      return;
    }
    for (let l = 0; l < large; l++) {
      if (used[l]) continue;
      used[l] = true;
      walk(s + 1, sum + at(s, l));
      used[l] = false;
    }
  };
  walk(0, 0);
  return best;
}

describe('hungarian', () => {
  it('solves a known 3 x 3 problem', () => {
    // Optimum: row 0 -> 1, row 1 -> 0, row 2 -> 2, cost 1 + 2 + 2 = 5.
    const cost = Float64Array.of(4, 1, 3, 2, 0, 5, 3, 2, 2);
    const { rowToColumn, columnToRow, totalCost } = hungarian(cost, 3, 3);
    expect(Array.from(rowToColumn)).toEqual([1, 0, 2]);
    expect(Array.from(columnToRow)).toEqual([1, 0, 2]);
    expect(totalCost).toBe(5);
  });

  it('matches brute force on random square and rectangular matrices of sizes 1..7', () => {
    const random = mulberry32(7);
    for (let trial = 0; trial < 300; trial++) {
      const rows = 1 + Math.floor(random() * 7);
      const columns = 1 + Math.floor(random() * 7);
      const cost = new Float64Array(rows * columns);
      // Integer costs create ties, which exercise the potentials more than distinct reals do.
      for (let k = 0; k < cost.length; k++) cost[k] = trial % 2 ? Math.floor(random() * 5) : random() * 10;
      const { rowToColumn, columnToRow, totalCost } = hungarian(cost, rows, columns);

      // A valid one-to-one assignment of min(rows, columns) pairs...
      const pairs = Array.from(rowToColumn).filter((c) => c >= 0);
      expect(pairs.length).toBe(Math.min(rows, columns));
      expect(new Set(pairs).size).toBe(pairs.length);
      for (let r = 0; r < rows; r++) if (rowToColumn[r] >= 0) expect(columnToRow[rowToColumn[r]]).toBe(r);
      let sum = 0;
      for (let r = 0; r < rows; r++) if (rowToColumn[r] >= 0) sum += cost[r * columns + rowToColumn[r]];
      expect(totalCost).toBeCloseTo(sum, 9);
      // ...of minimum cost.
      expect(totalCost).toBeCloseTo(bruteForceMinimum(cost, rows, columns), 9);
    }
  });

  it('handles empty sides and rejects bad input', () => {
    expect(hungarian(new Float64Array(0), 0, 4).columnToRow).toEqual(Int32Array.of(-1, -1, -1, -1));
    expect(() => hungarian(Float64Array.of(1, 2), 2, 2)).toThrow(/entries/);
    expect(() => hungarian(Float64Array.of(1, Number.NaN), 1, 2)).toThrow(/not finite/);
  });
});
