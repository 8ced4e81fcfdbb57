// Internal: CSR vertex graph and reusable Dijkstra (mesh_graph.h).
#include "mesh_graph.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "component_bridges.h"
#include "vec3.h"

namespace rn {

const float Dijkstra::kInfinity = std::numeric_limits<float>::infinity();

namespace {

constexpr int kBridgeNeighbors = 5;  // RigNet links each surface sample to its 5 nearest

// Heap key of a non-negative distance and a vertex: integer order = (distance, vertex) order.
inline uint64_t heap_key(float d, int v) {
  uint32_t bits;
  std::memcpy(&bits, &d, 4);
  return (uint64_t(bits) << 32) | uint32_t(v);
}
inline float key_distance(uint64_t key) {
  const uint32_t bits = uint32_t(key >> 32);
  float d;
  std::memcpy(&d, &bits, 4);
  return d;
}

}  // namespace

MeshGraph build_mesh_graph(const float* V, int nV, const int* F, int nF, bool bridge_components) {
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
  if (bridge_components && V) append_component_bridges(V, nV, F, nF, kBridgeNeighbors, half);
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
    g.length[e] = V ? float(norm(load_vec3(V + 3 * size_t(a)) - load_vec3(V + 3 * size_t(b)))) : 0.0f;
  }
  for (int v = 0; v < nV; ++v) g.offset[v + 1] += g.offset[v];
  return g;
}

Dijkstra::Dijkstra(const MeshGraph& graph)
    : g_(graph),
      dist_(graph.num_vertices, kInfinity),
      source_(graph.num_vertices, -1),
      done_(graph.num_vertices, 0),
      touched_(graph.num_vertices),
      heap_(graph.nbr.size() + 1) {
  settled_.reserve(graph.num_vertices);
}

// 4-ary min-heap on raw storage: half the depth of a binary heap, so half the unpredictable
// branches per pop; the smallest of four children is found with conditional moves.
inline void Dijkstra::push(uint64_t key) {
  uint64_t* h = heap_.data();
  size_t i = heap_size_++;
  while (i > 0) {
    const size_t parent = (i - 1) >> 2;
    if (h[parent] <= key) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = key;
}

inline uint64_t Dijkstra::pop() {
  uint64_t* h = heap_.data();
  const uint64_t top = h[0];
  const uint64_t last = h[--heap_size_];
  const size_t n = heap_size_;
  size_t i = 0;
  for (;;) {
    const size_t first = 4 * i + 1;
    if (first >= n) break;
    size_t c = first;
    uint64_t best = h[first];
    const size_t end = first + 4 < n ? first + 4 : n;
    for (size_t k = first + 1; k < end; ++k) {
      const bool smaller = h[k] < best;
      best = smaller ? h[k] : best;
      c = smaller ? k : c;
    }
    if (last <= best) break;
    h[i] = best;
    i = c;
  }
  if (n > 0) h[i] = last;
  return top;
}

inline void Dijkstra::relax(int v, float d, float radius) {
  const int* nbr = g_.nbr.data();
  const float* len = g_.length.data();
  float* dist = dist_.data();
  int* source = source_.data();
  int* touched = touched_.data();
  const int src = source[v];
  for (int e = g_.offset[v], end = g_.offset[v + 1]; e < end; ++e) {
    const int u = nbr[e];
    const float nd = d + len[e];
    // No done check needed: a settled u has dist[u] <= d <= nd.
    if (!(nd < dist[u]) || !(nd < radius)) continue;
    if (dist[u] == kInfinity) touched[num_touched_++] = u;
    dist[u] = nd;
    source[u] = src;
    push(heap_key(nd, u));
  }
}

void Dijkstra::run(const int* seeds, const float* seed_dist, int num_seeds, float radius) {
  for (int i = 0; i < num_touched_; ++i) {
    const int v = touched_[i];
    dist_[v] = kInfinity;
    source_[v] = -1;
    done_[v] = 0;
  }
  num_touched_ = 0;
  settled_.clear();
  heap_size_ = 0;
  // Each directed edge pushes at most once (when its tail settles), each seed at most once.
  if (heap_.size() < g_.nbr.size() + size_t(num_seeds)) heap_.resize(g_.nbr.size() + num_seeds);
  if (!seed_dist) {
    // All seeds at distance 0: settle them at once, in index order (the heap would pop them in
    // that order anyway), then relax their edges. Many seeds (the volumetric geodesic seeds at
    // every visible vertex) then cost no heap operations.
    if (!(0.0f < radius)) return;
    seed_order_.resize(num_seeds);
    for (int s = 0; s < num_seeds; ++s) seed_order_[s] = {seeds[s], s};
    std::sort(seed_order_.begin(), seed_order_.end());
    for (const auto& [v, s] : seed_order_) {
      if (done_[v]) continue;  // a repeated seed: its first occurrence reached it
      touched_[num_touched_++] = v;
      dist_[v] = 0;
      source_[v] = s;
      done_[v] = 1;
      settled_.push_back(v);
    }
    for (const auto& [v, s] : seed_order_)
      if (source_[v] == s) relax(v, 0.0f, radius);
  } else {
    for (int s = 0; s < num_seeds; ++s) {
      const int v = seeds[s];
      const float d = seed_dist[s];
      if (!(d >= 0) || !(d < radius) || !(d < dist_[v])) continue;
      if (dist_[v] == kInfinity) touched_[num_touched_++] = v;
      dist_[v] = d;
      source_[v] = s;
      push(heap_key(d, v));
    }
  }
  while (heap_size_ > 0) {
    const uint64_t key = pop();
    const int v = int(key & 0xffffffffu);
    const float d = key_distance(key);
    if (done_[v] || d > dist_[v]) continue;  // stale entry
    done_[v] = 1;
    settled_.push_back(v);
    relax(v, d, radius);
  }
}

}  // namespace rn
