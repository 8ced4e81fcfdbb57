// Geodesic-ball neighbours (rignet_core.h, rn_geodesic_neighbors): RigNet's second GMEdgeConv
// neighbourhood, the vertices within geodesic radius 0.06 of each vertex (normalised units),
// at most k - 1 of them drawn at random, plus the vertex itself.
//
// One Dijkstra per vertex bounded by the radius, so the cost is #V x (ball size), not #V^2
// (the reference builds the all-pairs matrix). Candidates come in (distance, index) order and
// the draw is a partial Fisher-Yates shuffle with our PRNG: identical in native and wasm builds.
#include <cmath>
#include <vector>

#include "check.h"
#include "guard.h"
#include "mesh_graph.h"
#include "random.h"
#include "rignet_core.h"

int rn_geodesic_neighbors(const float* V, int nV, const int* F, int nF, float radius, int k,
                          uint32_t seed, int* nbr_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (!std::isfinite(radius)) return RN_ERR_NON_FINITE;
    if (radius < 0 || k < 1 || k > 64 || !nbr_out) return RN_ERR_INVALID_ARGUMENT;
    const rn::MeshGraph g = rn::build_mesh_graph(V, nV, F, nF, /*bridge_components=*/true);
    rn::Dijkstra dijkstra(g);
    rn::Random random(seed);
    std::vector<int> candidates;
    for (int v = 0; v < nV; ++v) {
      int* row = nbr_out + size_t(v) * k;
      row[0] = v;
      int n = 1;
      if (k > 1 && radius > 0) {
        dijkstra.run_from(v, radius);
        const std::vector<int>& ball = dijkstra.settled();  // ball[0] == v
        candidates.assign(ball.begin() + 1, ball.end());
        const int m = int(candidates.size());
        const int take = m < k - 1 ? m : k - 1;
        if (m > take) {
          for (int i = 0; i < take; ++i) {  // partial Fisher-Yates: a uniform subset, in draw order
            int j = i + int(random.below(uint32_t(m - i)));
            std::swap(candidates[i], candidates[j]);
          }
        }
        for (int i = 0; i < take; ++i) row[n++] = candidates[i];
      }
      while (n < k) row[n++] = v;
    }
    return RN_OK;
  });
}
