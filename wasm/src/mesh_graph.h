// Internal: the vertex graph of a triangle mesh (its edges, with Euclidean lengths) in CSR form,
// and a reusable Dijkstra over it. Shared by one-ring neighbours, surface geodesics, geodesic
// balls and the volumetric geodesic's propagation to hidden vertices.
//
// Dijkstra (1959) with a 4-ary heap keyed by (distance, vertex) packed into one 64-bit integer
// (the bits of a non-negative float order like the float): the order is total, so the settle
// order, and everything drawn from it, is the same in every standard library, and a comparison
// is one integer compare. Distances are float sums of float edge lengths (relative error
// ~1e-7 per edge), deterministic on every IEEE platform. A run can be bounded by a radius and
// seeded at several sources (tracking which source reached each vertex); only the vertices a
// run touched are reset before the next, so many small bounded runs cost what they visit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace rn {

struct MeshGraph {
  int num_vertices = 0;
  std::vector<int> offset;    // #V + 1: neighbours of v are nbr[offset[v] .. offset[v + 1])
  std::vector<int> nbr;       // 2 x #edges, each vertex's neighbours in increasing index order
  std::vector<float> length;  // 2 x #edges, |V[v] - V[nbr]|
};

// V: #V x 3 (may be null: all lengths 0), F: #F x 3, indices already checked.
// bridge_components: also link separate pieces the way RigNet's surface graph does
// (component_bridges.h); needs V. Geodesic distances use it, the one-ring does not.
MeshGraph build_mesh_graph(const float* V, int nV, const int* F, int nF, bool bridge_components = false);

class Dijkstra {
 public:
  explicit Dijkstra(const MeshGraph& graph);

  // Settles every vertex whose distance from the nearest seed is below radius (+inf: all
  // reachable). seed_dist: #seeds starting distances, or null for all 0 (then the seeds settle
  // first, in index order, without heap operations).
  void run(const int* seeds, const float* seed_dist, int num_seeds, float radius);
  void run_from(int source, float radius) { run(&source, nullptr, 1, radius); }

  // Vertices settled by the last run, in increasing (distance, index) order.
  const std::vector<int>& settled() const { return settled_; }
  // Distance from the last run; +inf when not settled.
  float distance(int v) const { return done_[v] ? dist_[v] : kInfinity; }
  // Index (into the seeds of the last run) of the seed that reached v; -1 when not settled.
  int source(int v) const { return done_[v] ? source_[v] : -1; }

  static const float kInfinity;

 private:
  void relax(int v, float d, float radius);
  void push(uint64_t key);
  uint64_t pop();

  // All arrays are sized once (the heap holds at most one entry per directed edge plus the
  // seeds), so the hot loops work on raw storage and never reallocate.
  const MeshGraph& g_;
  std::vector<float> dist_;
  std::vector<int> source_;
  std::vector<uint8_t> done_;
  std::vector<int> touched_;  // vertices whose dist_ was set in the last run
  int num_touched_ = 0;
  std::vector<int> settled_;
  std::vector<uint64_t> heap_;  // (float bits of the distance << 32) | vertex, a 4-ary min-heap
  size_t heap_size_ = 0;
  std::vector<std::pair<int, int>> seed_order_;  // (vertex, seed index)
};

}  // namespace rn
