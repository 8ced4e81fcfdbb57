// Internal: CSR vertex graph and reusable Dijkstra (mesh_graph.h).
#include "mesh_graph.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "vec3.h"

namespace rn {

const double Dijkstra::kInfinity = std::numeric_limits<double>::infinity();

MeshGraph build_mesh_graph(const float* V, int nV, const int* F, int nF) {
  // Directed half-edges (a, b) both ways, sorted and deduplicated: CSR rows in index order.
  std::vector<uint64_t> half;
  half.reserve(6 * size_t(nF));
  for (int f = 0; f < nF; ++f)
    for (int i = 0; i < 3; ++i) {
      uint32_t a = uint32_t(F[3 * f + i]), b = uint32_t(F[3 * f + (i + 1) % 3]);
      if (a == b) continue;
      half.push_back((uint64_t(a) << 32) | b);
      half.push_back((uint64_t(b) << 32) | a);
    }
  std::sort(half.begin(), half.end());
  half.erase(std::unique(half.begin(), half.end()), half.end());

  MeshGraph g;
  g.num_vertices = nV;
  g.offset.assign(size_t(nV) + 1, 0);
  g.nbr.resize(half.size());
  g.length.resize(half.size());
  for (size_t e = 0; e < half.size(); ++e) {
    int a = int(half[e] >> 32), b = int(half[e] & 0xffffffffu);
    ++g.offset[a + 1];
    g.nbr[e] = b;
    g.length[e] = V ? norm(load_vec3(V + 3 * size_t(a)) - load_vec3(V + 3 * size_t(b))) : 0.0;
  }
  for (int v = 0; v < nV; ++v) g.offset[v + 1] += g.offset[v];
  return g;
}

Dijkstra::Dijkstra(const MeshGraph& graph)
    : g_(graph),
      dist_(graph.num_vertices, kInfinity),
      source_(graph.num_vertices, -1),
      done_(graph.num_vertices, 0) {}

void Dijkstra::run(const int* seeds, const double* seed_dist, int num_seeds, double radius) {
  for (int v : touched_) {
    dist_[v] = kInfinity;
    source_[v] = -1;
    done_[v] = 0;
  }
  touched_.clear();
  settled_.clear();
  heap_.clear();
  const auto later = std::greater<std::pair<double, int>>();  // min-heap on (distance, vertex)
  for (int s = 0; s < num_seeds; ++s) {
    const int v = seeds[s];
    const double d = seed_dist ? seed_dist[s] : 0.0;
    if (!(d < radius) || !(d < dist_[v])) continue;
    if (dist_[v] == kInfinity) touched_.push_back(v);
    dist_[v] = d;
    source_[v] = s;
    heap_.emplace_back(d, v);
    std::push_heap(heap_.begin(), heap_.end(), later);
  }
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [d, v] = heap_.back();
    heap_.pop_back();
    if (done_[v] || d > dist_[v]) continue;  // stale entry
    done_[v] = 1;
    settled_.push_back(v);
    for (int e = g_.offset[v]; e < g_.offset[v + 1]; ++e) {
      const int u = g_.nbr[e];
      const double nd = d + g_.length[e];
      if (done_[u] || !(nd < dist_[u]) || !(nd < radius)) continue;
      if (dist_[u] == kInfinity) touched_.push_back(u);
      dist_[u] = nd;
      source_[u] = source_[v];
      heap_.emplace_back(nd, u);
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
}

}  // namespace rn
