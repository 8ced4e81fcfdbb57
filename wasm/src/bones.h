// A skeleton's bones as RigNet defines them (rn_volumetric_geodesic, rn_bone_heat): joint j's bone
// is the segments from j to each of its children; a leaf's bone is the joint's point.
#pragma once
#include <vector>

#include "vec3.h"

namespace rn {

struct Bones {
  // J: #J x 3, parents: #J (checked by check_skeleton).
  Bones(const float* J, const int* parents, int nJ) : J(J), offset(nJ + 1, 0), children(nJ > 0 ? nJ - 1 : 0) {
    for (int j = 0; j < nJ; ++j)
      if (parents[j] >= 0) ++offset[parents[j] + 1];
    for (int j = 0; j < nJ; ++j) offset[j + 1] += offset[j];
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (int j = 0; j < nJ; ++j)
      if (parents[j] >= 0) children[fill[parents[j]]++] = j;
  }

  // The point of bone j nearest to q (the first of equally near segments: children in index order).
  Vec3 closest_point(int j, const Vec3& q) const {
    const Vec3 joint = load_vec3(J + 3 * j);
    Vec3 p = joint;
    double best = squared_norm(q - joint);
    for (int c = offset[j]; c < offset[j + 1]; ++c) {
      const Vec3 on = closest_point_on_segment(q, joint, load_vec3(J + 3 * children[c]));
      const double d2 = squared_norm(q - on);
      if (d2 < best) {
        best = d2;
        p = on;
      }
    }
    return p;
  }

  const float* J;
  std::vector<int> offset, children;  // CSR: the children of joint j are children[offset[j] .. offset[j + 1])
};

}  // namespace rn
