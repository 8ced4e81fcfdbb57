// Where a leaf bone ends (rignet_core.h, rn_leaf_tails). A glTF stores joints, not bone tails, so a
// leaf's bone (a hand without fingers, a head, a tail tip) is a point for the skinning, and the
// volume it should take (the rest of the hand, the skull) goes to its parent instead. Its tail is
// taken along the parent's direction, as far as a share of the way to the surface, so it stays
// inside the body it deforms.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "inside.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_leaf_tails(const float* V, int nV, const int* F, int nF, const float* J, const int* parents,
                  int nJ, float surface_fraction, float max_length, float* tails_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (!tails_out || !(surface_fraction >= 0 && surface_fraction <= 1) || !(max_length >= 0) ||
        !std::isfinite(max_length))
      return RN_ERR_INVALID_ARGUMENT;
    std::vector<char> has_child(nJ, 0);
    for (int j = 0; j < nJ; ++j)
      if (parents[j] >= 0) has_child[parents[j]] = 1;
    const rn::Bvh bvh(V, nV, F, nF);
    rn::InsideTest inside(V, nV, F, nF, rn::largest_coordinate(J, size_t(nJ)));
    const float inf = std::numeric_limits<float>::infinity();
    for (int j = 0; j < nJ; ++j) {
      const rn::Vec3 joint = rn::load_vec3(J + 3 * size_t(j));
      rn::store_vec3(joint, tails_out + 3 * size_t(j));
      const int p = parents[j];
      if (has_child[j] || p < 0) continue;
      const rn::Vec3 along = joint - rn::load_vec3(J + 3 * size_t(p));
      const double length = rn::norm(along);
      // A leaf outside the surface has no volume of its own to take.
      if (!(length > 0) || !inside(J + 3 * size_t(j))) continue;
      float unit[3];
      rn::store_vec3(along * (1.0 / length), unit);
      const rn::RayHit hit = bvh.closest_hit(J + 3 * size_t(j), unit, inf);
      double reach = max_length * length;
      if (hit.face >= 0) reach = std::min(reach, double(surface_fraction) * hit.t);
      rn::store_vec3(joint + along * (reach / length), tails_out + 3 * size_t(j));
    }
    return RN_OK;
  });
}
