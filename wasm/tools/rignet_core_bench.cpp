// Times the core's steps 1, 2, 4, 5 and 6 (repair, normalisation, neighbourhoods, rays,
// volumetric geodesic and ray fans) natively on synthetic meshes built here (nothing is loaded):
// - "sphere": a UV sphere of diameter 1 (normalised frame), convex: every vertex visible;
// - "limbs": 13 capped cylinders (radius 0.05, length 0.45) radiating from the centre, a
//   stand-in for a character: many components and bones hidden from each other.
// each at ~5K and ~50K vertices, with a 40-joint skeleton (a chain up the sphere's axis; for the
// limbs a root and a chain of 3 joints along each limb). One JSON line per measurement, the
// median of 3 runs of wall and thread-CPU time:
//   {"step":"volumetric_geodesic","mesh":"sphere","n":4902,"joints":40,"ms":12.3,"cpu_ms":12.1}
// Usage: rignet_core_bench [step-substring]   (only the steps whose name contains it)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <vector>

#include "../tests/fixtures.h"
#include "rignet_core.h"

namespace {

const char* g_filter = "";

// Median over 3 runs of the wall time and of this thread's CPU time (ms). On a machine shared
// with other jobs the CPU time is the steadier figure.
struct Timing { double wall, cpu; };
Timing median_ms(const std::function<void()>& run) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < 3; ++i) {
    timespec c0, c1;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    auto t0 = std::chrono::steady_clock::now();
    run();
    auto t1 = std::chrono::steady_clock::now();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    wall.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu.push_back((c1.tv_sec - c0.tv_sec) * 1e3 + (c1.tv_nsec - c0.tv_nsec) * 1e-6);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[1], cpu[1]};
}

void check(int status, const char* what) {
  if (status != RN_OK) {
    std::fprintf(stderr, "%s failed: %s\n", what, rn_status_name(status));
    std::exit(1);
  }
}

struct Scene {
  const char* name;
  fx::Mesh mesh;
  std::vector<float> J;
  std::vector<int> parents;
};

// Sphere of diameter 1 centred at (0, 0.5, 0); 40 joints up its axis.
Scene sphere_scene(int rings, int segments) {
  Scene s{"sphere", fx::uv_sphere(rings, segments, 0.5, 0, 0.5, 0), {}, {}};
  for (int j = 0; j < 40; ++j) {
    s.J.insert(s.J.end(), {0.0f, float(0.05 + 0.9 * j / 39), 0.0f});
    s.parents.push_back(j - 1);
  }
  return s;
}

// 13 cylinders along Fibonacci-sphere directions from (0, 0.5, 0); root at the centre, then
// 3 joints along each limb (1 + 13 x 3 = 40).
Scene limbs_scene(int segments, int rings) {
  Scene s{"limbs", {}, {0.0f, 0.5f, 0.0f}, {-1}};
  const int limbs = 13;
  for (int l = 0; l < limbs; ++l) {
    const double y = 1 - 2 * (l + 0.5) / limbs, rad = std::sqrt(1 - y * y);
    const double phi = l * 2.399963229728653;
    const double d[3] = {rad * std::cos(phi), y, rad * std::sin(phi)};
    // Orthonormal frame (a, d, b) with d the cylinder's axis.
    double a[3] = {-d[2], 0, d[0]};
    double n = std::sqrt(a[0] * a[0] + a[2] * a[2]);
    if (n < 1e-9) { a[0] = 1; a[2] = 0; n = 1; }
    a[0] /= n; a[2] /= n;
    const double b[3] = {d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]};
    fx::Mesh c = fx::cylinder(0.05, 0.0, 0.45, segments, rings);
    const int offset = s.mesh.nV();
    for (int v = 0; v < c.nV(); ++v) {
      const double x = c.V[3 * v], h = c.V[3 * v + 1], z = c.V[3 * v + 2];
      s.mesh.add_vertex(x * a[0] + h * d[0] + z * b[0], 0.5 + x * a[1] + h * d[1] + z * b[1],
                        x * a[2] + h * d[2] + z * b[2]);
    }
    for (int i : c.F) s.mesh.F.push_back(i + offset);
    for (int k = 1; k <= 3; ++k) {
      const double t = 0.14 * k;
      s.J.insert(s.J.end(), {float(t * d[0]), float(0.5 + t * d[1]), float(t * d[2])});
      s.parents.push_back(k == 1 ? 0 : int(s.parents.size()) - 1);
    }
  }
  return s;
}

