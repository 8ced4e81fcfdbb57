// Inside/outside by ray parity (rignet_core.h, rn_inside). A ray from a point inside a closed
// surface crosses it an odd number of times. Game meshes are rarely closed, so three rays in
// fixed, non-axis-aligned directions vote: a hole, a slit or a non-manifold fin can flip one
// ray's parity but rarely two. Each direction has a different dominant axis, so from the centre
// of a box at most one of them leaves through any one face. Crossings through shared edges and
// vertices are counted once by the watertight triangle test (bvh.h).
//
// RigNet voxelises the mesh (88^3, binvox) instead; parity on the surface itself needs no grid
// and no resolution choice.
#include "inside.h"

#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace rn {
namespace {

// Unnormalised on purpose (the parity does not depend on length); irrational-looking
// components keep the rays off axis-aligned edges and faces of hand-made meshes.
const float kDirections[3][3] = {
    {0.9128709f, 0.3162278f, 0.2581989f},
    {-0.2672612f, 0.9258201f, 0.2672612f},
    {0.3015113f, -0.2156655f, 0.9287093f},
};

}  // namespace

bool point_inside(const Bvh& bvh, const float p[3]) {
  int votes = 0;
  for (int i = 0; i < 3; ++i) votes += bvh.count_crossings(p, kDirections[i]) & 1;
  return votes >= 2;
}

}  // namespace rn

int rn_inside(const float* V, int nV, const int* F, int nF, const float* P, int nP,
              uint8_t* inside_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nP < 0 || (nP > 0 && (!P || !inside_out))) return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(P, nP)) != RN_OK) return s;
    const rn::Bvh bvh(V, nV, F, nF);
    for (int i = 0; i < nP; ++i) inside_out[i] = rn::point_inside(bvh, P + 3 * size_t(i)) ? 1 : 0;
    return RN_OK;
  });
}
