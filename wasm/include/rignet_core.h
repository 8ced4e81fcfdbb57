/* rignet_core: every geometric step of RigNet (Xu et al., SIGGRAPH 2020) behind one flat C API.
 *
 * The same functions are called from WebAssembly (web/src/core/), from Python through ctypes
 * (wasm/python/rignet_core.py, used by the training pipeline) and from the native C++ tests.
 *
 * Conventions, for every function:
 * - V: #V x 3 float32 vertex positions, row-major. F: #F x 3 int32 vertex indices, row-major.
 *   J: #J x 3 float32 joint positions. parents: #J int32, parents[j] = -1 for the root.
 * - Outputs are caller-owned arrays whose required size is documented ("#V x 3"); nothing is
 *   allocated for the caller and no state survives a call.
 * - Every function returns an rn_status: RN_OK (0) or the reason it refused. No C++ exception
 *   crosses this boundary and no input makes a function crash, hang or read out of bounds.
 * - Distances are in the units of the input; RigNet's constants (radius 0.06, bandwidth 0.04, ...)
 *   assume the input was normalised with rn_normalization (longest bounding-box side = 1).
 * - Randomness (neighbour sampling, ray jitter) comes from an explicit seed and our own PRNG, so
 *   native and wasm builds give identical results.
 */
#ifndef RIGNET_CORE_H
#define RIGNET_CORE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------------ */
/* Status                                                                                      */
/* ------------------------------------------------------------------------------------------ */

typedef enum rn_status {
  RN_OK = 0,
  RN_ERR_EMPTY_MESH = 1,         /* no vertices, or no faces (a point cloud) */
  RN_ERR_NON_FINITE = 2,         /* a coordinate or parameter is NaN or infinite */
  RN_ERR_INDEX_OUT_OF_RANGE = 3, /* a face (or parent) refers to an element that does not exist */
  RN_ERR_DEGENERATE_MESH = 4,    /* nothing usable left: zero-size bounding box, all faces degenerate */
  RN_ERR_INVALID_ARGUMENT = 5,   /* a count, size or parameter outside its documented range */
  RN_ERR_TOO_LARGE = 6,          /* more vertices, faces or joints than the limits below */
  RN_ERR_INVALID_SKELETON = 7,   /* parents do not form one tree with one root */
  RN_ERR_OUT_OF_MEMORY = 8,
  RN_ERR_INTERNAL = 9            /* a bug: please report */
} rn_status;

#define RN_MAX_VERTICES 16777216 /* 2^24 */
#define RN_MAX_FACES 33554432    /* 2^25 */
#define RN_MAX_JOINTS 4096

/* "RN_ERR_NON_FINITE"; "RN_UNKNOWN_STATUS" for an unknown value. Static storage. */
const char* rn_status_name(int status);
/* One sentence for users, e.g. "a vertex coordinate is NaN or infinite". Static storage. */
const char* rn_status_message(int status);

/* ------------------------------------------------------------------------------------------ */
/* 1. Ingest and repair                                                                        */
/* ------------------------------------------------------------------------------------------ */

/* Fields of the repair report (int32[RN_REPORT_SIZE]). */
enum rn_report_field {
  RN_REPORT_VERTICES = 0,          /* vertices written to V_out */
  RN_REPORT_FACES = 1,             /* faces written to F_out */
  RN_REPORT_WELDED = 2,            /* input vertices merged into an earlier coincident one */
  RN_REPORT_DEGENERATE_FACES = 3,  /* faces dropped: a repeated vertex or zero area */
  RN_REPORT_DUPLICATE_FACES = 4,   /* faces dropped: same vertex set as an earlier face */
  RN_REPORT_UNREFERENCED = 5,      /* vertices dropped: used by no face */
  RN_REPORT_COMPONENTS = 6,        /* connected components of the result */
  RN_REPORT_NON_MANIFOLD_EDGES = 7,/* edges of the result shared by more than two faces (kept) */
  RN_REPORT_BOUNDARY_EDGES = 8,    /* edges of the result used by one face (kept; 0: closed) */
  RN_REPORT_BAD_ELEMENT = 9,       /* on error: the first offending vertex (NON_FINITE) or face
                                      (INDEX_OUT_OF_RANGE); otherwise -1 */
  RN_REPORT_SIZE = 10
};

