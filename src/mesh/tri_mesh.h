#pragma once
// A triangle mesh wall as the contact kernels see it: the corners, the per-triangle
// orientation data the contact test reads first (corner 0, facet normal, barycentric gradients,
// tolerance, the shared-feature `active` flags of the LIGGGHTS rule, spec §7.1) packed per
// triangle in a TriFace (with particles in random order this cut the cost per particle–triangle
// pair from about 12.5 to 9.4 ns), and the deduplicated node index of every corner.
//
// Triangle ids are stable: 0..n-1 in file order (after healing removed bad triangles).
// Corner k of triangle t is stored at index 3*t+k; edge k runs from corner k to corner k+1.
//
// Memory (issue 22, under 300 bytes a triangle): what can be formed from the corners is formed
// when asked, with the expressions that used to fill the arrays, so the bits are the same:
// edge vectors, lengths and in-plane normals, area and bounding radius (from the corners the
// orientation data was computed from), the coplanar-neighbour relation (shared node and
// |cos| of the normals). Corners are stored once while the mesh sits at its originals or is
// translated from them.
//
// Moving without touching every triangle: a translation from the originals (place_translated)
// only records the displacement; a corner is original + displacement (the same sum as an
// eager pass) when read, and the packed corner 0 is placed when its triangle is first read in
// that placement, so a step costs in proportion to the triangles the contact pass reads. A
// uniform velocity (translation, or none) is one vector, not one per corner.

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "util/vec3.h"

namespace servodem::mesh {

/// Coplanarity threshold: faces whose normals have |cos| at least this count as coplanar
/// (LIGGGHTS default, `curvature` keyword stores cos of its angle).
inline constexpr double default_curvature_cos = 1.0 - 1e-5;

/// Default node-merging distance [m] (`precision` keyword, LIGGGHTS default 1e-8).
inline constexpr double default_precision = 1e-8;

/// Axis-aligned box [m].
struct Box3 {
  Vec3 lo, hi;
};

/// What the contact test reads first for a triangle, packed into two cache lines so a
/// particle's candidate triangles cost few misses.
struct alignas(64) TriFace {
  Vec3 n0;                  ///< corner 0 [m]
  Vec3 normal;              ///< unit facet normal
  Vec3 g1, g2;              ///< barycentric gradients: b1 = g1·(p−n0), b2 = g2·(p−n0) [1/m]
  double eps = 0.0;         ///< barycentric tolerance precision / (2·bounding radius)
  std::uint8_t active = 0;  ///< bit k: edge k active; bit 3+k: corner k active
  std::int8_t obtuse = -1;  ///< index of the obtuse corner, or -1
};

class TriMesh {
 public:
  TriMesh() = default;

  /// Builds the mesh from `corners` (3 per triangle, in file order) [m]. Nodes closer than
  /// `precision` [m] are merged for the topology (the corner positions themselves are kept
  /// as given). `curvature_cos` is the coplanarity threshold (|cos| between normals).
  /// Degenerate or duplicate triangles must have been removed before (see mesh_io.h).
  /// `file_index` gives each triangle's 1-based position in the file (empty: t+1).
  explicit TriMesh(std::vector<Vec3> corners, double precision = default_precision,
                   double curvature_cos = default_curvature_cos, std::vector<int> file_index = {});

  /// Optional name shown in messages (the file it was read from).
  std::string source;

  // ---- sizes ----
  int size() const { return n_; }                          ///< number of triangles
  int node_count() const { return n_nodes_; }              ///< deduplicated nodes
  double precision() const { return precision_; }          ///< [m]
  double curvature_cos() const { return curvature_cos_; }  ///< |cos| coplanarity threshold

