// Which bones and joints lie inside each separate piece of a mesh (rignet_core.h,
// rn_bones_in_pieces): what decides whether a piece (a mech plate, a sword, an eye) can move with
// one bone or must bend. Each piece gets its own inside test (the parity vote of inside.h on the
// piece's faces alone), so a plate strapped onto a limb is not "inside" the limb it touches.
#include <algorithm>
#include <cmath>
#include <vector>

#include "check.h"
#include "guard.h"
#include "inside.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {

// One piece as its own mesh: its vertices copied, its faces renumbered, and its bounding box
// (samples outside it are outside the piece: no ray from there crosses the piece an odd number
// of times in every direction).
struct Piece {
  std::vector<float> V;
  std::vector<int> F;
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool contains_box(const float p[3]) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
    return true;
  }
};

std::vector<Piece> split_pieces(const float* V, int nV, const int* F, int nF, const int* component, int nC) {
  std::vector<Piece> pieces(nC);
  std::vector<int> local(nV, -1);
  for (int f = 0; f < nF; ++f) {
    Piece& p = pieces[component[F[3 * size_t(f)]]];
    for (int k = 0; k < 3; ++k) {
      const int v = F[3 * size_t(f) + k];
      if (local[v] < 0) {
        local[v] = static_cast<int>(p.V.size() / 3);
        p.V.insert(p.V.end(), V + 3 * size_t(v), V + 3 * size_t(v) + 3);
      }
      p.F.push_back(local[v]);
    }
  }
  for (Piece& p : pieces) {
    if (p.V.empty()) continue;
    for (int a = 0; a < 3; ++a) p.lo[a] = p.hi[a] = p.V[a];
    for (size_t i = 0; i < p.V.size(); ++i) {
      const int a = static_cast<int>(i % 3);
      p.lo[a] = std::min(p.lo[a], p.V[i]);
      p.hi[a] = std::max(p.hi[a], p.V[i]);
    }
  }
  return pieces;
}

}  // namespace

int rn_bones_in_pieces(const float* V, int nV, const int* F, int nF, const int* component, int nC,
                       const float* J, const int* parents, int nJ, int samples, uint8_t* bone_out,
                       uint8_t* joint_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (!component || !bone_out || !joint_out || nC <= 0 || nC > nV) return RN_ERR_INVALID_ARGUMENT;
    if (samples < 2 || samples > 4096) return RN_ERR_INVALID_ARGUMENT;
    for (int v = 0; v < nV; ++v)
      if (component[v] < 0 || component[v] >= nC) return RN_ERR_INDEX_OUT_OF_RANGE;
    // A face's corners must share a piece: components of this mesh's own faces.
    for (int f = 0; f < nF; ++f) {
      const int c = component[F[3 * size_t(f)]];
      if (component[F[3 * size_t(f) + 1]] != c || component[F[3 * size_t(f) + 2]] != c) return RN_ERR_INVALID_ARGUMENT;
    }
    std::fill(bone_out, bone_out + size_t(nC) * nJ, uint8_t(0));
    std::fill(joint_out, joint_out + size_t(nC) * nJ, uint8_t(0));
    const std::vector<Piece> pieces = split_pieces(V, nV, F, nF, component, nC);
    const float reach = std::max(rn::largest_coordinate(V, size_t(nV)), rn::largest_coordinate(J, size_t(nJ)));
    for (int c = 0; c < nC; ++c) {
      const Piece& piece = pieces[c];
      if (piece.F.empty()) continue;
      rn::InsideTest inside(piece.V.data(), static_cast<int>(piece.V.size() / 3), piece.F.data(),
                            static_cast<int>(piece.F.size() / 3), reach);
      for (int j = 0; j < nJ; ++j) {
        joint_out[size_t(c) * nJ + j] = piece.contains_box(J + 3 * size_t(j)) && inside(J + 3 * size_t(j));
        if (parents[j] < 0) continue;
        const rn::Vec3 a = rn::load_vec3(J + 3 * size_t(parents[j])), b = rn::load_vec3(J + 3 * size_t(j));
        for (int k = 0; k < samples; ++k) {
          float p[3];
          rn::store_vec3(a + (b - a) * (double(k) / (samples - 1)), p);
          if (piece.contains_box(p) && inside(p)) {
            bone_out[size_t(c) * nJ + j] = 1;
            break;
          }
        }
      }
    }
    return RN_OK;
  });
}
