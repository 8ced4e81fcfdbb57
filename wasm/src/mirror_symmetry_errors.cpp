// Mirror-symmetry error about each axis plane through the bounding-box centre
// (rignet_core.h, rn_mirror_symmetry_errors): mean distance from each mirrored vertex to the
// nearest point of the surface (BVH closest-point query, bvh.h), over the box diagonal. RigNet
// assumes left/right symmetry about x = 0 with y up; the app uses these errors to spot a model
// whose symmetry plane is not x.
#include <cmath>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_mirror_symmetry_errors(const float* V, int nV, const int* F, int nF, float* errors_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (!errors_out) return RN_ERR_INVALID_ARGUMENT;
    float box[6];
    if ((s = rn_bounding_box(V, nV, box)) != RN_OK) return s;
    const rn::Vec3 lo = rn::load_vec3(box), hi = rn::load_vec3(box + 3);
    const double diag = rn::norm(hi - lo);
    if (!(diag > 0) || !std::isfinite(diag)) return RN_ERR_DEGENERATE_MESH;
    const rn::Bvh bvh(V, nV, F, nF);
    for (int axis = 0; axis < 3; ++axis) {
      const double centre = 0.5 * (lo[axis] + hi[axis]);
      double sum = 0;
      for (int v = 0; v < nV; ++v) {
        float m[3] = {V[3 * size_t(v)], V[3 * size_t(v) + 1], V[3 * size_t(v) + 2]};
        m[axis] = float(2.0 * centre - m[axis]);
        sum += std::sqrt(bvh.closest_point(m).dist2);
      }
      errors_out[axis] = float(sum / nV / diag);
    }
    return RN_OK;
  });
}