  // ---- per corner (index 3*t+k) ----
  /// Current position of corner k of triangle t [m].
  Vec3 node(int t, int k) const {
    place(t);
    return placed_node(t, k);
  }
  /// Run-start (or last `rebase()`) position of corner k of triangle t [m].
  const Vec3& node_orig(int t, int k) const { return node_orig_[3 * t + k]; }
  /// Index of corner k of triangle t in the deduplicated node table (0..node_count()-1).
  int node_index(int t, int k) const { return node_index_[3 * t + k]; }
  /// node(t, k) without placing the packed record first (the contact kernels read face(t)
  /// first). A shifted corner is formed as original + displacement, the sum an eager pass
  /// stored.
  Vec3 placed_node(int t, int k) const {
    const std::size_t s = 3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k);
    if (placement_ == Placement::shifted) return node_orig_[s] + shift_;
    return placement_ == Placement::explicit_nodes ? node_[s] : node_orig_[s];
  }
  /// All current corner positions, 3 per triangle [m] (a copy).
  std::vector<Vec3> nodes() const;

  // ---- per edge (edge k from corner k to corner k+1), formed from the corners the
  // orientation data was computed from (not stored: 56 bytes an edge) ----
  /// Unit vector along edge k of triangle t.
  Vec3 edge_vec(int t, int k) const {
    Vec3 unit;
    double len;
    edge(t, k, unit, len);
    return unit;
  }
  /// Length of edge k of triangle t [m].
  double edge_len(int t, int k) const {
    const Vec3* p = geometry_corners(t);
    return norm(p[k == 2 ? 0 : k + 1] - p[k]);
  }
  /// Unit vector and length [m] of edge k of triangle t in one go.
  void edge(int t, int k, Vec3& unit, double& len) const {
    const Vec3* p = geometry_corners(t);
    const Vec3 e = p[k == 2 ? 0 : k + 1] - p[k];
    len = norm(e);
    unit = e / len;
  }
  /// Unit in-plane normal of edge k, pointing out of the triangle.
  Vec3 edge_normal(int t, int k) const {
    const Vec3 en = cross(edge_vec(t, k), face_[t].normal);
    return en / norm(en);
  }

  // ---- per triangle ----
  /// Unit facet normal from the vertex order, (n1−n0)×(n2−n1) normalised.
  const Vec3& normal(int t) const { return face_[t].normal; }
  /// Area [m²] (formed when asked, as the orientation data is).
  double area(int t) const;
  /// Centroid (mean of the corners) [m]; formed when asked (not stored: 24 bytes a triangle).
  Vec3 centroid(int t) const { return (node(t, 0) + node(t, 1) + node(t, 2)) / 3.0; }
  /// Largest distance from the centroid to a corner [m] (formed when asked).
  double bounding_radius(int t) const;
  /// In-plane gradients of barycentric weights 1 and 2: b1 = g1·(p−n0), b2 = g2·(p−n0) [1/m].
  const Vec3& bary_grad1(int t) const { return face_[t].g1; }
  const Vec3& bary_grad2(int t) const { return face_[t].g2; }
  /// Barycentric tolerance ε = precision / (2·bounding radius) (dimensionless).
  double bary_eps(int t) const { return face_[t].eps; }
  /// Index (0..2) of the obtuse corner, or -1 if none.
  int obtuse_corner(int t) const { return face_[t].obtuse; }
  /// Position of triangle t in the file, 1-based as users count (differs from t+1 only
  /// when healing removed triangles; only then stored).
  int file_index(int t) const { return file_index_.empty() ? t + 1 : file_index_[t]; }

  /// Active flags (spec §7.1): bit k = edge k active, bit 3+k = corner k active.
  std::uint8_t active_bits(int t) const { return face_[t].active; }
  bool edge_active(int t, int k) const { return (face_[t].active >> k) & 1u; }
  bool corner_active(int t, int k) const { return (face_[t].active >> (3 + k)) & 1u; }
  /// The packed per-triangle record used by closest_point().
  const TriFace& face(int t) const {
    place(t);
    return face_[t];
  }

