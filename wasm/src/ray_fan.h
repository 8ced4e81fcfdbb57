// Internal: the fan of rays of a joint (rignet_core.h, section 6): n directions evenly spaced
// in the plane perpendicular to the joint's bone. The bone runs to the joint's first child (the
// child with the smallest index); a leaf uses the bone from its parent; a lone joint, or one
// whose bones have zero length, uses the y axis. Shared by the attention supervision and the
// local shape diameter.
#pragma once
#include <vector>

#include "vec3.h"

namespace rn {

class RayFan {
 public:
  // J: #J x 3, parents: #J (already checked with check_skeleton).
  RayFan(const float* J, const int* parents, int nJ);
  // Unit bone direction of joint j.
  Vec3 bone_direction(int j) const;
  // n unit directions of joint j's fan, the i-th at angle 2 pi i / n from a fixed axis.
  void directions(int j, int n, std::vector<Vec3>* out) const;

 private:
  const float* J_;
  const int* parents_;
  std::vector<int> first_child_;
};

}  // namespace rn
