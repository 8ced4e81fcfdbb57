// Prints one line per public function of rignet_core.h, "rn_name <64-bit FNV-1a digest> RN_OK",
// of its statuses and outputs on fixed cases, so that two builds can be compared bit for bit: the test
// WasmDigestMatchesNative (CMakeLists.txt, tools/compare_digest.cmake) runs this binary and the
// same source built with em++ (the flags of scripts/build-wasm) under Node, and fails on any line
// that differs or any function of the header without a line. A first line "inputs" digests the
// fixtures themselves (they use sin and cos, whose last bit could differ between libms).
//   build/native/rignet_core_digest
//   node build/native/digest-wasm/rignet_core_digest.js
// Measured: g++ 12 -O3, clang 14 -O3 and em++ 3.1.6 -O3 with and without -msimd128 print the
// same lines.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "../tests/fixtures.h"
#include "rignet_core.h"

namespace {

uint64_t digest = 1469598103934665603ull;
int worst = RN_OK;  // the first status other than RN_OK since the last line

void mix_bytes(const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    digest ^= p[i];
    digest *= 1099511628211ull;
  }
}
template <class T>
void mix(const std::vector<T>& v) {
  mix_bytes(v.data(), v.size() * sizeof(T));
}
void mix(int status) {
  mix_bytes(&status, sizeof status);
  if (worst == RN_OK) worst = status;
}

// Prints the digest of everything mixed since the previous line and the first status that was
// not RN_OK (every case here should succeed), then starts afresh.
void print(const char* what) {
  std::printf("%s %016llx %s\n", what, (unsigned long long)digest, rn_status_name(worst));
  digest = 1469598103934665603ull;
  worst = RN_OK;
}

// Deterministic numbers in [0, 1) from integer arithmetic only (no libm).
struct Random {
  uint64_t s;
  float next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return float(s >> 40) * (1.0f / 16777216.0f);
  }
};

}  // namespace