/* Weld coincident vertices (within weld_tolerance x bounding-box diagonal; 0 welds exact
 * duplicates only), drop degenerate and duplicate faces and unreferenced vertices.
 * V_out: #V x 3, F_out: #F x 3 (capacities; the counts used are in the report).
 * vertex_map: #V, input vertex -> output vertex, -1 for a dropped unreferenced vertex.
 * report: int32[RN_REPORT_SIZE], filled also on error (RN_REPORT_BAD_ELEMENT).
 * Errors: EMPTY_MESH (nV or nF is 0, or no face survives: a point cloud), NON_FINITE,
 * INDEX_OUT_OF_RANGE (negative or >= nV), DEGENERATE_MESH, TOO_LARGE. */
int rn_repair_mesh(const float* V, int nV, const int* F, int nF, float weld_tolerance,
                   float* V_out, int* F_out, int* vertex_map, int* report);

/* box_out: float[6] = min x, y, z, max x, y, z. Errors: EMPTY_MESH, NON_FINITE. */
int rn_bounding_box(const float* V, int nV, float* box_out);

/* component_out: #V, component id per vertex (0-based, in order of first vertex);
 * count_out: number of components (an unreferenced vertex is a component of its own). */
int rn_connected_components(const int* F, int nF, int nV, int* component_out, int* count_out);

/* ------------------------------------------------------------------------------------------ */
/* 2. Normalisation (RigNet's) and orientation                                                 */
/* ------------------------------------------------------------------------------------------ */

/* transform_out: float[4] = {s, cx, ymin, cz} with s = 1 / longest bounding-box side,
 * cx, cz the box centre on x and z, ymin the box minimum on y. Normalised p' = ((x-cx)s, (y-ymin)s,
 * (z-cz)s). Errors: EMPTY_MESH, NON_FINITE, DEGENERATE_MESH (zero-size box). */
int rn_normalization(const float* V, int nV, float* transform_out);
/* P, P_out: #P x 3 (may alias). */
int rn_apply_normalization(const float* P, int nP, const float* transform, float* P_out);
int rn_apply_denormalization(const float* P, int nP, const float* transform, float* P_out);

/* How mirror-symmetric the surface is about each axis plane through the bounding-box centre:
 * errors_out: float[3], for the planes x = cx, y = cy, z = cz, the mean distance from each mirrored
 * vertex to the nearest point of the surface, divided by the bounding-box diagonal (0 = perfect);
 * over at most 2,000 vertices, evenly spaced in index order (all of them below that).
 * RigNet assumes the smallest one is x (left/right symmetry) with y up. */
int rn_mirror_symmetry_errors(const float* V, int nV, const int* F, int nF, float* errors_out);

/* How the surface would rest on the ground with each axis direction as "down": for an upright
 * character (y up) the flat, wide soles are at the bottom, which the mirror-symmetry errors cannot
 * tell from a character upside down or lying on its back or front.
 * measures_out: float[6 x 4], one row per down direction -x, +x, -y, +y, -z, +z (upright: -y):
 *   [0] contact: area of the faces lying entirely within slab x L of the lowest point whose normal
 *       is within 25.8 degrees (|cos| >= 0.9) of that direction, / L^2
 *   [1] footprint: area of the bounding rectangle, across the direction, of the vertices within
 *       slab x L of the lowest point, / L^2
 *   [2] height: the bounding-box extent along the direction, / L
 *   [3] centroid: height of the surface's area-weighted centroid above the lowest point, / the
 *       extent along the direction (0 where the extent is 0)
 * L is the longest bounding-box side; 0 <= slab <= 1. Errors: EMPTY_MESH, NON_FINITE,
 * INDEX_OUT_OF_RANGE, TOO_LARGE, INVALID_ARGUMENT, DEGENERATE_MESH (zero-size box, no face area). */
int rn_ground_contact(const float* V, int nV, const int* F, int nF, float slab, float* measures_out);

/* ------------------------------------------------------------------------------------------ */
/* 3. Simplification and transfer back                                                         */
/* ------------------------------------------------------------------------------------------ */

