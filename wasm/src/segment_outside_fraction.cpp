// Fraction of a straight segment outside the surface (rignet_core.h,
// rn_segment_outside_fraction): BoneNet's fourth edge feature and the penalty for a candidate
// bone that leaves the mesh (RigNet section 5). Evenly spaced samples, ends included, each
// classified by the parity vote of rn_inside (inside.h); the inside test's grid and crossing
// columns are built once for all segments.
#include <algorithm>
#include <cmath>

#include "check.h"
#include "guard.h"
#include "inside.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_segment_outside_fraction(const float* V, int nV, const int* F, int nF, const float* A,
                                const float* B, int nS, int samples, float* frac_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nS < 0 || (nS > 0 && (!A || !B || !frac_out))) return RN_ERR_INVALID_ARGUMENT;
    if (samples < 2 || samples > (1 << 20)) return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(A, nS)) != RN_OK) return s;
    if ((s = rn::check_points(B, nS)) != RN_OK) return s;
    // Samples lie between their segment's ends, so the ends bound their coordinates.
    const float reach = std::max(rn::largest_coordinate(A, size_t(nS)), rn::largest_coordinate(B, size_t(nS)));
    rn::InsideTest inside(V, nV, F, nF, reach);
    for (int i = 0; i < nS; ++i) {
      const rn::Vec3 a = rn::load_vec3(A + 3 * size_t(i)), b = rn::load_vec3(B + 3 * size_t(i));
      int outside = 0;
      for (int k = 0; k < samples; ++k) {
        float p[3];
        rn::store_vec3(a + (b - a) * (double(k) / (samples - 1)), p);
        outside += !inside(p);
      }
      frac_out[i] = static_cast<float>(double(outside) / samples);
    }
    return RN_OK;
  });
}
