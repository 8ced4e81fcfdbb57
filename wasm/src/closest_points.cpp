// Closest surface point of each query point (rignet_core.h, rn_closest_points): face and
// barycentric weights, through the BVH's nearest-triangle query (bvh.h). With
// rn_interpolate_attributes it carries skinning weights from the simplified mesh back to every
// original vertex smoothly (RigNet copies the nearest remeshed vertex's weights).
#include <cmath>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

int rn_closest_points(const float* V, int nV, const int* F, int nF, const float* P, int nP,
                      int* face_out, float* bary_out, float* dist_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nP < 0 || (nP > 0 && (!P || !face_out || !bary_out || !dist_out)))
      return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(P, nP)) != RN_OK) return s;
    const rn::Bvh bvh(V, nV, F, nF);
    for (int i = 0; i < nP; ++i) {
      const rn::SurfacePoint sp = bvh.closest_point(P + 3 * size_t(i));
      face_out[i] = sp.face;
      for (int k = 0; k < 3; ++k) bary_out[3 * size_t(i) + k] = float(sp.bary[k]);
      dist_out[i] = float(std::sqrt(sp.dist2));
    }
    return RN_OK;
  });
}
