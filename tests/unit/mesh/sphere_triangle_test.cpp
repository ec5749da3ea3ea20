#include "mesh/sphere_triangle.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "mesh/tri_mesh.h"
#include "mesh_fixtures.h"

using servodem::Vec3;
using servodem::mesh::closest_point;
using servodem::mesh::near_triangle;
using servodem::mesh::TriangleContact;
using servodem::mesh::TriMesh;
namespace sm = servodem::mesh;
namespace mt = servodem::mesh::testing;

namespace {

struct Hit {
  int tri;
  TriangleContact c;
};

// All triangles reporting contact (distance ≤ cutoff), in id order.
std::vector<Hit> all_hits(const TriMesh& m, const Vec3& centre, double r, double cutoff = 0.0) {
  std::vector<Hit> hits;
  for (int t = 0; t < m.size(); ++t) {
    TriangleContact c{};
    if (closest_point(m, t, centre, r, c, cutoff)) hits.push_back({t, c});
  }
  return hits;
}

// The caller's flat-patch rule (§7.3): a face contact is not counted when a coplanar
// neighbour already holds a counted contact.
std::vector<Hit> counted(const TriMesh& m, const std::vector<Hit>& hits) {
  std::vector<Hit> kept;
  for (const Hit& h : hits) {
    bool skip = false;
    if (h.c.feature == sm::feature_face)
      for (const Hit& k : kept) skip = skip || m.are_coplanar_neighbours(h.tri, k.tri);
    if (!skip) kept.push_back(h);
  }
  return kept;
}

// Smallest reported distance over all triangles (only active features report).
double mesh_distance(const TriMesh& m, const Vec3& centre, double r) {
  double best = 1e300;
  for (int t = 0; t < m.size(); ++t) {
    TriangleContact c{};
    closest_point(m, t, centre, r, c, 1e9);
    best = std::min(best, c.distance);
  }
  return best;
}

}  // namespace

TEST_CASE("face, edge and corner contact on one triangle") {
  const TriMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  TriangleContact c{};
  SUBCASE("face, from above and below") {
    REQUIRE(closest_point(m, 0, {0.25, 0.25, 0.1}, 0.15, c));
    CHECK(c.feature == sm::feature_face);
    CHECK(c.distance == doctest::Approx(-0.05));
    CHECK(c.delta == Vec3{0, 0, -0.1});
    CHECK(c.bary[0] == doctest::Approx(0.5));
    CHECK(c.bary[1] == doctest::Approx(0.25));
    REQUIRE(closest_point(m, 0, {0.25, 0.25, -0.1}, 0.15, c));  // two-sided
    CHECK(c.delta.z == doctest::Approx(0.1));
    CHECK(!closest_point(m, 0, {0.25, 0.25, 0.2}, 0.15, c));
    CHECK(c.distance == doctest::Approx(0.05));
    CHECK(closest_point(m, 0, {0.25, 0.25, 0.2}, 0.15, c, 0.06));  // within the cutoff
  }
  SUBCASE("edge") {
    REQUIRE(closest_point(m, 0, {0.5, -0.1, 0.0}, 0.15, c));
    CHECK(c.feature == sm::feature_edge);
    CHECK(c.feature_index == 0);
    CHECK(c.distance == doctest::Approx(-0.05));
    CHECK(c.delta.x == doctest::Approx(0.0));
    CHECK(c.delta.y == doctest::Approx(0.1));
    CHECK(c.bary[0] == doctest::Approx(0.5));
    CHECK(c.bary[1] == doctest::Approx(0.5));
    CHECK(c.bary[2] == 0.0);
    REQUIRE(closest_point(m, 0, {0.6, 0.6, 0.1}, 0.2, c));  // hypotenuse
    CHECK(c.feature_index == 1);
    CHECK(c.distance == doctest::Approx(std::sqrt(0.02 + 0.01) - 0.2));
  }
  SUBCASE("corner, and an edge-region point beyond the edge end") {
    REQUIRE(closest_point(m, 0, {-0.1, -0.1, 0.0}, 0.2, c));
    CHECK(c.feature == sm::feature_corner);
    CHECK(c.feature_index == 0);
    CHECK(c.distance == doctest::Approx(std::sqrt(0.02) - 0.2));
    CHECK(c.bary[0] == 1.0);
    REQUIRE(closest_point(m, 0, {1.1, -0.05, 0.0}, 0.2, c));
    CHECK(c.feature == sm::feature_corner);
    CHECK(c.feature_index == 1);
  }
}