/* Quadric-error edge collapse (Garland-Heckbert) down to target_vertices vertices, never below;
 * a mesh with nV <= target_vertices is copied as it is. Boundaries and separate components are
 * kept; no collapse flips a face or makes the surface non-manifold, so a closed component keeps
 * at least 4 vertices and vertices on non-manifold edges or bow-ties are never moved: where no
 * valid collapse is left the result stays above the target. Faces with a repeated vertex and
 * vertices used by no face are dropped. Deterministic. target_vertices >= 4.
 * V_out: #V x 3, F_out: #F x 3 (capacities); counts in nV_out, nF_out (0 on error).
 * Errors: EMPTY_MESH, NON_FINITE, INDEX_OUT_OF_RANGE, TOO_LARGE, INVALID_ARGUMENT,
 * DEGENERATE_MESH (every face repeats a vertex). */
int rn_simplify(const float* V, int nV, const int* F, int nF, int target_vertices,
                float* V_out, int* F_out, int* nV_out, int* nF_out);

/* Closest point on the surface (V, F) to each query point P (#P x 3):
 * face_out: #P, bary_out: #P x 3 (barycentric weights of the face's vertices), dist_out: #P. */
int rn_closest_points(const float* V, int nV, const int* F, int nF, const float* P, int nP,
                      int* face_out, float* bary_out, float* dist_out);

/* Interpolate per-vertex attributes A (#V x C) of mesh (F) at points given by face and bary from
 * rn_closest_points: A_out: #P x C. This carries weights from the simplified mesh back to every
 * original vertex, smoothly (not nearest-vertex blocks). */
int rn_interpolate_attributes(const int* F, int nF, const float* A, int nV, int C,
                              const int* face, const float* bary, int nP, float* A_out);

/* ------------------------------------------------------------------------------------------ */
/* 4. Neighbourhoods and surface geodesics                                                     */
/* ------------------------------------------------------------------------------------------ */

/* One-ring edge neighbours: nbr_out: #V x k, each row the vertex's neighbours in increasing index
 * order (the first k when there are more), padded with the vertex's own index. 1 <= k <= 64. */
int rn_one_ring(const int* F, int nF, int nV, int k, int* nbr_out);

/* Shortest-path distances from each source vertex to every vertex: dist_out: #S x #V.
 * Paths run along mesh edges and, between separate pieces (connected components), along RigNet's
 * surface-graph links: each vertex to those of its 5 nearest vertices in another piece whose
 * normals agree (cosine >= -0.5). Still unreachable pairs get 8 + Euclidean distance (RigNet). */
int rn_geodesic_distances(const float* V, int nV, const int* F, int nF, const int* sources,
                          int nS, float* dist_out);

/* Geodesic-ball neighbours (RigNet): row v of nbr_out (#V x k) is v itself, then up to k-1 other
 * vertices whose path distance (as rn_geodesic_distances: mesh edges plus RigNet's links between
 * pieces) is below radius, chosen at random with seed when there are more, padded with v.
 * 1 <= k <= 64. */
int rn_geodesic_neighbors(const float* V, int nV, const int* F, int nF, float radius, int k,
                          uint32_t seed, int* nbr_out);

/* ------------------------------------------------------------------------------------------ */
/* 5. Rays and inside/outside                                                                  */
/* ------------------------------------------------------------------------------------------ */

/* First hit of each ray (origins, dirs: #R x 3; dirs need not be unit): t_out: #R, distance along
 * the normalised direction (+inf when nothing is hit); face_out: #R (-1 when nothing is hit). */
int rn_ray_cast(const float* V, int nV, const int* F, int nF, const float* origins,
                const float* dirs, int nR, float* t_out, int* face_out);

/* inside_out: #P, 1 when the point is inside the surface, else 0. Majority vote of the crossing
 * parity along several fixed directions, so small holes and non-manifold edges do not flip it. */
int rn_inside(const float* V, int nV, const int* F, int nF, const float* P, int nP,
              uint8_t* inside_out);

/* Fraction (0..1) of each straight segment A[i] -> B[i] (#S x 3 each) outside the surface, from
 * `samples` evenly spaced points (ends included, samples >= 2): frac_out: #S. */
int rn_segment_outside_fraction(const float* V, int nV, const int* F, int nF, const float* A,
                                const float* B, int nS, int samples, float* frac_out);

