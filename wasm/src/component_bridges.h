// Internal: links between separate pieces of a mesh, as RigNet's surface graph has them.
//
// RigNet's surface geodesic (Xu et al. 2020, section 4 and the reference code) runs Dijkstra on a
// graph of surface samples, each linked to its 5 nearest samples, dropping links whose normals
// disagree (cosine < -0.5). Within one piece that approximates the surface; across pieces that
// were modelled separately (clothes over a body, eyes, a hat, limbs not welded: common in the
// data set) it bridges small gaps, so those pieces are a short hop away instead of "unreachable"
// (8 + Euclidean). We keep the mesh's own edges within a piece (a better geodesic) and add
// RigNet's links only where they join two different connected components.
#pragma once
#include <cstdint>
#include <vector>

namespace rn {

// Directed pairs (a << 32 | b, both directions) linking each vertex to those of its k nearest
// vertices (Euclidean) that lie in another connected component and whose vertex normals agree
// (cosine >= -0.5). V: #V x 3, F: #F x 3, indices already checked. Appends to `half`.
void append_component_bridges(const float* V, int nV, const int* F, int nF, int k,
                              std::vector<uint64_t>& half);

}  // namespace rn
