/**
 * Minimum-cost one-to-one assignment on a rectangular cost matrix (the Hungarian algorithm), O(n^2 m)
 * for n <= m: Kuhn-Munkres with row/column potentials and shortest augmenting paths, in the
 * Jonker-Volgenant style (each row is added by one Dijkstra-like sweep over the reduced costs
 * cost[i][j] - u[i] - v[j] >= 0).
 *
 * References: H. W. Kuhn, "The Hungarian method for the assignment problem", 1955;
 * R. Jonker, A. Volgenant, "A shortest augmenting path algorithm for dense and sparse linear
 * assignment problems", Computing 1987.
 *
 * The skeleton metrics use it to pair predicted and reference joints one to one (docs/EVALUATION.md, IoU).
 */

export interface Assignment {
  /** #rows: the column given to each row, -1 for rows left over when rows > columns. */
  rowToColumn: Int32Array;
  /** #columns: the row given to each column, -1 for columns left over when columns > rows. */
  columnToRow: Int32Array;
  /** Sum of the costs of the min(rows, columns) assigned pairs. */
  totalCost: number;
}

/**
 * Solve the assignment for cost, #rows x #columns row-major, all finite. Every one of the
 * min(rows, columns) entries of the smaller side gets a distinct partner on the larger side.
 */
export function hungarian(cost: ArrayLike<number>, rows: number, columns: number): Assignment {
  if (cost.length !== rows * columns) {
    throw new Error(`hungarian: cost has ${cost.length} entries, expected ${rows} x ${columns}`);
  }
  for (let k = 0; k < cost.length; k++) {
    if (!Number.isFinite(cost[k])) throw new Error(`hungarian: cost entry ${k} is not finite`);
  }
  const rowToColumn = new Int32Array(rows).fill(-1);
  const columnToRow = new Int32Array(columns).fill(-1);
  if (rows === 0 || columns === 0) return { rowToColumn, columnToRow, totalCost: 0 };

  // The sweep below needs n <= m; a tall matrix is solved as its transpose.
  const transposed = rows > columns;
  const n = transposed ? columns : rows;
  const m = transposed ? rows : columns;
  const at = transposed
    ? (i: number, j: number) => cost[j * columns + i]
    : (i: number, j: number) => cost[i * columns + j];

  const matchOfColumn = solveRowsIntoColumns(at, n, m);

  let totalCost = 0;
  for (let j = 0; j < m; j++) {
    const i = matchOfColumn[j];
    if (i < 0) continue;
    const row = transposed ? j : i;
    const column = transposed ? i : j;
    rowToColumn[row] = column;
    columnToRow[column] = row;
    totalCost += cost[row * columns + column];
  }
  return { rowToColumn, columnToRow, totalCost };
}

/**
 * Core sweep for n <= m (1-based internally, index 0 is the virtual start column of each augmenting
 * path). Returns #m: the row (0-based) matched to each column, -1 where none.
 */
function solveRowsIntoColumns(
  at: (i: number, j: number) => number,
  n: number,
  m: number,
): Int32Array {
  const u = new Float64Array(n + 1); // row potentials
  const v = new Float64Array(m + 1); // column potentials
  const rowOfColumn = new Int32Array(m + 1); // 1-based row matched to column j, 0 = free
  const previousColumn = new Int32Array(m + 1); // the augmenting path, walked back at the end
  const minReduced = new Float64Array(m + 1);
  const visited = new Uint8Array(m + 1);

  for (let i = 1; i <= n; i++) {
    // Grow a shortest path tree from row i until it reaches a free column.
    rowOfColumn[0] = i;
    let column0 = 0;
    minReduced.fill(Number.POSITIVE_INFINITY);
    visited.fill(0);
    do {
      visited[column0] = 1;
      const row0 = rowOfColumn[column0];
      let delta = Number.POSITIVE_INFINITY;
      let column1 = 0;
      for (let j = 1; j <= m; j++) {
        if (visited[j]) continue;
        const reduced = at(row0 - 1, j - 1) - u[row0] - v[j];
        if (reduced < minReduced[j]) {
          minReduced[j] = reduced;
          previousColumn[j] = column0;
        }
        if (minReduced[j] < delta) {
          delta = minReduced[j];
          column1 = j;
        }
      }
      // Shift potentials so the tree's reduced costs stay zero and the new edge becomes tight.
      for (let j = 0; j <= m; j++) {
        if (visited[j]) {
          u[rowOfColumn[j]] += delta;
          v[j] -= delta;
        } else {
          minReduced[j] -= delta;
        }
      }
      column0 = column1;
    } while (rowOfColumn[column0] !== 0);
    // Flip the matching along the path back to the virtual column.
    do {
      const column1 = previousColumn[column0];
      rowOfColumn[column0] = rowOfColumn[column1];
      column0 = column1;
    } while (column0 !== 0);
  }

  const matchOfColumn = new Int32Array(m);
  for (let j = 1; j <= m; j++) matchOfColumn[j - 1] = rowOfColumn[j] - 1;
  return matchOfColumn;
}
