// Attention supervision (rignet_core.h, rn_attention_mask), RigNet section 4: the vertices near
// where rays cast from each joint, perpendicular to its bone, first meet the surface are the
// ones the attention network should weight (they sit in the joint's cross-section). RigNet: 14
// rays per joint, vertices within 0.02 of a hit (normalised units).
//
// Hits go through one BVH; the vertices within `radius` of each hit are found with a spatial
// hash of cell `radius` (spatial_hash.h), so the cost is #J x n_rays x (vertices near a hit).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "ray_fan.h"
#include "rignet_core.h"
#include "spatial_hash.h"
#include "vec3.h"

int rn_attention_mask(const float* V, int nV, const int* F, int nF, const float* J,
                      const int* parents, int nJ, int n_rays, float radius, uint8_t* mask_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (!std::isfinite(radius)) return RN_ERR_NON_FINITE;
    if (radius < 0 || n_rays < 1 || n_rays > 4096 || !mask_out) return RN_ERR_INVALID_ARGUMENT;

    const rn::Bvh bvh(V, nV, F, nF);
    const rn::RayFan fan(J, parents, nJ);
    // Cell side: the radius, but never so small that cell coordinates lose meaning.
    float box[6];
    if ((s = rn_bounding_box(V, nV, box)) != RN_OK) return s;
    double extent = 0;
    for (int i = 0; i < 3; ++i) extent = std::max(extent, double(box[3 + i]) - box[i]);
    const double cell = std::max(double(radius), 1e-9 * std::max(extent, 1e-30));
    rn::SpatialHash grid(cell, nV);
    for (int v = 0; v < nV; ++v) grid.insert(v, rn::load_vec3(V + 3 * size_t(v)));

    for (int v = 0; v < nV; ++v) mask_out[v] = 0;
    const double r2 = double(radius) * radius;
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<rn::Vec3> dirs;
    for (int j = 0; j < nJ; ++j) {
      fan.directions(j, n_rays, &dirs);
      const rn::Vec3 o = rn::load_vec3(J + 3 * j);
      for (const rn::Vec3& d : dirs) {
        float dir[3];
        rn::store_vec3(d, dir);
        const rn::RayHit hit = bvh.closest_hit(J + 3 * j, dir, inf);
        if (hit.face < 0) continue;
        const rn::Vec3 h = o + d * double(hit.t);
        grid.for_each_near(h, [&](int v) {
          if (rn::squared_norm(rn::load_vec3(V + 3 * size_t(v)) - h) <= r2) mask_out[v] = 1;
          return true;
        });
      }
    }
    return RN_OK;
  });
}
