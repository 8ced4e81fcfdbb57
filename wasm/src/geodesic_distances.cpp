// Surface geodesic distances (rignet_core.h, rn_geodesic_distances): shortest paths along mesh
// edges (Dijkstra), RigNet's surface-geodesic feature. The reference approximates geodesics on a
// graph of ~4000 Poisson-disk samples; on meshes of RigNet's resolution the edge graph is the
// same kind of approximation (edge paths overestimate the exact geodesic by a few per cent) and
// needs no sampling. Pairs in different components get 8 + Euclidean distance, as in RigNet.
#include <cmath>

#include "check.h"
#include "guard.h"
#include "mesh_graph.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_geodesic_distances(const float* V, int nV, const int* F, int nF, const int* sources,
                          int nS, float* dist_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nS < 0 || (nS > 0 && (!sources || !dist_out))) return RN_ERR_INVALID_ARGUMENT;
    for (int i = 0; i < nS; ++i)
      if (sources[i] < 0 || sources[i] >= nV) return RN_ERR_INDEX_OUT_OF_RANGE;
    const rn::MeshGraph g = rn::build_mesh_graph(V, nV, F, nF, /*bridge_components=*/true);
    rn::Dijkstra dijkstra(g);
    for (int i = 0; i < nS; ++i) {
      const int src = sources[i];
      dijkstra.run_from(src, rn::Dijkstra::kInfinity);
      const rn::Vec3 p = rn::load_vec3(V + 3 * size_t(src));
      float* row = dist_out + size_t(i) * nV;
      for (int v = 0; v < nV; ++v) {
        double d = dijkstra.distance(v);
        if (d == rn::Dijkstra::kInfinity) d = 8.0 + rn::norm(rn::load_vec3(V + 3 * size_t(v)) - p);
        row[v] = static_cast<float>(d);
      }
    }
    return RN_OK;
  });
}
