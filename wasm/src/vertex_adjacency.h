// One-ring vertex adjacency of a triangle mesh in compressed rows (CSR), for the steps that only
// need "who is next to whom" (skin post-processing). Internal; src/mesh_graph.h is the richer one.
#pragma once
#include <algorithm>
#include <vector>

namespace rn {

struct VertexAdjacency {
  std::vector<int> start;      // #V + 1: neighbours of v are nbr[start[v] .. start[v+1])
  std::vector<int> neighbors;  // sorted, unique, never v itself
  int count(int v) const { return start[v + 1] - start[v]; }
  const int* of(int v) const { return neighbors.data() + start[v]; }
};

// F: #F x 3, indices already checked to lie in [0, nV). Degenerate faces add only their distinct
// edges.
inline VertexAdjacency vertex_adjacency(const int* F, int nF, int nV) {
  // Directed edge list (both directions), then counting sort by source and per-row dedupe.
  std::vector<int> degree(static_cast<size_t>(nV) + 1, 0);
  for (long f = 0; f < nF; ++f)
    for (int c = 0; c < 3; ++c) {
      int a = F[3 * f + c], b = F[3 * f + (c + 1) % 3];
      if (a == b) continue;
      ++degree[a];
      ++degree[b];
    }
  VertexAdjacency adj;
  adj.start.assign(static_cast<size_t>(nV) + 1, 0);
  for (int v = 0; v < nV; ++v) adj.start[v + 1] = adj.start[v] + degree[v];
  std::vector<int> raw(static_cast<size_t>(adj.start[nV]));
  std::vector<int> fill(adj.start.begin(), adj.start.end() - 1);
  for (long f = 0; f < nF; ++f)
    for (int c = 0; c < 3; ++c) {
      int a = F[3 * f + c], b = F[3 * f + (c + 1) % 3];
      if (a == b) continue;
      raw[fill[a]++] = b;
      raw[fill[b]++] = a;
    }
  adj.neighbors.reserve(raw.size() / 2 + 1);
  std::vector<int> compact_start(static_cast<size_t>(nV) + 1, 0);
  for (int v = 0; v < nV; ++v) {
    auto first = raw.begin() + adj.start[v], last = raw.begin() + adj.start[v + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    adj.neighbors.insert(adj.neighbors.end(), first, last);
    compact_start[v + 1] = static_cast<int>(adj.neighbors.size());
  }
  adj.start.swap(compact_start);
  return adj;
}

}  // namespace rn