void bench(const Scene& s) {
  const fx::Mesh& m = s.mesh;
  const int nV = m.nV(), nF = m.nF(), nJ = int(s.parents.size());
  const float* V = m.V.data();
  const int* F = m.F.data();
  auto wanted = [&](const char* step) { return std::strstr(step, g_filter) != nullptr; };
  auto report = [&](const char* step, Timing t) {
    std::printf("{\"step\":\"%s\",\"mesh\":\"%s\",\"n\":%d,\"joints\":%d,\"ms\":%.2f,\"cpu_ms\":%.2f}\n",
                step, s.name, nV, nJ, t.wall, t.cpu);
    std::fflush(stdout);
  };
  std::vector<float> Vo(m.V.size()), P(m.V.size());
  std::vector<int> Fo(m.F.size()), map(nV), report_out(RN_REPORT_SIZE), comp(nV), nbr(size_t(nV) * 11);
  std::vector<float> D(size_t(nV) * nJ), t_out(nV), dist(nV), bary(3 * size_t(nV)), A(nV);
  std::vector<int> face(nV);
  std::vector<uint8_t> mask(nV);
  float box[6], transform[4], errors[3];
  int count = 0;

  if (wanted("repair_mesh")) report("repair_mesh", median_ms([&] {
    check(rn_repair_mesh(V, nV, F, nF, 1e-6f, Vo.data(), Fo.data(), map.data(), report_out.data()), "repair");
  }));
  if (wanted("bounding_box")) report("bounding_box", median_ms([&] { check(rn_bounding_box(V, nV, box), "box"); }));
  if (wanted("connected_components")) report("connected_components", median_ms([&] {
    check(rn_connected_components(F, nF, nV, comp.data(), &count), "components");
  }));
  if (wanted("normalization+apply")) report("normalization+apply", median_ms([&] {
    check(rn_normalization(V, nV, transform), "normalization");
    check(rn_apply_normalization(V, nV, transform, P.data()), "apply");
  }));
  if (wanted("mirror_symmetry_errors")) report("mirror_symmetry_errors", median_ms([&] {
    check(rn_mirror_symmetry_errors(V, nV, F, nF, errors), "mirror");
  }));
  if (wanted("one_ring_k10")) report("one_ring_k10", median_ms([&] { check(rn_one_ring(F, nF, nV, 10, nbr.data()), "one_ring"); }));
  if (wanted("geodesic_neighbors_r0.06_k11")) report("geodesic_neighbors_r0.06_k11", median_ms([&] {
    check(rn_geodesic_neighbors(V, nV, F, nF, 0.06f, 11, 1, nbr.data()), "geodesic_neighbors");
  }));
  {
    std::vector<int> sources(40);
    for (int i = 0; i < 40; ++i) sources[i] = int((long(i) * nV) / 40);
    std::vector<float> G(size_t(40) * nV);
    if (wanted("geodesic_distances_40_sources")) report("geodesic_distances_40_sources", median_ms([&] {
      check(rn_geodesic_distances(V, nV, F, nF, sources.data(), 40, G.data()), "geodesic_distances");
    }));
  }
  {
    // One ray per vertex, from the centre outwards.
    std::vector<float> O(3 * size_t(nV)), Dir(3 * size_t(nV));
    for (int v = 0; v < nV; ++v) {
      O[3 * v] = 0; O[3 * v + 1] = 0.5f; O[3 * v + 2] = 0;
      Dir[3 * v] = V[3 * v]; Dir[3 * v + 1] = V[3 * v + 1] - 0.5f + 1e-3f; Dir[3 * v + 2] = V[3 * v + 2];
    }
    if (wanted("ray_cast_#V_rays")) report("ray_cast_#V_rays", median_ms([&] {
      check(rn_ray_cast(V, nV, F, nF, O.data(), Dir.data(), nV, t_out.data(), face.data()), "ray_cast");
    }));
  }
  {
    // #V points: the vertices pulled 10% towards the centre (half in, half out for the limbs).
    for (int v = 0; v < nV; ++v)
      for (int i = 0; i < 3; ++i) P[3 * v + i] = (i == 1 ? 0.5f : 0.0f) + 0.9f * (V[3 * v + i] - (i == 1 ? 0.5f : 0.0f));
    if (wanted("inside_#V_points")) report("inside_#V_points", median_ms([&] {
      check(rn_inside(V, nV, F, nF, P.data(), nV, mask.data()), "inside");
    }));
  }
  {
    // BoneNet's candidate bones: all joint pairs, 10 samples each.
    std::vector<float> A2, B2;
    for (int i = 0; i < nJ; ++i)
      for (int j = 0; j < nJ; ++j) {
        A2.insert(A2.end(), s.J.begin() + 3 * i, s.J.begin() + 3 * i + 3);
        B2.insert(B2.end(), s.J.begin() + 3 * j, s.J.begin() + 3 * j + 3);
      }
    std::vector<float> frac(size_t(nJ) * nJ);
    if (wanted("segment_outside_fraction_#J^2x10")) report("segment_outside_fraction_#J^2x10", median_ms([&] {
      check(rn_segment_outside_fraction(V, nV, F, nF, A2.data(), B2.data(), nJ * nJ, 10, frac.data()), "segments");
    }));
  }
  if (wanted("volumetric_geodesic")) report("volumetric_geodesic", median_ms([&] {
    check(rn_volumetric_geodesic(V, nV, F, nF, s.J.data(), s.parents.data(), nJ, D.data()), "volumetric");
  }));
  if (wanted("attention_mask_14_rays")) report("attention_mask_14_rays", median_ms([&] {
    check(rn_attention_mask(V, nV, F, nF, s.J.data(), s.parents.data(), nJ, 14, 0.02f, mask.data()), "attention");
  }));
  std::vector<float> diam(nJ);
  if (wanted("local_shape_diameter_14_rays")) report("local_shape_diameter_14_rays", median_ms([&] {
    check(rn_local_shape_diameter(V, nV, F, nF, s.J.data(), s.parents.data(), nJ, 14, diam.data()), "diameter");
  }));
  for (int v = 0; v < nV; ++v)
    for (int i = 0; i < 3; ++i) P[3 * v + i] = V[3 * v + i] * 1.01f;
  if (wanted("closest_points_#V")) report("closest_points_#V", median_ms([&] {
    check(rn_closest_points(V, nV, F, nF, P.data(), nV, face.data(), bary.data(), dist.data()), "closest");
  }));
  std::vector<float> W(size_t(nV) * 5, 0.2f), Wo(size_t(nV) * 5);
  if (wanted("interpolate_attributes_C5")) report("interpolate_attributes_C5", median_ms([&] {
    check(rn_interpolate_attributes(F, nF, W.data(), nV, 5, face.data(), bary.data(), nV, Wo.data()), "interpolate");
  }));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) g_filter = argv[1];
  bench(sphere_scene(50, 100));    // 4,902 vertices
  bench(limbs_scene(24, 15));      // 13 x 386 = 5,018 vertices
  bench(sphere_scene(158, 316));   // 49,614 vertices
  bench(limbs_scene(64, 60));      // 13 x 3,906 = 50,778 vertices
  return 0;
}
