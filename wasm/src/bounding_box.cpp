// Axis-aligned bounding box of a point set (rignet_core.h, rn_bounding_box): the frame of
// RigNet's normalisation and the scale of every tolerance.
#include <algorithm>

#include "check.h"
#include "guard.h"
#include "rignet_core.h"

int rn_bounding_box(const float* V, int nV, float* box_out) {
  return rn::guarded([&]() -> int {
    if (nV == 0 || !V) return RN_ERR_EMPTY_MESH;
    if (!box_out) return RN_ERR_INVALID_ARGUMENT;
    int s = rn::check_points(V, nV);
    if (s != RN_OK) return s;
    float lo[3] = {V[0], V[1], V[2]}, hi[3] = {V[0], V[1], V[2]};
    for (int v = 1; v < nV; ++v)
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], V[3 * v + i]);
        hi[i] = std::max(hi[i], V[3 * v + i]);
      }
    for (int i = 0; i < 3; ++i) {
      box_out[i] = lo[i];
      box_out[3 + i] = hi[i];
    }
    return RN_OK;
  });
}