TEST_CASE("closest point equals an independent reference for random points") {
  // isolated triangles: every feature active, so the result must be the true closest point
  const std::vector<std::vector<Vec3>> shapes = {
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, 0}, {2, 0, 0.3}, {1, 0.15, 0.1}},  // obtuse at corner 2
      {{0.3, -1, 0.2}, {0.4, 0.5, -0.7}, {-1, 0.2, 0.4}}};
  mt::Lcg rng{12345};
  for (const auto& s : shapes) {
    const TriMesh m(s);
    for (int i = 0; i < 4000; ++i) {
      const Vec3 p{3 * rng.next() - 1, 3 * rng.next() - 1.2, 2 * rng.next() - 1};
      TriangleContact c{};
      closest_point(m, 0, p, 0.0, c, 1e9);
      const Vec3 ref = mt::reference_closest(p, s[0], s[1], s[2]) - p;
      CAPTURE(i);
      REQUIRE(norm(c.delta - ref) <= 1e-12);
      REQUIRE(c.distance == doctest::Approx(norm(ref)).epsilon(1e-12));
      // the weights reproduce the closest point
      const Vec3 q = c.bary[0] * s[0] + c.bary[1] * s[1] + c.bary[2] * s[2];
      REQUIRE(norm(q - (p + c.delta)) <= 1e-12);
    }
  }
}

TEST_CASE("sphere on a flat mesh of many triangles matches an infinite plane") {
  const double z0 = 0.1, h = 0.1, r = 0.05;
  const TriMesh m(mt::grid_corners(10, 10, h, z0));
  REQUIRE(m.size() == 200);
  const double cz = z0 + r - 1e-4;  // overlap 1e-4
  const double plane_distance = (cz - z0) - r;
  const std::vector<Vec3> spots = {{0.437, 0.261, cz},  // inside one triangle
                                   {3 * h, 0.261, cz},  // exactly on a shared cell edge
                                   {0.437, 4 * h, cz},  // on a shared horizontal edge
                                   {0.25, 0.25, cz},    // on a diagonal
                                   {3 * h, 4 * h, cz},  // exactly on a shared corner (6 triangles)
                                   {0.5 * h, 0.5 * h, cz}};
  for (const Vec3& p : spots) {
    CAPTURE(p.x);
    CAPTURE(p.y);
    const auto hits = all_hits(m, p, r);
    REQUIRE(!hits.empty());
    for (const Hit& hh : hits) {
      CHECK(hh.c.feature == sm::feature_face);
      CHECK(hh.c.distance == plane_distance);  // exact, not just 1e-12
      CHECK(hh.c.delta == Vec3{0, 0, z0 - cz});
    }
    CHECK(counted(m, hits).size() == 1);
  }
  // below the mesh: same from the other side
  const auto below = all_hits(m, {3 * h, 4 * h, z0 - r + 1e-4}, r);
  REQUIRE(!below.empty());
  CHECK(below[0].c.distance == doctest::Approx(-1e-4).epsilon(1e-9));
  CHECK(counted(m, below).size() == 1);
}

TEST_CASE("tilted flat mesh matches the tilted plane to 1e-12 relative") {
  std::vector<Vec3> c = mt::grid_corners(8, 8, 0.125, 0.0);
  const Vec3 axis = Vec3{1, 2, 0.5} / norm(Vec3{1, 2, 0.5});
  const Vec3 origin{0.2, -0.1, 0.3};
  for (Vec3& p : c) p = sm::rotate_point(p, axis, origin, 0.7);
  const TriMesh m(c);
  const Vec3 n = sm::rotate_point(Vec3{0, 0, 1}, axis, Vec3{}, 0.7);
  const Vec3 p0 = sm::rotate_point(Vec3{}, axis, origin, 0.7);
  const double r = 0.04, overlap = 3e-4;
  const std::vector<Vec3> in_plane = {{0.31, 0.77, 0}, {0.375, 0.6, 0}, {0.5, 0.625, 0}};
  for (const Vec3& q : in_plane) {
    const Vec3 centre = sm::rotate_point(q, axis, origin, 0.7) + (r - overlap) * n;
    const double ref = dot(centre - p0, n) - r;
    const auto hits = all_hits(m, centre, r);
    REQUIRE(!hits.empty());
    for (const Hit& hh : hits) {
      CHECK(std::abs(hh.c.distance - ref) <= 1e-12 * std::abs(ref));
      CHECK(norm(hh.c.delta + (r - overlap) * n) <= 1e-12 * (r - overlap));
    }
    CHECK(counted(m, hits).size() == 1);
  }
}

