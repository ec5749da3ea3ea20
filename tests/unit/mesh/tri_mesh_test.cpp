#include "mesh/tri_mesh.h"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "mesh_fixtures.h"

using servodem::Vec3;
using servodem::mesh::TriMesh;
namespace mt = servodem::mesh::testing;

namespace {

// For every deduplicated edge: how many triangles hold it and on how many it is active.
std::map<std::pair<int, int>, std::pair<int, int>> edge_census(const TriMesh& m) {
  std::map<std::pair<int, int>, std::pair<int, int>> census;
  for (int t = 0; t < m.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = m.node_index(t, k), b = m.node_index(t, (k + 1) % 3);
      if (a > b) std::swap(a, b);
      auto& c = census[{a, b}];
      ++c.first;
      c.second += m.edge_active(t, k) ? 1 : 0;
    }
  return census;
}

// For every node: number of active corners over all triangles.
std::map<int, int> corner_census(const TriMesh& m) {
  std::map<int, int> census;
  for (int t = 0; t < m.size(); ++t)
    for (int k = 0; k < 3; ++k) census[m.node_index(t, k)] += m.corner_active(t, k) ? 1 : 0;
  return census;
}

bool near(const Vec3& a, const Vec3& b, double tol) { return norm(a - b) <= tol; }

}  // namespace

TEST_CASE("derived geometry of one triangle") {
  const TriMesh m({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}});
  REQUIRE(m.size() == 1);
  CHECK(m.node_count() == 3);
  CHECK(m.normal(0) == Vec3{0, 0, 1});
  CHECK(m.area(0) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(m.edge_len(0, 0) == 2.0);
  CHECK(m.edge_len(0, 2) == 1.0);
  CHECK(m.edge_vec(0, 0) == Vec3{1, 0, 0});
  CHECK(m.edge_normal(0, 0) == Vec3{0, -1, 0});  // outward, in plane
  CHECK(m.edge_normal(0, 2) == Vec3{-1, 0, 0});
  CHECK(m.obtuse_corner(0) == -1);
  CHECK(near(m.centroid(0), {2.0 / 3, 1.0 / 3, 0}, 1e-15));
  CHECK(m.bounding_radius(0) == doctest::Approx(std::sqrt(16.0 / 9 + 1.0 / 9)));
  CHECK(m.bary_eps(0) == doctest::Approx(1e-8 / (2 * m.bounding_radius(0))));
  // barycentric gradients reproduce the corners
  CHECK(dot(m.bary_grad1(0), Vec3{2, 0, 0}) == doctest::Approx(1.0));
  CHECK(dot(m.bary_grad2(0), Vec3{2, 0, 0}) == doctest::Approx(0.0));
  CHECK(dot(m.bary_grad2(0), Vec3{0, 1, 0}) == doctest::Approx(1.0));
  CHECK(m.bounding_box().lo == Vec3{0, 0, 0});
  CHECK(m.bounding_box().hi == Vec3{2, 1, 0});
  // an isolated triangle has every edge and corner active
  CHECK(m.active_bits(0) == 0x3F);
  CHECK(m.coplanar_neighbours(0).empty());

  const TriMesh obtuse({{0, 0, 0}, {2, 0, 0}, {1, 0.2, 0}});
  CHECK(obtuse.obtuse_corner(0) == 2);
  // clockwise order flips the normal
  const TriMesh flipped({{0, 0, 0}, {0, 1, 0}, {2, 0, 0}});
  CHECK(flipped.normal(0) == Vec3{0, 0, -1});
}

