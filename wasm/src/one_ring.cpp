// One-ring neighbours (rignet_core.h, rn_one_ring): the edge neighbours of each vertex, the
// first of RigNet's two GMEdgeConv neighbourhoods. Rows are fixed-width (k) so the network sees
// a dense #V x k index tensor; missing entries repeat the vertex itself, which max-pooling over
// (x_u - x_v) features treats as a zero edge.
#include <cstddef>

#include "face_check.h"
#include "guard.h"
#include "mesh_graph.h"
#include "rignet_core.h"

int rn_one_ring(const int* F, int nF, int nV, int k, int* nbr_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_faces(F, nF, nV);
    if (s != RN_OK) return s;
    if (k < 1 || k > 64 || !nbr_out) return RN_ERR_INVALID_ARGUMENT;
    const rn::MeshGraph g = rn::build_mesh_graph(nullptr, nV, F, nF);
    for (int v = 0; v < nV; ++v) {
      int* row = nbr_out + size_t(v) * k;
      int n = 0;
      for (int e = g.offset[v]; e < g.offset[v + 1] && n < k; ++e) row[n++] = g.nbr[e];
      while (n < k) row[n++] = v;
    }
    return RN_OK;
  });
}
