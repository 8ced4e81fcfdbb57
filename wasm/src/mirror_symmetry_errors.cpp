// Mirror-symmetry error about each axis plane through the bounding-box centre
// (rignet_core.h, rn_mirror_symmetry_errors): mean distance from each mirrored vertex to the
// nearest point of the surface (BVH closest-point query, bvh.h), over the box diagonal. RigNet
// assumes left/right symmetry about x = 0 with y up; the app uses these errors to spot a model
// whose symmetry plane is not x. The mean is taken over at most kMaxQueries vertices, evenly
// spaced in index order (all of them below that): a mean of 2,000 distances is within a few
// percent of the full one (mirror_symmetry_errors_test.cpp), which decides nothing the app asks
// (the smallest of the three, by a factor of 1.5), and costs a third at 5K vertices.
#include <cmath>
#include <cstdint>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {
constexpr int kMaxQueries = 2000;
}  // namespace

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
    const int queries = nV < kMaxQueries ? nV : kMaxQueries;
    for (int axis = 0; axis < 3; ++axis) {
      const double centre = 0.5 * (lo[axis] + hi[axis]);
      double sum = 0;
      for (int q = 0; q < queries; ++q) {
        const size_t v = size_t(int64_t(q) * nV / queries);  // q-th of `queries` evenly spaced
        float m[3] = {V[3 * v], V[3 * v + 1], V[3 * v + 2]};
        m[axis] = float(2.0 * centre - m[axis]);
        sum += std::sqrt(bvh.closest_point(m).dist2);
      }
      errors_out[axis] = float(sum / queries / diag);
    }
    return RN_OK;
  });
}