TEST_CASE("active flags: flat square of 2 triangles") {
  const TriMesh m(mt::grid_corners(1, 1, 1.0, 0.0));
  REQUIRE(m.size() == 2);
  CHECK(m.node_count() == 4);
  // tri 0 = (0,0)(1,0)(1,1): boundary edges 0, 1 and its private corner 1
  CHECK(m.active_bits(0) == 0b010011);
  // tri 1 = (0,0)(1,1)(0,1): boundary edges 1, 2; corners 0 and 1 (shared, larger id), 2
  CHECK(m.active_bits(1) == 0b111110);
  CHECK(!m.edge_active(0, 2));  // the diagonal, on both
  CHECK(!m.edge_active(1, 0));
  REQUIRE(m.coplanar_neighbours(0).size() == 1);
  CHECK(m.coplanar_neighbours(0)[0] == 1);
  CHECK(m.are_coplanar_neighbours(1, 0));
}

TEST_CASE("active flags: flat square of 8 triangles") {
  const TriMesh m(mt::grid_corners(2, 2, 0.5, 0.0));
  REQUIRE(m.size() == 8);
  CHECK(m.node_count() == 9);
  for (const auto& [edge, c] : edge_census(m)) {
    // CAPTURE takes a reference in a lambda; clang 14 cannot capture structured bindings.
    const auto node_a = edge.first, node_b = edge.second;
    CAPTURE(node_a);
    CAPTURE(node_b);
    if (c.first == 1)
      CHECK(c.second == 1);  // boundary edge
    else
      CHECK(c.second == 0);  // every inner edge inactive on both faces
  }
  // only the 4 corners of the square have an active corner, on exactly one triangle
  int active_nodes = 0;
  for (int t = 0; t < m.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (m.corner_active(t, k)) {
        const Vec3& p = m.node(t, k);
        CHECK((p.x == 0.0 || p.x == 1.0));
        CHECK((p.y == 0.0 || p.y == 1.0));
        ++active_nodes;
      }
  CHECK(active_nodes == 4);
  // the centre node (1,1)·0.5 is shared by 6 triangles, all coplanar neighbours of each other
  // triangle 0 touches 1 (diagonal), 2 and 3 via (0.5, 0) and 3, 4, 6, 7 via the centre
  const auto nb = m.coplanar_neighbours(0);
  CHECK(std::vector<int>(nb.begin(), nb.end()) == std::vector<int>{1, 2, 3, 4, 6, 7});
  for (int t = 0; t < 8; ++t)
    for (int u : m.coplanar_neighbours(t)) CHECK(m.are_coplanar_neighbours(u, t));
}

TEST_CASE("active flags: folded mesh has the fold edge active on exactly one face") {
  const TriMesh m(mt::fold_corners());
  REQUIRE(m.size() == 4);
  // fold edge = edge 2 of triangle 1 and edge 2 of triangle 3: active on the larger id
  CHECK(!m.edge_active(1, 2));
  CHECK(m.edge_active(3, 2));
  // flat diagonals inactive on both faces
  CHECK(!m.edge_active(0, 2));
  CHECK(!m.edge_active(1, 0));
  CHECK(!m.edge_active(2, 2));
  CHECK(!m.edge_active(3, 0));
  // the fold end nodes: fold edge and floor/wall boundary edges are not collinear → one
  // active corner each; floor and wall are not coplanar
  const auto corners = corner_census(m);
  for (const auto& [node, n] : corners) CHECK(n <= 1);
  CHECK(!m.are_coplanar_neighbours(1, 3));
  CHECK(m.are_coplanar_neighbours(0, 1));
  CHECK(m.are_coplanar_neighbours(2, 3));
}

TEST_CASE("active flags: cube") {
  const TriMesh m(mt::cube_corners());
  REQUIRE(m.size() == 12);
  CHECK(m.node_count() == 8);
  int cube_edges = 0, diagonals = 0;
  for (const auto& [edge, c] : edge_census(m)) {
    REQUIRE(c.first == 2);
    if (c.second == 1)
      ++cube_edges;
    else if (c.second == 0)
      ++diagonals;
  }
  CHECK(cube_edges == 12);
  CHECK(diagonals == 6);
  const auto corners = corner_census(m);
  REQUIRE(corners.size() == 8);
  for (const auto& [node, n] : corners) CHECK(n == 1);
  // each face's two triangles are coplanar neighbours; opposite faces share no node
  for (int f = 0; f < 6; ++f) CHECK(m.are_coplanar_neighbours(2 * f, 2 * f + 1));
  CHECK(!m.are_coplanar_neighbours(0, 2));  // bottom vs top: parallel but no shared node
  CHECK(m.coplanar_neighbours(0).size() == 1);
}

TEST_CASE("node merging uses the precision") {
  std::vector<Vec3> c = mt::grid_corners(1, 1, 1.0, 0.0);
  c[3] = c[3] + Vec3{4e-9, -4e-9, 0};  // within 1e-8: same node
  CHECK(TriMesh(c).node_count() == 4);
  c[3] = c[0] + Vec3{2e-8, 0, 0};  // beyond: a separate node, the diagonal is no longer shared
  const TriMesh apart(c);
  CHECK(apart.node_count() == 5);
  CHECK(apart.edge_active(0, 2));
  CHECK(TriMesh(c, 1e-7).node_count() == 4);
}

TEST_CASE("moving: total translation and rotation from the originals") {
  TriMesh m(mt::grid_corners(2, 1, 0.5, 0.1));
  const Vec3 n0 = m.normal(0);
  m.place_translated({0.1, 0.2, 0.3});
  CHECK(m.node(1, 2) == m.node_orig(1, 2) + Vec3{0.1, 0.2, 0.3});
  CHECK(m.normal(0) == n0);
  CHECK(near(m.bounding_box().lo, {0.1, 0.2, 0.4}, 1e-15));
  CHECK(near(m.centroid(0), (m.node(0, 0) + m.node(0, 1) + m.node(0, 2)) / 3.0, 0));
  CHECK(m.max_displacement(m.nodes()) == 0.0);

  // quarter turn about the x axis through (0, 0, 0.1): z-normal becomes −y
  m.place_rotated({1, 0, 0}, {0, 0, 0.1}, std::numbers::pi / 2);
  CHECK(near(m.normal(0), {0, -1, 0}, 1e-15));
  CHECK(near(m.node(0, 2), {0.5, 0, 0.6}, 1e-15));  // (0.5, 0.5, 0.1) → (0.5, 0, 0.6)
  CHECK(near(m.edge_normal(0, 0), {0, 0, -1}, 1e-15));
  CHECK(m.bounding_box().hi.z == doctest::Approx(0.6));

  // back to a pure translation: orientation data must be the original again
  m.place_translated({0, 0, 0});
  CHECK(m.normal(0) == n0);
  CHECK(m.node(0, 2) == m.node_orig(0, 2));

  // 360 incremental 1° steps drift a little; the total placement does not
  TriMesh inc(mt::grid_corners(2, 1, 0.5, 0.1));
  for (int i = 0; i < 360; ++i)
    inc.incremental_rotate({0, 0, 1}, {0.3, 0.2, 0}, std::numbers::pi / 180);
  std::vector<Vec3> orig;
  for (int t = 0; t < inc.size(); ++t)
    for (int k = 0; k < 3; ++k) orig.push_back(inc.node_orig(t, k));
  CHECK(inc.max_displacement(orig) < 1e-13);
  inc.incremental_translate({1, 0, 0});
  CHECK(inc.max_displacement(orig) == doctest::Approx(1.0));
  inc.rebase();
  CHECK(inc.node_orig(0, 0) == inc.node(0, 0));
}

TEST_CASE("nodal velocity: rigid field and barycentric interpolation") {
  TriMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  m.add_rigid_velocity({1, 0, 0}, {0, 0, 2}, {0, 0, 0});  // v + ω × x
  CHECK(m.node_velocity(0, 0) == Vec3{1, 0, 0});
  CHECK(m.node_velocity(0, 1) == Vec3{1, 2, 0});
  CHECK(m.node_velocity(0, 2) == Vec3{-1, 0, 0});
  const double bary[3] = {0.5, 0.25, 0.25};
  // linear field: interpolation is exact at (0.25, 0.25, 0)
  CHECK(near(m.velocity_at(0, bary), Vec3{1, 0, 0} + cross(Vec3{0, 0, 2}, Vec3{0.25, 0.25, 0}),
             1e-15));
  m.zero_velocities();
  CHECK(m.node_velocity(0, 1) == Vec3{});
}

namespace {
// Corners with round-off in every sum: a 12 × 7 grid, shifted off the origin.
TriMesh odd_grid() {
  std::vector<Vec3> corners = mt::grid_corners(12, 7, 0.0123456789, 0.0407);
  for (Vec3& c : corners) c += Vec3{-0.0491, -0.0377, 0.0};
  return TriMesh(std::move(corners));
}
}  // namespace

TEST_CASE("deferred translation: the same bits as placing every corner") {
  TriMesh m = odd_grid();
  const Vec3 d1{1e-5, -3.3e-6, -2.7e-4}, d2{-7.1e-6, 2.2e-5, -1.93e-3};
  m.place_translated(d1);
  (void)m.face(3);  // one triangle placed at d1, the others still at the originals
  m.place_translated(d2);
  Vec3 lo = m.node_orig(0, 0) + d2, hi = lo;
  for (int t = 0; t < m.size(); ++t) {
    Vec3 n[3];
    for (int k = 0; k < 3; ++k) {
      n[k] = m.node_orig(t, k) + d2;
      CHECK(m.node(t, k) == n[k]);
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], n[k][d]);
        hi[d] = std::max(hi[d], n[k][d]);
      }
    }
    CHECK(m.face(t).n0 == n[0]);
    CHECK(m.centroid(t) == (n[0] + n[1] + n[2]) / 3.0);
  }
  CHECK(m.bounding_box().lo == lo);
  CHECK(m.bounding_box().hi == hi);
  const servodem::mesh::Box3 c = m.centroid_bound();
  for (int t = 0; t < m.size(); ++t)
    for (int d = 0; d < 3; ++d) {
      CHECK(c.lo[d] <= m.centroid(t)[d]);
      CHECK(m.centroid(t)[d] <= c.hi[d]);
    }
}

