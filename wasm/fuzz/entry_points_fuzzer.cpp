// libFuzzer target over every public entry point: a fuzzed mesh (repaired first when possible, as
// the pipeline does, and also raw) with fuzzed joints and parameters. Nothing may crash, hang or
// read out of bounds; statuses are fine.
#include <cmath>
#include <vector>
#include "fuzz_mesh.h"
#include "rignet_core.h"

static void exercise(const float* V, int nV, const int* F, int nF, const FuzzMesh& m) {
  std::vector<int> nbr(static_cast<size_t>(nV) * 11), comp(nV);
  int count = 0;
  rn_connected_components(F, nF, nV, comp.data(), &count);
  rn_one_ring(F, nF, nV, 10, nbr.data());
  rn_geodesic_neighbors(V, nV, F, nF, 0.06f + std::fabs(std::fmod(m.param, 1.0f)), 11, m.choice, nbr.data());
  float t[4], sym[3];
  rn_normalization(V, nV, t);
  rn_mirror_symmetry_errors(V, nV, F, nF, sym);
  // Joints: a few vertices as a chain (parents from the fuzz choice bits).
  int nJ = 1 + static_cast<int>(m.choice % 6);
  std::vector<float> J(3 * nJ);
  std::vector<int> parents(nJ);
  for (int j = 0; j < nJ; ++j) {
    for (int c = 0; c < 3; ++c) J[3 * j + c] = V[3 * (j % nV) + c] * 0.5f;
    parents[j] = j == 0 ? -1 : static_cast<int>((m.choice >> (3 + j)) % j);
  }
  std::vector<float> D(static_cast<size_t>(nV) * nJ), diam(nJ);
  std::vector<uint8_t> mask(nV), inside(nJ);  // inside: one per query point (the joints)
  rn_volumetric_geodesic(V, nV, F, nF, J.data(), parents.data(), nJ, D.data());
  rn_attention_mask(V, nV, F, nF, J.data(), parents.data(), nJ, 14, 0.02f, mask.data());
  rn_local_shape_diameter(V, nV, F, nF, J.data(), parents.data(), nJ, 14, diam.data());
  {
    std::vector<float> offset(nJ), radius(nJ);
    rn_medial_offset(V, nV, F, nF, J.data(), parents.data(), nJ, 2 + 2 * static_cast<int>(m.choice % 8), offset.data(), radius.data());
  }
  rn_inside(V, nV, F, nF, J.data(), nJ, inside.data());
  std::vector<float> normals(3 * size_t(nV)), thickness(nV);
  rn_vertex_thickness(V, nV, F, nF, 1.0f, normals.data(), thickness.data());
  std::vector<float> frac(nJ);
  std::vector<float> J2(J.rbegin(), J.rend());  // a second point set of the same size
  rn_segment_outside_fraction(V, nV, F, nF, J.data(), J2.data(), nJ, 5, frac.data());
  {
    std::vector<float> tails(3 * size_t(nJ));
    rn_leaf_tails(V, nV, F, nF, J.data(), parents.data(), nJ, std::fabs(std::sin(m.param)), 1.0f, tails.data());
  }
  if (count > 0) {
    std::vector<uint8_t> bones_in(size_t(count) * nJ), joints_in(bones_in.size());
    rn_bones_in_pieces(V, nV, F, nF, comp.data(), count, J.data(), parents.data(), nJ, 2 + static_cast<int>(m.choice % 16), bones_in.data(), joints_in.data());
  }
  // One result per query point (nJ of them), which may outnumber the vertices.
  std::vector<int> face(nJ);
  std::vector<float> bary(3 * nJ), dist(nJ), tt(nJ);
  rn_closest_points(V, nV, F, nF, J.data(), nJ, face.data(), bary.data(), dist.data());
  rn_ray_cast(V, nV, F, nF, J.data(), J2.data(), nJ, tt.data(), face.data());
  std::vector<float> Vs(3 * nV);
  std::vector<int> Fs(3 * nF);
  int nVs = 0, nFs = 0;
  rn_simplify(V, nV, F, nF, 1 + static_cast<int>(m.choice % nV), Vs.data(), Fs.data(), &nVs, &nFs);
  std::vector<float> w(nV, 1.0f), modes(6 * nV), dens(2 * nV);
  int nModes = 0;
  rn_mean_shift(V, w.data(), nV, std::fabs(m.param), 0.3f, 40, 1e-5f, static_cast<int>(m.choice & 1), modes.data(), dens.data(), &nModes);
  {
    const float thresholds[3] = {0.0f, 1e-5f, std::fabs(std::sin(m.param))};
    std::vector<float> tmodes(3 * 6 * size_t(nV)), tdens(3 * 2 * size_t(nV));
    int counts[3];
    rn_mean_shift_thresholds(V, w.data(), nV, std::fabs(m.param), 0.3f, 40, thresholds, 3,
                             static_cast<int>(m.choice & 1), tmodes.data(), tdens.data(), counts);
  }
  std::vector<float> cost(static_cast<size_t>(nJ) * nJ, 1.0f);
  std::vector<int> par(nJ);
  rn_minimum_spanning_tree(cost.data(), nJ, 0, J.data(), static_cast<int>(m.choice & 2), par.data());
  std::vector<int> bones(static_cast<size_t>(nV) * 5);
  std::vector<float> feats(static_cast<size_t>(nV) * 43);
  rn_skin_features(V, nV, J.data(), parents.data(), nJ, D.data(), 5, bones.data(), feats.data());
  std::vector<float> W(static_cast<size_t>(nV) * nJ, 1.0f / nJ), Wout(W.size());
  rn_skin_postprocess(F, nF, nV, W.data(), nJ, 0.35f, 1, Wout.data());
  rn_bone_heat(V, nV, F, nF, J.data(), parents.data(), nJ, Wout.data());
  std::vector<int> ti(static_cast<size_t>(nV) * 4);
  std::vector<float> tw(static_cast<size_t>(nV) * 4);
  rn_top_influences(W.data(), nV, nJ, 4, ti.data(), tw.data());
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzMesh m = read_fuzz_mesh(data, size);
  exercise(m.V.data(), m.nV, m.F.data(), m.nF, m);  // raw: statuses expected
  std::vector<float> V(m.V.size());
  std::vector<int> F(m.F.size()), map(m.nV), report(RN_REPORT_SIZE);
  if (rn_repair_mesh(m.V.data(), m.nV, m.F.data(), m.nF, 1e-6f, V.data(), F.data(), map.data(), report.data()) == RN_OK)
    exercise(V.data(), report[RN_REPORT_VERTICES], F.data(), report[RN_REPORT_FACES], m);
  return 0;
}