  /// Triangles coplanar with t that share at least one node with it (t itself excluded),
  /// ascending ids. A scan of the whole mesh (tests, diagnostics): the contact pass asks
  /// are_coplanar_neighbours(), which is O(1).
  std::vector<int> coplanar_neighbours(int t) const;
  /// Whether a ≠ b share a node and their normals are coplanar (|cos| ≥ curvature_cos()):
  /// lets the caller count a face contact once on a flat patch.
  bool are_coplanar_neighbours(int a, int b) const {
    if (a == b) return false;
    const int* na = &node_index_[3 * static_cast<std::size_t>(a)];
    const int* nb = &node_index_[3 * static_cast<std::size_t>(b)];
    bool shared = false;
    for (int i = 0; i < 3; ++i)
      shared = shared || na[i] == nb[0] || na[i] == nb[1] || na[i] == nb[2];
    return shared && std::abs(dot(face_[a].normal, face_[b].normal)) >= curvature_cos_;
  }

  /// Pairs of coplanar triangles that share an edge but lie on the same side of it (folded
  /// onto each other); their shared edge is treated as a non-coplanar one.
  int overlapping_pairs() const { return n_overlapping_; }

  /// Bounding box of the current nodes [m].
  const Box3& bounding_box() const { return box_; }
  /// A box that holds every triangle's current centroid [m]: exact after an eager placement,
  /// widened by a bound on the round-off of the deferred one (whose centroids are not formed).
  /// For "is every centroid inside?" tests that need the exact loop only near the limit.
  Box3 centroid_bound() const;

  // ---- nodal velocity (for the wall velocity at a contact) ----
  /// Velocity of corner k of triangle t [m/s].
  const Vec3& node_velocity(int t, int k) const {
    return uniform_velocity_ ? velocity_ : node_vel_[3 * t + k];
  }
  Vec3& node_velocity(int t, int k) {
    per_corner_velocities();
    return node_vel_[3 * t + k];
  }
  std::span<Vec3> node_velocities() {
    per_corner_velocities();
    return node_vel_;
  }
  void zero_velocities();
  /// Adds a rigid-body velocity field v(x) = v + ω × (x − centre) to every corner
  /// (v [m/s], ω [rad/s], centre [m]). With ω = 0 on a uniform field: one vector, O(1).
  void add_rigid_velocity(const Vec3& v, const Vec3& omega, const Vec3& centre);
  /// Wall velocity at barycentric weights `bary` on triangle t [m/s].
  Vec3 velocity_at(int t, const double bary[3]) const {
    if (uniform_velocity_) return bary[0] * velocity_ + bary[1] * velocity_ + bary[2] * velocity_;
    const Vec3* v = &node_vel_[3 * t];
    return bary[0] * v[0] + bary[1] * v[1] + bary[2] * v[2];
  }

  // ---- motion ----
  /// Nodes = originals + total displacement [m]. Orientation data unchanged. O(1) when the
  /// orientation is the originals' (deferred placement, see the file comment).
  void place_translated(const Vec3& total_displacement);
  /// Nodes = originals rotated by `angle_rad` [rad] about the axis through `point_on_axis`
  /// [m] along `unit_axis` (right-hand rule). Recomputes all derived data.
  void place_rotated(const Vec3& unit_axis, const Vec3& point_on_axis, double angle_rad);
  /// Nodes += dx [m] (move/mesh style, accumulates).
  void incremental_translate(const Vec3& dx);
  /// Rotates the current nodes by `angle_rad` [rad] about the axis through `point_on_axis`
  /// [m] along `unit_axis`. Recomputes all derived data.
  void incremental_rotate(const Vec3& unit_axis, const Vec3& point_on_axis, double angle_rad);
  /// The current nodes become the originals.
  void rebase();
  /// Largest |node − reference| [m] over all corners; `reference` as returned by nodes().
  double max_displacement(std::span<const Vec3> reference) const;

  // ---- the neighbour-build reference (for the rebuild trigger of a moving mesh) ----
  /// Records the current placement as the reference: the displacement alone when deferred,
  /// else a copy of the nodes.
  void record_reference();
  /// The reference as explicit nodes (from a restart file).
  void set_reference(std::vector<Vec3> nodes);
  /// Whether a reference for this mesh's nodes is recorded.
  bool has_reference() const;
  /// The reference nodes, 3 per triangle [m] (formed from the displacement when needed).
  const std::vector<Vec3>& reference_nodes() const;
  /// max_displacement(reference_nodes()) > limit [m], the same decision; O(1) for a deferred
  /// placement unless the displacement is within round-off of the limit.
  bool moved_beyond(double limit) const;
  /// Bytes held by this mesh's arrays.
  std::size_t memory_bytes() const;