TEST_CASE("deferred translation: the rebuild trigger decides as the corner loop does") {
  TriMesh m = odd_grid();
  CHECK_FALSE(m.has_reference());
  m.record_reference();  // at the originals
  REQUIRE(m.has_reference());
  CHECK(m.reference_nodes().size() == 3 * static_cast<std::size_t>(m.size()));
  for (int step = 1; step <= 40; ++step) {
    m.place_translated({0.0, 0.0, -1e-5 * step});
    const double moved = m.max_displacement(m.reference_nodes());
    // Limits on both sides of the true largest displacement, and the value itself (the close
    // call, which needs the loop).
    for (const double limit : {0.5 * moved, moved, std::nextafter(moved, 0.0),
                               std::nextafter(moved, 1.0), 2.0 * moved, 1.7e-4})
      CHECK(m.moved_beyond(limit) == (moved > limit));
    if (step == 17) m.record_reference();  // a displacement reference from here on
  }
  // A reference taken before rebase() stays the nodes it was.
  const std::vector<Vec3> before = m.reference_nodes();
  m.rebase();
  CHECK(m.reference_nodes() == before);
}

TEST_CASE("uniform wall velocity: the bits of the per-corner field, zeros included") {
  TriMesh m = odd_grid();
  const Vec3 v1{0.25, -0.0, 0.0}, v2{-1e-3, 0.0, -0.0};
  const Vec3 omega{0.0, -0.0, 0.0}, centre{0.01, -0.02, 0.03};
  m.zero_velocities();
  m.add_rigid_velocity(v1, omega, centre);
  m.add_rigid_velocity(v2, omega, centre);
  const double bary[3] = {0.3, 0.45, 0.25};
  for (int t = 0; t < m.size(); ++t) {
    Vec3 e[3];
    for (int k = 0; k < 3; ++k) {
      e[k] = Vec3{};
      e[k] += v1 + cross(omega, m.node(t, k) - centre);
      e[k] += v2 + cross(omega, m.node(t, k) - centre);
      const Vec3 got = m.node_velocity(t, k);
      for (int d = 0; d < 3; ++d) {
        CHECK(got[d] == e[k][d]);
        CHECK(std::signbit(got[d]) == std::signbit(e[k][d]));
      }
    }
    const Vec3 want = bary[0] * e[0] + bary[1] * e[1] + bary[2] * e[2];
    CHECK(m.velocity_at(t, bary) == want);
  }
  // A rotation needs the corners: the field becomes per corner, with the same values so far.
  m.add_rigid_velocity(Vec3{}, {0.0, 0.0, 2.0}, centre);
  CHECK(m.node_velocity(0, 1) ==
        Vec3{} + (v1 + Vec3{}) + (v2 + Vec3{}) + cross(Vec3{0, 0, 2}, m.node(0, 1) - centre));
}

