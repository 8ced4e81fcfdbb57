// Argument check for the functions that take faces without positions (connectivity only):
// nV >= 1 vertices, nF >= 0 faces whose indices are in range. Complements check.h.
#pragma once
#include "rignet_core.h"

namespace rn {

inline int check_faces(const int* F, int nF, int nV) {
  if (nV <= 0) return RN_ERR_EMPTY_MESH;
  if (nF < 0 || (nF > 0 && !F)) return RN_ERR_INVALID_ARGUMENT;
  if (nV > RN_MAX_VERTICES || nF > RN_MAX_FACES) return RN_ERR_TOO_LARGE;
  for (long i = 0; i < 3L * nF; ++i)
    if (F[i] < 0 || F[i] >= nV) return RN_ERR_INDEX_OUT_OF_RANGE;
  return RN_OK;
}

}  // namespace rn
