// Skeleton connectivity as in RigNet (Xu et al. 2020, sec. 4): Prim's minimum spanning tree from
// the predicted root over the complete graph of joints, costs -log p_ij from BoneNet. O(#J^2) on a
// dense matrix: the graph is complete, so a heap would only add work.
//
// Symmetric variant (the reference's primMST_symmetry, here by position rather than by the order
// the joints were written in): joint a's mirror twin is the nearest other joint within 0.02 of
// (-x, y, z) (lowest index on ties), neither of the two on the plane |x| <= 0.02. When Prim adds
// bone i -> j and i, j have twins i', j' with i' already in the tree and j' not, bone i' -> j' is
// added at once as well (unless its cost is +inf), so a left limb implies its right twin.
// Before Prim the costs are made mirror-symmetric: cost(i, j) becomes the mean of cost(i, j) and
// cost(i', j') (a joint without a twin stands for itself; +inf stays +inf). BoneNet is not
// mirror-equivariant, and with its raw costs a joint could join the tree from the wrong side
// before its twin's bone was added, leaving a left knee hung from the thigh and the right one
// from the shin (seen on the built-in sample).
//
// Ties: the next joint is the outside joint of least cost to the tree, the lowest index among
// equals; its parent is the tree joint that first reached that cost (keys drop only on strictly
// smaller costs, and tree joints are scanned in the order they joined).
#include <cmath>
#include <limits>
#include <vector>
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

constexpr float kPlaneTolerance = 0.02f;  // RigNet: |x| <= 0.02 is on the symmetry plane
constexpr float kTwinTolerance = 0.02f;   // RigNet: a twin lies within 0.02 of the mirror image

// twin[a]: a's mirror twin, or -1 (see the file comment).
std::vector<int> mirror_twins(const float* J, int nJ) {
  std::vector<int> twin(nJ, -1);
  for (int a = 0; a < nJ; ++a) {
    if (std::fabs(J[3 * a]) <= kPlaneTolerance) continue;
    double best = static_cast<double>(kTwinTolerance) * kTwinTolerance;
    for (int b = 0; b < nJ; ++b) {
      if (b == a || std::fabs(J[3 * b]) <= kPlaneTolerance) continue;
      double dx = static_cast<double>(J[3 * b]) + J[3 * a];
      double dy = static_cast<double>(J[3 * b + 1]) - J[3 * a + 1];
      double dz = static_cast<double>(J[3 * b + 2]) - J[3 * a + 2];
      double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= best && (twin[a] == -1 || d2 < best)) {
        best = d2;
        twin[a] = b;
      }
    }
  }
  return twin;
}

struct Prim {
  const float* cost;
  int nJ;
  std::vector<char> in_tree;
  std::vector<float> key;  // least cost from the tree to each outside joint
  std::vector<int> from;   // the tree joint giving that cost
  int* parents;

  Prim(const float* cost_, int nJ_, int* parents_)
      : cost(cost_), nJ(nJ_), in_tree(nJ_, 0),
        key(nJ_, std::numeric_limits<float>::infinity()), from(nJ_, -1), parents(parents_) {}

  float edge(int i, int j) const { return cost[static_cast<long>(i) * nJ + j]; }

  void add(int j, int parent) {
    in_tree[j] = 1;
    parents[j] = parent;
    for (int o = 0; o < nJ; ++o)
      if (!in_tree[o] && edge(j, o) < key[o]) {
        key[o] = edge(j, o);
        from[o] = j;
      }
  }

  // The outside joint nearest the tree, or -1 when none is reachable by a finite cost.
  int next() const {
    int best = -1;
    for (int o = 0; o < nJ; ++o)
      if (!in_tree[o] && key[o] < std::numeric_limits<float>::infinity() &&
          (best == -1 || key[o] < key[best]))
        best = o;
    return best;
  }
};

}  // namespace

extern "C" int rn_minimum_spanning_tree(const float* cost, int nJ, int root, const float* J,
                                        int symmetric, int* parents_out) {
  return rn::guarded([&]() -> int {
    if (nJ <= 0 || !cost || !parents_out) return RN_ERR_INVALID_ARGUMENT;
    if (nJ > RN_MAX_JOINTS) return RN_ERR_TOO_LARGE;
    if (root < 0 || root >= nJ) return RN_ERR_INVALID_ARGUMENT;
    const long n = static_cast<long>(nJ) * nJ;
    for (long i = 0; i < n; ++i)  // +inf forbids an edge; NaN and -inf mean nothing
      if (std::isnan(cost[i]) || cost[i] == -std::numeric_limits<float>::infinity())
        return RN_ERR_NON_FINITE;
    std::vector<int> twin;
    if (symmetric) {
      if (!J) return RN_ERR_INVALID_ARGUMENT;
      int s = rn::check_points(J, nJ);
      if (s != RN_OK) return s;
      twin = mirror_twins(J, nJ);
    }

    std::vector<float> mirrored;
    if (symmetric) {
      mirrored.resize(size_t(n));
      auto self_or_twin = [&](int a) { return twin[a] >= 0 ? twin[a] : a; };
      for (int i = 0; i < nJ; ++i)
        for (int j = 0; j < nJ; ++j) {
          const float a = cost[long(i) * nJ + j], b = cost[long(self_or_twin(i)) * nJ + self_or_twin(j)];
          mirrored[size_t(i) * nJ + j] = 0.5f * a + 0.5f * b;  // +inf if either is
        }
    }
    Prim prim(symmetric ? mirrored.data() : cost, nJ, parents_out);
    prim.add(root, -1);
    for (int added = 1; added < nJ;) {
      const int j = prim.next();
      if (j < 0) return RN_ERR_INVALID_ARGUMENT;  // +inf costs cut a joint off from the root
      const int i = prim.from[j];
      prim.add(j, i);
      ++added;
      if (!symmetric) continue;
      const int ti = twin[i], tj = twin[j];
      if (ti >= 0 && tj >= 0 && prim.in_tree[ti] && !prim.in_tree[tj] &&
          prim.edge(ti, tj) < std::numeric_limits<float>::infinity()) {
        prim.add(tj, ti);
        ++added;
      }
    }
    return RN_OK;
  });
}
