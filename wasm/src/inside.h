// Internal: the inside/outside test of rn_inside, for the other functions that need it.
#pragma once
#include "bvh.h"

namespace rn {

// True when p is inside the surface: majority of the crossing parities along three fixed
// directions (inside.cpp).
bool point_inside(const Bvh& bvh, const float p[3]);

}  // namespace rn
