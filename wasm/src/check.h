// Argument checks shared by the entry points: each returns RN_OK or the status to refuse with.
#pragma once
#include <cmath>
#include "rignet_core.h"

namespace rn {

inline int check_points(const float* P, int n) {
  if (n < 0 || (n > 0 && !P)) return RN_ERR_INVALID_ARGUMENT;
  if (n > RN_MAX_VERTICES) return RN_ERR_TOO_LARGE;
  for (long i = 0; i < 3L * n; ++i)
    if (!std::isfinite(P[i])) return RN_ERR_NON_FINITE;
  return RN_OK;
}

// A triangle mesh as the algorithms need it: at least one vertex and face, finite, in range.
inline int check_mesh(const float* V, int nV, const int* F, int nF) {
  if (nV <= 0 || nF <= 0 || !V || !F) return RN_ERR_EMPTY_MESH;
  if (nV > RN_MAX_VERTICES || nF > RN_MAX_FACES) return RN_ERR_TOO_LARGE;
  int s = check_points(V, nV);
  if (s != RN_OK) return s;
  for (long i = 0; i < 3L * nF; ++i)
    if (F[i] < 0 || F[i] >= nV) return RN_ERR_INDEX_OUT_OF_RANGE;
  return RN_OK;
}

// Parents form one tree: exactly one -1, every other entry in range, no cycle.
inline int check_skeleton(const float* J, const int* parents, int nJ) {
  if (nJ <= 0 || !J || !parents) return RN_ERR_INVALID_ARGUMENT;
  if (nJ > RN_MAX_JOINTS) return RN_ERR_TOO_LARGE;
  int s = check_points(J, nJ);
  if (s != RN_OK) return s;
  int roots = 0;
  for (int j = 0; j < nJ; ++j) {
    if (parents[j] == -1) ++roots;
    else if (parents[j] < 0 || parents[j] >= nJ) return RN_ERR_INDEX_OUT_OF_RANGE;
  }
  if (roots != 1) return RN_ERR_INVALID_SKELETON;
  for (int j = 0; j < nJ; ++j) {  // walking up from any joint must reach the root in < nJ steps
    int k = j, steps = 0;
    while (parents[k] != -1) {
      k = parents[k];
      if (++steps > nJ) return RN_ERR_INVALID_SKELETON;
    }
  }
  return RN_OK;
}

}  // namespace rn
