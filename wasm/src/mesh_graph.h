// Internal: the vertex graph of a triangle mesh (its edges, with Euclidean lengths) in CSR form,
// and a reusable Dijkstra over it. Shared by one-ring neighbours, surface geodesics, geodesic
// balls and the volumetric geodesic's propagation to hidden vertices.
//
// Dijkstra (1959) with a binary heap of (distance, vertex): the pair order is total, so the
// settle order, and everything drawn from it, is the same in every standard library. A run can
// be bounded by a radius and seeded at several sources (tracking which source reached each
// vertex); only the vertices a run touched are reset before the next, so many small bounded
// runs cost what they visit, not #V each.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

namespace rn {

struct MeshGraph {
  int num_vertices = 0;
  std::vector<int> offset;    // #V + 1: neighbours of v are nbr[offset[v] .. offset[v + 1])
  std::vector<int> nbr;       // 2 x #edges, each vertex's neighbours in increasing index order
  std::vector<double> length; // 2 x #edges, |V[v] - V[nbr]|
};

// V: #V x 3 (may be null: all lengths 0), F: #F x 3, indices already checked.
MeshGraph build_mesh_graph(const float* V, int nV, const int* F, int nF);

class Dijkstra {
 public:
  explicit Dijkstra(const MeshGraph& graph);

  // Settles every vertex whose distance from the nearest seed is below radius (+inf: all
  // reachable). seed_dist: #seeds starting distances, or null for all 0.
  void run(const int* seeds, const double* seed_dist, int num_seeds, double radius);
  void run_from(int source, double radius) { run(&source, nullptr, 1, radius); }

  // Vertices settled by the last run, in increasing (distance, index) order.
  const std::vector<int>& settled() const { return settled_; }
  // Distance from the last run; +inf when not settled.
  double distance(int v) const { return done_[v] ? dist_[v] : kInfinity; }
  // Index (into the seeds of the last run) of the seed that reached v; -1 when not settled.
  int source(int v) const { return done_[v] ? source_[v] : -1; }

  static const double kInfinity;

 private:
  const MeshGraph& g_;
  std::vector<double> dist_;
  std::vector<int> source_;
  std::vector<uint8_t> done_;
  std::vector<int> touched_;  // vertices whose dist_ was set in the last run
  std::vector<int> settled_;
  std::vector<std::pair<double, int>> heap_;
};

}  // namespace rn