 private:
  // Where the current corners are: the originals themselves, originals + shift_ (formed when
  // read), or node_ (after a rotation or an incremental move).
  enum class Placement { originals, shifted, explicit_nodes };
  // Which corners the orientation data (face normals, gradients, edges) was computed from.
  enum class Geometry { originals, current, own };

  void compute_geometry();         // orientation data from the current (explicit) nodes
  void compute_face_data();        // face_ orientation fields from geometry_corners()
  void compute_positions_only();   // box and packed corner 0: after a pure translation
  void compute_original_bounds();  // box and centroid box of the originals, largest |coordinate|
  // The corners of triangle t the orientation data was computed from.
  const Vec3* geometry_corners(int t) const {
    const std::size_t s = 3 * static_cast<std::size_t>(t);
    if (geometry_ == Geometry::originals) return &node_orig_[s];
    return geometry_ == Geometry::current ? &node_[s] : &geometry_nodes_[s];
  }
  // Makes node_ hold the current corners (leaving the originals or shifted placement).
  void make_explicit();
  // Deferred placement: triangle t is current when placed_[t] == epoch_.
  void place(int t) const {
    if (placed_[static_cast<std::size_t>(t)] != epoch_) [[unlikely]]
      place_one(t);
  }
  void place_one(int t) const;
  void place_all() const;
  void per_corner_velocities();  // leaves the uniform-velocity form (same values per corner)
  void reference_to_nodes();     // before the originals change: a displacement reference
                                 // becomes explicit nodes
  void build_topology();         // node table, active flags

  int n_ = 0;
  int n_nodes_ = 0;
  int n_overlapping_ = 0;
  double precision_ = default_precision;
  double curvature_cos_ = default_curvature_cos;

  Placement placement_ = Placement::originals;
  Geometry geometry_ = Geometry::originals;
  bool orientation_is_orig_ = true;  // the orientation data is the originals' (a pure translation)
  std::vector<Vec3> node_orig_;
  std::vector<Vec3> node_;            // current corners while placement_ is explicit_nodes
  std::vector<Vec3> geometry_nodes_;  // while geometry_ is own
  std::vector<Vec3> node_vel_;
  std::vector<int> node_index_;
  // face_[t].n0 is a cache of "originals + shift_" in the shifted placement, filled per
  // triangle by the const readers: hence mutable.
  mutable std::vector<TriFace> face_;
  mutable std::vector<std::uint32_t> placed_;
  std::uint32_t epoch_ = 0;
  Vec3 shift_;                         // [m]
  Box3 box_orig_, centroid_box_orig_;  // of the originals [m]
  double orig_abs_max_ = 0;            // largest |coordinate| of the originals [m]
  bool uniform_velocity_ = true;       // every corner moves with velocity_ (node_vel_ unused)
  Vec3 velocity_;                      // [m/s]
  // The build reference: the originals, originals + reference_shift_, or explicit nodes.
  enum class Reference { none, originals, shift, nodes } reference_ = Reference::none;
  Vec3 reference_shift_;                       // [m]
  mutable std::vector<Vec3> reference_nodes_;  // [m], formed on demand from the shift
  std::vector<int> file_index_;                // empty: file order is id order
  Box3 box_;
};

/// Merges points closer than `precision` [m] (in every coordinate) into one node each:
/// returns a node index per point, numbered in order of first appearance; `n_nodes` is set
/// to the number of distinct nodes.
std::vector<int> deduplicate_nodes(std::span<const Vec3> points, double precision, int& n_nodes);

/// Rotates point p by `angle_rad` [rad] about the axis through `point_on_axis` [m] along
/// `unit_axis` (Rodrigues, right-hand rule).
Vec3 rotate_point(const Vec3& p, const Vec3& unit_axis, const Vec3& point_on_axis,
                  double angle_rad);

}  // namespace servodem::mesh