namespace {

// The edge data a mesh forms when asked, formed here from corners c (as the arrays that used to
// hold it were filled).
void check_edges_from(const TriMesh& m, int t, const Vec3 c[3]) {
  Vec3 cn = cross(c[1] - c[0], c[2] - c[1]);
  const Vec3 n = cn / norm(cn);
  CHECK(m.normal(t) == n);
  CHECK(m.area(t) == 0.5 * norm(cn));
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = c[(k + 1) % 3] - c[k];
    const double len = norm(e);
    CHECK(m.edge_len(t, k) == len);
    CHECK(m.edge_vec(t, k) == e / len);
    const Vec3 en = cross(e / len, n);
    CHECK(m.edge_normal(t, k) == en / norm(en));
  }
}

}  // namespace

TEST_CASE("memory: under 300 bytes a triangle at the originals and translated") {
  TriMesh m(mt::grid_corners(40, 40, 1e-3, 0.0));  // 3200 triangles
  const auto per_triangle = [&m] {
    return static_cast<double>(m.memory_bytes()) / static_cast<double>(m.size());
  };
  CHECK(per_triangle() < 300.0);
  m.record_reference();
  for (int step = 1; step <= 3; ++step) {
    m.place_translated({0.0, 0.0, -1e-5 * step});
    for (int t = 0; t < m.size(); ++t) (void)m.face(t);  // every triangle read
    CHECK_FALSE(m.moved_beyond(1.0));
  }
  CHECK(per_triangle() < 300.0);
  // A rotated mesh holds its current corners too.
  m.place_rotated({0, 0, 1}, {0, 0, 0}, 0.1);
  CHECK(per_triangle() < 300.0 + 72.0);
}

TEST_CASE("edge data formed when asked follows the corners the orientation came from") {
  TriMesh m = odd_grid();
  const int t = 3;
  Vec3 c[3];
  for (int k = 0; k < 3; ++k) c[k] = m.node_orig(t, k);
  check_edges_from(m, t, c);
  // A translation keeps the originals' orientation data, bit for bit.
  m.place_translated({1e-3, -2e-3, 5e-4});
  check_edges_from(m, t, c);
  // A rotation recomputes it from the rotated corners.
  m.place_rotated({0, 0, 1}, {0.01, 0, 0}, 0.3);
  for (int k = 0; k < 3; ++k) c[k] = m.node(t, k);
  check_edges_from(m, t, c);
  // An incremental translation moves the corners, not the orientation data.
  m.incremental_translate({0, 0, 1e-3});
  check_edges_from(m, t, c);
  CHECK(m.node(t, 0) == c[0] + Vec3{0, 0, 1e-3});
  // After rebase() the orientation data is still that of the rotated corners.
  m.rebase();
  check_edges_from(m, t, c);
}