/* Which bones and joints lie inside each separate piece: component: #V piece ids 0..nC-1
 * (rn_connected_components of this mesh); inside by the vote of rn_inside on that piece's faces
 * alone. bone_out: #nC x #J, 1 where some of `samples` evenly spaced points (ends included,
 * 2..4096) of the segment parents[j] -> j lies inside piece c (0 for the root); joint_out:
 * #nC x #J, 1 where joint j itself does. */
int rn_bones_in_pieces(const float* V, int nV, const int* F, int nF, const int* component, int nC,
                       const float* J, const int* parents, int nJ, int samples, uint8_t* bone_out,
                       uint8_t* joint_out);

/* ------------------------------------------------------------------------------------------ */
/* 6. Volumetric geodesic, attention supervision, local shape diameter, medial offset          */
/* ------------------------------------------------------------------------------------------ */

/* A joint's bone: the segments from the joint to each of its children; a leaf's bone is the point
 * of the joint itself. (A joint's skinning weight is the weight of the bone starting there.) */

/* Volumetric geodesic distance (RigNet) from every vertex to every joint's bone:
 * dist_out: #V x #J. For vertex v and bone b: p = closest point of b; v is visible when the first
 * surface hit from p towards v is v itself; per bone, visible vertices farther than 1.3 x the
 * 15th percentile of the visible distances become invisible; an invisible v takes its nearest
 * visible vertex u by surface geodesic: D = geo(v, u) + D(u). Errors: INVALID_SKELETON. */
int rn_volumetric_geodesic(const float* V, int nV, const int* F, int nF, const float* J,
                           const int* parents, int nJ, float* dist_out);

/* The ray fan of a joint: n_rays directions evenly spaced in the plane perpendicular to the
 * joint's bone direction (to its first child; a leaf uses the bone from its parent; a lone joint
 * uses the y axis). */

/* Attention supervision (RigNet): mask_out: #V, 1 for vertices within `radius` of the first hit
 * of any joint's ray fan (RigNet: n_rays 14, radius 0.02), else 0. */
int rn_attention_mask(const float* V, int nV, const int* F, int nF, const float* J,
                      const int* parents, int nJ, int n_rays, float radius, uint8_t* mask_out);

/* Local shape diameter (the skeleton metrics' matching radius): diam_out: #J, the mean distance from the joint to the first
 * hit of each ray of its fan that hits; NaN for a joint none of whose rays hit. */
int rn_local_shape_diameter(const float* V, int nV, const int* F, int nF, const float* J,
                            const int* parents, int nJ, int n_rays, float* diam_out);

/* For each joint: how far it sits from the centre of the mesh's cross-section there, relative to
 * the cross-section's half-width. Rays are cast from the joint in n_rays/2 antipodal pairs (d, -d)
 * of its ray fan (perpendicular to its bone, ray_fan.h); for each pair whose both rays hit, the
 * chord's midpoint offset m = (t+ - t-)/2 along d and its half-length w = (t+ + t-)/2. The
 * centre's offset from the joint is 2 * mean(m d) (the mean of d d^T over a half circle of evenly
 * spaced directions is I/2); radius_out = sqrt(mean(w^2 - m^2) + |offset|^2) (each chord's
 * half-length and its distance from the centre: exactly R for a round section); offset_out =
 * |offset| / radius_out: 0 on the centre line, 0.5 half-way out, 1 on the surface of a round limb.
 * A joint outside the surface (the rn_inside vote) gets offset_out = +infinity and radius_out = NaN;
 * a joint with no pair hit on both sides NaN, NaN. n_rays even, 2..4096 (4 or more: with one pair
 * only the offset along that pair's direction is seen). */
int rn_medial_offset(const float* V, int nV, const int* F, int nF, const float* J,
                     const int* parents, int nJ, int n_rays, float* offset_out, float* radius_out);

/* Joint-network inputs beside the positions: normal_out #V x 3, area-weighted vertex normals,
 * flipped per connected component whose signed volume is negative (so they point outwards);
 * thickness_out #V, the distance along -normal to the first face not incident to the vertex,
 * capped at max_thickness (> 0); 0 when that ray hits nothing or the normal is zero. */