int main() {
  // Scene: a U of voxels and an overlapping cylinder (occlusion, several components, edge-on
  // rays), a 4-joint skeleton; a UV sphere, bent and off-centre, for simplification and symmetry.
  fx::Mesh u = fx::u_shape(3);
  const fx::Mesh c = fx::cylinder(0.3, 0, 1, 37, 9);
  const int offset = u.nV();
  for (float x : c.V) u.V.push_back(x + 0.1f);
  for (int i : c.F) u.F.push_back(i + offset);
  const int nV = u.nV(), nF = u.nF();
  const float* V = u.V.data();
  const int* F = u.F.data();
  const int nJ = 4;
  const std::vector<float> J = {0.47f, 0.37f, 0.53f, 0.43f, 2.61f, 0.47f,
                                2.55f, 0.45f, 0.51f, 0.1f,  0.5f,  0.1f};
  const std::vector<int> parents = {-1, 0, 0, 0};
  fx::Mesh s = fx::uv_sphere(40, 64, 0.5, 0.37, 0.61, 0.13);
  for (int v = 0; v < s.nV(); ++v) s.V[3 * v] += 0.3f * s.V[3 * v + 1] * s.V[3 * v + 1];
  const int nP = 3000;
  std::vector<float> P, dirs(3 * nP);
  for (int i = 0; i < nP; ++i) P.insert(P.end(), {0.001f * i, 0.0013f * (i % 2000), 0.0007f * (i % 1300)});
  for (int i = 0; i < 3 * nP; ++i) dirs[i] = ((i * 7919) % 200 - 100) * 0.01f + 0.005f;
  mix(u.V);
  mix(u.F);
  mix(s.V);
  mix(s.F);
  print("inputs");

  // Status names and messages, including an unknown value.
  for (int st = -1; st <= 10; ++st) mix_bytes(rn_status_name(st), std::strlen(rn_status_name(st)) + 1);
  print("rn_status_name");
  for (int st = -1; st <= 10; ++st) mix_bytes(rn_status_message(st), std::strlen(rn_status_message(st)) + 1);
  print("rn_status_message");

  // 1. Ingest and repair: the mesh as separate triangles (every corner its own vertex), plus a
  // degenerate face, a duplicate face and an unreferenced vertex; welded exactly and loosely.
  {
    fx::Mesh soup;
    for (int f = 0; f < nF; ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = F[3 * f + k];
        soup.add_vertex(V[3 * v], V[3 * v + 1], V[3 * v + 2]);
      }
    for (int i = 0; i < 3 * nF; ++i) soup.F.push_back(i);
    soup.F.insert(soup.F.end(), {0, 0, 1, 3, 4, 5});
    soup.add_vertex(9, 9, 9);
    for (float tol : {0.0f, 1e-3f}) {
      std::vector<float> Vo(soup.V.size());
      std::vector<int> Fo(soup.F.size()), map(soup.nV()), report(RN_REPORT_SIZE);
      mix(rn_repair_mesh(soup.V.data(), soup.nV(), soup.F.data(), soup.nF(), tol, Vo.data(), Fo.data(),
                         map.data(), report.data()));
      mix(Vo);
      mix(Fo);
      mix(map);
      mix(report);
    }
  }
  print("rn_repair_mesh");
  std::vector<float> box(6);
  mix(rn_bounding_box(V, nV, box.data()));
  mix(box);
  print("rn_bounding_box");
  {
    std::vector<int> comp(nV + 1), count(1);
    mix(rn_connected_components(F, nF, nV + 1, comp.data(), count.data()));  // + a lone vertex
    mix(comp);
    mix(count);
  }
  print("rn_connected_components");

  // 2. Normalisation and symmetry.
  std::vector<float> transform(4), normalized(3 * size_t(nV)), back(3 * size_t(nV));
  mix(rn_normalization(V, nV, transform.data()));
  mix(transform);
  print("rn_normalization");
  mix(rn_apply_normalization(V, nV, transform.data(), normalized.data()));
  mix(normalized);
  print("rn_apply_normalization");
  mix(rn_apply_denormalization(normalized.data(), nV, transform.data(), back.data()));
  mix(back);
  print("rn_apply_denormalization");
  {
    std::vector<float> errors(3);
    mix(rn_mirror_symmetry_errors(V, nV, F, nF, errors.data()));
    mix(errors);
    mix(rn_mirror_symmetry_errors(s.V.data(), s.nV(), s.F.data(), s.nF(), errors.data()));  // > 2,000
    mix(errors);
  }
  print("rn_mirror_symmetry_errors");
  {
    std::vector<float> g(24);
    for (float slab : {0.005f, 0.02f}) {
      mix(rn_ground_contact(V, nV, F, nF, slab, g.data()));
      mix(g);
      mix(rn_ground_contact(s.V.data(), s.nV(), s.F.data(), s.nF(), slab, g.data()));
      mix(g);
    }
  }
  print("rn_ground_contact");

  // 3. Simplification and transfer back.
  {
    std::vector<float> Vo(s.V.size());
    std::vector<int> Fo(s.F.size()), n(2);
    for (int target : {800, 200}) {
      mix(rn_simplify(s.V.data(), s.nV(), s.F.data(), s.nF(), target, Vo.data(), Fo.data(), &n[0], &n[1]));
      mix(n);
      mix(Vo);
      mix(Fo);
    }
  }
  print("rn_simplify");
  std::vector<int> face(nP);
  std::vector<float> bary(3 * nP), dist(nP);
  mix(rn_closest_points(V, nV, F, nF, P.data(), nP, face.data(), bary.data(), dist.data()));
  mix(face);
  mix(bary);
  mix(dist);
  print("rn_closest_points");
  {
    const int C = 5;
    std::vector<float> A(size_t(nV) * C), out(size_t(nP) * C);
    Random r{3};
    for (float& a : A) a = r.next();
    mix(rn_interpolate_attributes(F, nF, A.data(), nV, C, face.data(), bary.data(), nP, out.data()));
    mix(out);
  }
  print("rn_interpolate_attributes");

  // 4. Neighbourhoods and surface geodesics.
  {
    std::vector<int> nbr(size_t(nV) * 10);
    mix(rn_one_ring(F, nF, nV, 10, nbr.data()));
    mix(nbr);
  }
  print("rn_one_ring");
  {
    std::vector<float> G(3 * size_t(nV));
    const int sources[3] = {0, 5, 77};
    mix(rn_geodesic_distances(V, nV, F, nF, sources, 3, G.data()));
    mix(G);
  }
  print("rn_geodesic_distances");
  {
    std::vector<int> nbr(size_t(nV) * 11);
    mix(rn_geodesic_neighbors(V, nV, F, nF, 0.4f, 11, 5, nbr.data()));
    mix(nbr);
  }
  print("rn_geodesic_neighbors");

  // 5. Rays and inside/outside.
  {
    std::vector<float> t(nP);
    std::vector<int> hit(nP);
    mix(rn_ray_cast(V, nV, F, nF, P.data(), dirs.data(), nP, t.data(), hit.data()));
    mix(t);
    mix(hit);
  }
  print("rn_ray_cast");
  {
    std::vector<uint8_t> inside(nP);
    mix(rn_inside(V, nV, F, nF, P.data(), nP, inside.data()));
    mix(inside);
  }
  print("rn_inside");
  {
    std::vector<float> A, B;  // every joint pair, and 500 of the points to the next
    for (int i = 0; i < nJ; ++i)
      for (int j = 0; j < nJ; ++j) {
        A.insert(A.end(), J.begin() + 3 * i, J.begin() + 3 * i + 3);
        B.insert(B.end(), J.begin() + 3 * j, J.begin() + 3 * j + 3);
      }
    for (int i = 0; i < 500; ++i) {
      A.insert(A.end(), P.begin() + 3 * i, P.begin() + 3 * i + 3);
      B.insert(B.end(), P.begin() + 3 * (i + 1000), P.begin() + 3 * (i + 1000) + 3);
    }
    std::vector<float> frac(A.size() / 3);
    mix(rn_segment_outside_fraction(V, nV, F, nF, A.data(), B.data(), int(frac.size()), 10, frac.data()));
    mix(frac);
  }
  print("rn_segment_outside_fraction");
  {
    std::vector<int> comp(nV), count(1);
    rn_connected_components(F, nF, nV, comp.data(), count.data());
    std::vector<uint8_t> bones(size_t(count[0]) * nJ), joints(bones.size());
    mix(rn_bones_in_pieces(V, nV, F, nF, comp.data(), count[0], J.data(), parents.data(), nJ, 16, bones.data(), joints.data()));
    mix(bones);
    mix(joints);
  }
  print("rn_bones_in_pieces");

  // 6. Volumetric geodesic, attention supervision, local shape diameter, medial offset.
  std::vector<float> D(size_t(nV) * nJ);
  mix(rn_volumetric_geodesic(V, nV, F, nF, J.data(), parents.data(), nJ, D.data()));
  mix(D);
  print("rn_volumetric_geodesic");
  {
    std::vector<uint8_t> mask(nV);
    mix(rn_attention_mask(V, nV, F, nF, J.data(), parents.data(), nJ, 14, 0.1f, mask.data()));
    mix(mask);
  }
  print("rn_attention_mask");
  {
    std::vector<float> diam(nJ);
    mix(rn_local_shape_diameter(V, nV, F, nF, J.data(), parents.data(), nJ, 14, diam.data()));
    mix(diam);
  }
  print("rn_local_shape_diameter");
  {
    std::vector<float> offset(nJ), radius(nJ);
    mix(rn_medial_offset(V, nV, F, nF, J.data(), parents.data(), nJ, 16, offset.data(), radius.data()));
    mix(offset);
    mix(radius);
  }
  print("rn_medial_offset");
  {
    std::vector<float> normals(3 * size_t(nV)), thickness(nV);
    mix(rn_vertex_thickness(V, nV, F, nF, 1.0f, normals.data(), thickness.data()));
    mix(normals);
    mix(thickness);
  }
  print("rn_vertex_thickness");

  // 7. Mean-shift: spread points (the normalised vertices, symmetric and not), collapsed
  // clusters, and h = 0.
  {
    std::vector<float> w(nV), Q;
    Random r{11};
    for (float& x : w) x = 0.01f + r.next();
    for (int i = 0; i < 4000; ++i) {
      const int k = i % 7;
      Q.insert(Q.end(), {0.1f * k - 0.3f + 0.002f * r.next(), 0.12f * k + 0.002f * r.next(), 0.002f * r.next()});
    }
    std::vector<float> wq(4000, 0.5f);
    auto run = [&](const std::vector<float>& pts, const std::vector<float>& wt, float h, int sym) {
      const int n = int(wt.size());
      std::vector<float> modes(6 * size_t(n)), share(2 * size_t(n));
      std::vector<int> count(1);
      mix(rn_mean_shift(pts.data(), wt.data(), n, h, 0.3f, 40, 1e-5f, sym, modes.data(), share.data(), count.data()));
      mix(count);
      modes.resize(3 * size_t(count[0]));
      share.resize(count[0]);
      mix(modes);
      mix(share);
    };
    run(normalized, w, 0.04f, 1);
    run(normalized, w, 0.04f, 0);
    run(Q, wq, 0.04f, 1);
    run(Q, wq, 0.0f, 1);
  }
  print("rn_mean_shift");
  {
    std::vector<float> w(nV);
    Random r{11};
    for (float& x : w) x = 0.01f + r.next();
    const float thresholds[3] = {0.0f, 1e-5f, 1e-2f};
    std::vector<float> modes(3 * 6 * w.size()), share(3 * 2 * w.size());
    std::vector<int> count(3);
    mix(rn_mean_shift_thresholds(normalized.data(), w.data(), int(w.size()), 0.04f, 0.3f, 40, thresholds, 3, 1,
                                 modes.data(), share.data(), count.data()));
    mix(count);
    mix(modes);
    mix(share);
  }
  print("rn_mean_shift_thresholds");

  // 8. Connectivity and skinning.
  {
    const int n = 12;
    std::vector<float> K, cost(n * n);
    Random r{5};
    for (int j = 0; j < n; ++j) {
      const float x = 0.3f * r.next(), y = r.next(), z = 0.2f * r.next();
      K.insert(K.end(), {j % 3 == 0 ? 0.0f : (j % 2 ? x : -x), y, z});
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const float dx = K[3 * i] - K[3 * j], dy = K[3 * i + 1] - K[3 * j + 1], dz = K[3 * i + 2] - K[3 * j + 2];
        cost[i * n + j] = (i + j) % 11 == 5 ? std::numeric_limits<float>::infinity() : dx * dx + dy * dy + dz * dz;
      }
    std::vector<int> out(n);
    for (int sym : {0, 1}) {
      mix(rn_minimum_spanning_tree(cost.data(), n, 2, K.data(), sym, out.data()));
      mix(out);
    }
  }
  print("rn_minimum_spanning_tree");
  {
    const int k = 5;  // more than the 4 joints: the farthest repeats
    std::vector<int> bones(size_t(nV) * k);
    std::vector<float> features(size_t(nV) * (3 + 8 * k));
    mix(rn_skin_features(normalized.data(), nV, J.data(), parents.data(), nJ, D.data(), k, bones.data(),
                         features.data()));
    mix(bones);
    mix(features);
  }
  print("rn_skin_features");
  std::vector<float> W(size_t(nV) * nJ);
  for (int v = 0; v < nV; ++v) {
    float sum = 0;
    for (int j = 0; j < nJ; ++j) sum += W[v * nJ + j] = 1.0f / (0.05f + D[v * nJ + j]);
    for (int j = 0; j < nJ; ++j) W[v * nJ + j] /= sum;
  }
  {
    std::vector<float> out(W.size());
    mix(rn_skin_postprocess(F, nF, nV, W.data(), nJ, 0.35f, 2, out.data()));
    mix(out);
  }
  print("rn_skin_postprocess");
  {
    std::vector<int> joints(size_t(nV) * 3);
    std::vector<float> weights(joints.size());
    mix(rn_top_influences(W.data(), nV, nJ, 3, joints.data(), weights.data()));
    mix(joints);
    mix(weights);
  }
  print("rn_top_influences");
  {
    std::vector<float> heat(size_t(nV) * nJ);
    mix(rn_bone_heat(V, nV, F, nF, J.data(), parents.data(), nJ, heat.data()));
    mix(heat);
  }
  print("rn_bone_heat");
  {
    std::vector<float> tails(3 * size_t(nJ));
    mix(rn_leaf_tails(V, nV, F, nF, J.data(), parents.data(), nJ, 0.8f, 1.0f, tails.data()));
    mix(tails);
  }
  print("rn_leaf_tails");
  return 0;
}