TEST_CASE("rolling across edges and corners of a flat mesh: no jump") {
  const TriMesh m(mt::grid_corners(6, 6, 1.0 / 6, 0.0));
  const double r = 0.05, cz = 0.049;
  double prev = 0;
  for (int i = 0; i <= 2000; ++i) {
    // diagonal-ish path through edges, diagonals and shared corners
    const double s = 0.1 + 0.8 * i / 2000.0;
    const Vec3 p{s, 0.2 + 0.6 * (s - 0.1) / 0.8 * 0.5, cz};
    const auto hits = counted(m, all_hits(m, p, r));
    REQUIRE(hits.size() == 1);
    if (i > 0) CHECK(hits[0].c.distance == prev);
    prev = hits[0].c.distance;
  }
  // along a grid line: over shared edges and through shared corners exactly
  const double h = 1.0 / 6;
  for (int i = 0; i <= 600; ++i) {
    const Vec3 p{h * (0.5 + 4.0 * i / 600.0), 2 * h, cz};
    const auto hits = counted(m, all_hits(m, p, r));
    REQUIRE(hits.size() == 1);
    CHECK(hits[0].c.distance == prev);
  }
}

TEST_CASE("mesh distance equals the true distance: cube, fold and flat grid") {
  // Active flags may drop features, but never the globally closest one.
  const std::vector<TriMesh> meshes = {TriMesh(mt::cube_corners()), TriMesh(mt::fold_corners()),
                                       TriMesh(mt::grid_corners(4, 3, 0.25, 0.0))};
  mt::Lcg rng{777};
  for (const TriMesh& m : meshes) {
    for (int i = 0; i < 3000; ++i) {
      const Vec3 p{2 * rng.next() - 0.5, 2 * rng.next() - 0.5, 2 * rng.next() - 0.5};
      CAPTURE(i);
      CAPTURE(p.x);
      CAPTURE(p.y);
      CAPTURE(p.z);
      const double ref = mt::reference_distance(m, p);
      REQUIRE(mesh_distance(m, p, 0.0) == doctest::Approx(ref).epsilon(1e-9));
    }
  }
}

TEST_CASE("rolling over a cube edge: distance continuous") {
  const TriMesh m(mt::cube_corners());
  const double r = 0.1;
  double prev = mesh_distance(m, {0.5, 0.5, 1.09}, r);
  for (int i = 1; i <= 4000; ++i) {
    // quarter circle around the edge x = 1, z = 1 and on down the side
    const double a = std::numbers::pi / 2 * i / 4000.0;
    const Vec3 p{0.5 + 0.5 * i / 4000.0 + 0.09 * std::sin(a), 0.5, 1 + 0.09 * std::cos(a)};
    const double d = mesh_distance(m, p, r);
    CHECK(std::abs(d - prev) < 1e-3);
    prev = d;
  }
}

TEST_CASE("concave fold: both faces report contact") {
  const TriMesh m(mt::fold_corners());
  const auto hits = all_hits(m, {0.3, 0.5, 0.3}, 0.35);
  std::vector<int> tris;
  for (const Hit& h : hits) {
    CHECK(h.c.feature == sm::feature_face);
    CHECK(h.c.distance == doctest::Approx(-0.05));
    tris.push_back(h.tri);
  }
  CHECK(tris == std::vector<int>{1, 3});  // floor and wall, counted once each
  CHECK(counted(m, hits).size() == 2);
}

TEST_CASE("inactive features report no contact") {
  const TriMesh m(mt::grid_corners(1, 1, 1.0, 0.0));
  TriangleContact c{};
  // projection outside triangle 0 beyond its inactive diagonal: belongs to triangle 1's face
  REQUIRE(!closest_point(m, 0, {0.2, 0.6, 0.01}, 0.1, c));
  CHECK(c.distance == sm::no_contact_distance);
  REQUIRE(closest_point(m, 1, {0.2, 0.6, 0.01}, 0.1, c));
  CHECK(c.feature == sm::feature_face);
  // corner (0,0) is active on triangle 1 only
  CHECK(!closest_point(m, 0, {-0.03, -0.03, 0.0}, 0.1, c));
  REQUIRE(closest_point(m, 1, {-0.03, -0.03, 0.0}, 0.1, c));
  CHECK(c.feature == sm::feature_corner);
}

TEST_CASE("near_triangle: plane and edge reach") {
  const TriMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  CHECK(near_triangle(m, 0, {0.2, 0.2, 0.09}, 0.1));
  CHECK(!near_triangle(m, 0, {0.2, 0.2, 0.11}, 0.1));
  CHECK(!near_triangle(m, 0, {0.2, 0.2, -0.11}, 0.1));
  CHECK(near_triangle(m, 0, {0.5, -0.09, 0}, 0.1));
  CHECK(!near_triangle(m, 0, {0.5, -0.11, 0}, 0.1));
  CHECK(!near_triangle(m, 0, {0.6, 0.6, 0}, 0.1));  // 0.1414 outside the hypotenuse
  CHECK(near_triangle(m, 0, {0.6, 0.6, 0}, 0.15));
}