int rn_vertex_thickness(const float* V, int nV, const int* F, int nF, float max_thickness,
                        float* normal_out, float* thickness_out);

/* ------------------------------------------------------------------------------------------ */
/* 7. Joints by attention-weighted mean-shift                                                  */
/* ------------------------------------------------------------------------------------------ */

/* Cluster points P (#P x 3, displaced vertices, normalised space) weighted by w (#P, attention;
 * points with w <= 0 take no part) with kernel K = max(1 - |q - p|^2 / h^2, 0), h = bandwidth:
 * seeds start at the points and move by step x (weighted kernel mean - seed), up to max_iters or
 * until the sum of all seeds' shifts < 1e-3. Density share (RigNet's normalisation, for which its
 * default density_threshold 1e-5 is meant): over the converged seeds s_1..s_N,
 * density(s) = sum_t w_t K(s, s_t) and share(s) = density(s) / sum_t density(s_t), so the shares
 * of all N seeds sum to 1 and a seed of a cluster of m seeds has about m / sum_c m_c^2: 1e-5
 * drops clusters of one or two stray seeds. Seeds with share < density_threshold are dropped, the
 * rest thinned by non-maximum suppression (densest first; a kept mode removes the seeds closer
 * than h); each mode reports its seed's share. symmetric != 0: the points are mirrored across
 * x = 0 before clustering, joints with |x| <= 0.02 are snapped onto x = 0 and the left side
 * (x > 0) is mirrored onto the right (each left joint followed by its mirror). Modes come densest
 * first. Grid-accelerated: fast when points collapse into clusters, and when they do not (40
 * iterations of 10K spread seeds: about 0.1 s). Approximations: the data are binned at h/8 (the
 * kernel sees each bin's weighted centroid), the points of a bin start as one seed, seeds that
 * meet within h/100 merge, kernel sums are float32 (a shift within about 1e-6 h of the exact one)
 * and, symmetric, a seed whose data are the mirror image of its twin's is placed at the twin's
 * mirror image (the two then tie exactly: lower index first). h = 0 (or below 1e-9 x the
 * points' extent) makes every point a joint with share w / sum w (symmetric: a point off the
 * plane gives a mirrored pair).
 * 0 < step <= 1, 0 <= max_iters <= 100000, 0 <= density_threshold <= 1.
 * modes_out: capacity 2 x #P x 3 (joint positions), density_out: capacity 2 x #P (share of the
 * density, sums to <= 1), nModes_out: count written (0 on error). */
int rn_mean_shift(const float* P, const float* w, int nP, float bandwidth, float step,
                  int max_iters, float density_threshold, int symmetric, float* modes_out,
                  float* density_out, int* nModes_out);

/* rn_mean_shift at nT density thresholds (1 <= nT <= RN_MAX_THRESHOLDS) for the cost of one:
 * the seeds and their shares do not depend on the threshold, so they converge once and only the
 * threshold and the non-maximum suppression run per threshold. Threshold t's modes go to
 * modes_out + t x (2 x #P x 3) and its shares to density_out + t x (2 x #P) (capacities
 * nT x 2 x #P x 3 and nT x 2 x #P), its count to nModes_out[t]; each is exactly what
 * rn_mean_shift gives at that threshold. */
#define RN_MAX_THRESHOLDS 64
int rn_mean_shift_thresholds(const float* P, const float* w, int nP, float bandwidth, float step,
                             int max_iters, const float* thresholds, int nT, int symmetric,
                             float* modes_out, float* density_out, int* nModes_out);

/* ------------------------------------------------------------------------------------------ */
/* 8. Connectivity and skinning                                                                */
/* ------------------------------------------------------------------------------------------ */

/* Prim's minimum spanning tree from `root` over the complete graph with edge costs cost
 * (#J x #J, symmetric, +inf forbids an edge; cost[i * #J + j] is read for bone i -> j, i in the
 * tree): parents_out: #J (-1 at the root). Ties: the outside joint of least cost, lowest index
 * first, hangs from the tree joint that reached that cost first.
 * symmetric != 0 with joint positions J (#J x 3; J may be NULL otherwise): a joint's mirror twin
 * is the nearest other joint within 0.02 of its mirror image across x = 0, neither on the plane
 * |x| <= 0.02. The costs are first made mirror-symmetric (cost(i, j) -> the mean of cost(i, j)
 * and cost(i', j'), a joint without a twin standing for itself); then, when bone i -> j is
 * added, i and j have twins i', j', i' is in the tree and j' is not, bone i' -> j' is added at
 * once too (unless its cost is +inf) (RigNet).
 * Errors: INVALID_ARGUMENT (root out of range, or +inf costs cut a joint off), NON_FINITE (NaN or
 * -inf cost), TOO_LARGE. */
