// Barycentric interpolation of per-vertex attributes (rignet_core.h, rn_interpolate_attributes):
// A_out[p] = sum_i bary[p][i] A[F[face[p]][i]], the second half of the transfer from the
// simplified mesh back to the original (rn_closest_points gives face and bary).
#include <cmath>

#include "face_check.h"
#include "guard.h"
#include "rignet_core.h"

int rn_interpolate_attributes(const int* F, int nF, const float* A, int nV, int C,
                              const int* face, const float* bary, int nP, float* A_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_faces(F, nF, nV);
    if (s != RN_OK) return s;
    if (nF == 0) return RN_ERR_EMPTY_MESH;
    if (C < 1 || C > (1 << 16) || !A || nP < 0) return RN_ERR_INVALID_ARGUMENT;
    if (nP > 0 && (!face || !bary || !A_out)) return RN_ERR_INVALID_ARGUMENT;
    if (size_t(nV) * size_t(C) > (size_t(1) << 31)) return RN_ERR_TOO_LARGE;
    for (size_t i = 0; i < size_t(nV) * C; ++i)
      if (!std::isfinite(A[i])) return RN_ERR_NON_FINITE;
    for (int p = 0; p < nP; ++p) {
      if (face[p] < 0 || face[p] >= nF) return RN_ERR_INDEX_OUT_OF_RANGE;
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(bary[3 * size_t(p) + k])) return RN_ERR_NON_FINITE;
    }
    for (int p = 0; p < nP; ++p) {
      const int* f = F + 3 * size_t(face[p]);
      const float* w = bary + 3 * size_t(p);
      float* out = A_out + size_t(p) * C;
      const float* a0 = A + size_t(f[0]) * C;
      const float* a1 = A + size_t(f[1]) * C;
      const float* a2 = A + size_t(f[2]) * C;
      for (int c = 0; c < C; ++c)
        out[c] = float(double(w[0]) * a0[c] + double(w[1]) * a1[c] + double(w[2]) * a2[c]);
    }
    return RN_OK;
  });
}
