// Local shape diameter at each joint (rignet_core.h, rn_local_shape_diameter): the
// mean distance from the joint to the first surface hit of each ray of its fan (ray_fan.h),
// rays that hit nothing left out. For a joint on the axis of a tube of radius r it is r; the
// skeleton metrics count a predicted joint as matched when it is closer than this.
// NaN marks a joint none of whose rays hit (outside the mesh): the metric code substitutes the
// median of the other joints.
#include <cmath>
#include <limits>
#include <vector>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "ray_fan.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_local_shape_diameter(const float* V, int nV, const int* F, int nF, const float* J,
                            const int* parents, int nJ, int n_rays, float* diam_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (n_rays < 1 || n_rays > 4096 || !diam_out) return RN_ERR_INVALID_ARGUMENT;
    const rn::Bvh bvh(V, nV, F, nF);
    const rn::RayFan fan(J, parents, nJ);
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<rn::Vec3> dirs;
    for (int j = 0; j < nJ; ++j) {
      fan.directions(j, n_rays, &dirs);
      double sum = 0;
      int hits = 0;
      for (const rn::Vec3& d : dirs) {
        float dir[3];
        rn::store_vec3(d, dir);
        const rn::RayHit hit = bvh.closest_hit(J + 3 * j, dir, inf);
        if (hit.face < 0) continue;
        sum += hit.t;
        ++hits;
      }
      diam_out[j] = hits > 0 ? float(sum / hits) : std::numeric_limits<float>::quiet_NaN();
    }
    return RN_OK;
  });
}