int rn_minimum_spanning_tree(const float* cost, int nJ, int root, const float* J, int symmetric,
                             int* parents_out);

/* Skinning input features (RigNet): for every vertex, its k nearest bones by the distances D
 * (#V x #J, e.g. from rn_volumetric_geodesic): bones_out: #V x k joint indices (nearest first;
 * when #J < k the farthest is repeated; equal distances: lower index first), features_out:
 * #V x (3 + 8k): the vertex xyz, then per bone: start xyz (the joint), end xyz (its first child,
 * the lowest-index one; a leaf: the joint), 1 / max(D, 1e-6), is-leaf (1 or 0). 1 <= k <= 64.
 * Errors: INVALID_SKELETON, NON_FINITE (V, J or D), INVALID_ARGUMENT. */
int rn_skin_features(const float* V, int nV, const float* J, const int* parents, int nJ,
                     const float* D, int k, int* bones_out, float* features_out);

/* Skin post-processing (RigNet): W (#V x #J, rows summing to 1; negative entries read as 0)
 * replaced `smooth_iterations` times by the mean of the one-ring neighbours' rows (the vertex
 * itself left out, as the reference does; a vertex without neighbours keeps its row), weights
 * below relative_threshold x the row's largest dropped (RigNet: 0.35), rows renormalised.
 * W_out: #V x #J (may alias W). A vertex left with no weight gets 1 at its largest entry (joint 0
 * for an all-zero row). nF may be 0. 0 <= relative_threshold <= 1,
 * 0 <= smooth_iterations <= 1000. */
int rn_skin_postprocess(const int* F, int nF, int nV, const float* W, int nJ,
                        float relative_threshold, int smooth_iterations, float* W_out);

/* Leaf bone tails: tails_out: #J x 3. For a leaf (a joint with a parent and no child) that lies
 * inside the surface (the rn_inside vote), the point past it along its parent's direction at
 * min(surface_fraction x the distance to the first surface hit that way, max_length x its parent
 * bone's length); every other joint (the root, a joint with children, a leaf at its parent's place
 * or outside the surface) gets its own position. 0 <= surface_fraction <= 1, max_length >= 0
 * finite. Errors: as rn_volumetric_geodesic, INVALID_ARGUMENT. */
int rn_leaf_tails(const float* V, int nV, const int* F, int nF, const float* J, const int* parents,
                  int nJ, float surface_fraction, float max_length, float* tails_out);

/* Bone heat skinning weights (Baran and Popovic 2007, Blender's "automatic weights"): per bone,
 * the surface heat equilibrium (-Laplacian + H) w = H p with the cotangent Laplacian, H = 1 / d^2
 * at the vertices that see their nearest bone (d its distance) and p = 1 on the bone's such
 * vertices. Bones as rn_volumetric_geodesic's (joint to children; a leaf: its point).
 * W_out: #V x #J, rows summing to 1 (a vertex no heat reaches: 1 on its nearest bone).
 * Errors: as rn_volumetric_geodesic. */
int rn_bone_heat(const float* V, int nV, const int* F, int nF, const float* J, const int* parents,
                 int nJ, float* W_out);

/* The k largest influences per vertex (glTF: 4 or 8), renormalised to sum to 1:
 * joints_out: #V x k, largest first (equal weights: lower joint first), weights_out: #V x k.
 * Slots without positive weight are joint 0, weight 0; an all-zero row becomes joint 0 with
 * weight 1. Negative weights read as 0. 1 <= k <= 64. */
int rn_top_influences(const float* W, int nV, int nJ, int k, int* joints_out,
                      float* weights_out);

#ifdef __cplusplus
}
#endif

#endif /* RIGNET_CORE_H */
