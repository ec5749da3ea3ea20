#include "mesh/mesh_io.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "util/error.h"

using servodem::Error;
using servodem::ErrorKind;
using servodem::Vec3;
namespace sm = servodem::mesh;

namespace {

std::string data(const std::string& name) {
  return std::string(SERVODEM_TEST_DATA) + "/mesh/" + name;
}

// The Error a callable throws (kind and message), or a failed check if it does not throw.
template <class F>
Error error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  FAIL("no servodem::Error thrown");
  return Error(ErrorKind::runtime, "");
}

bool near(const Vec3& a, const Vec3& b, double tol) { return norm(a - b) <= tol; }

}  // namespace

TEST_CASE("ASCII STL: positions in double precision, normals from the vertex order") {
  const auto soup = sm::read_mesh_file(data("square_ascii.stl"));
  REQUIRE(soup.size() == 2);
  CHECK(soup.corners[1] == Vec3{1, 0, 0.1});  // 0.1 stays 0.1, not float's 0.100000001
  CHECK(soup.corners[5] == Vec3{0, 1, 0.1});
  const auto built = sm::build_mesh(soup);
  CHECK(built.warnings.empty());
  CHECK(built.mesh.normal(0) == Vec3{0, 0, 1});  // the file says 0 0 -1
  CHECK(built.mesh.source == data("square_ascii.stl"));
  CHECK(built.mesh.file_index(1) == 2);
}

TEST_CASE("binary STL, even with a header that starts with 'solid'") {
  const auto soup = sm::read_mesh_file(data("square_binary.stl"));
  REQUIRE(soup.size() == 2);
  CHECK(soup.corners[2] == Vec3{1, 1, double(0.1f)});  // binary STL holds floats
  CHECK(sm::build_mesh(soup).mesh.normal(1) == Vec3{0, 0, 1});
}

TEST_CASE("OBJ: polygons fan triangulated, v/t/n and negative references") {
  const auto soup = sm::read_mesh_file(data("quad.obj"));
  REQUIRE(soup.size() == 3);
  CHECK(soup.corners[0] == Vec3{0, 0, 0});
  CHECK(soup.corners[4] == Vec3{2, 1, 0});
  CHECK(soup.corners[5] == Vec3{0, 1, 0});
  CHECK(soup.corners[8] == Vec3{0, 0, 1});  // -1 = the last vertex so far
}

TEST_CASE("legacy VTK: POLYDATA and UNSTRUCTURED_GRID") {
  const auto poly = sm::read_mesh_file(data("square_polydata.vtk"));
  REQUIRE(poly.size() == 2);
  CHECK(poly.corners[4] == Vec3{1, 1, 0});
  CHECK(poly.warnings.empty());
  const auto grid = sm::read_mesh_file(data("square_ugrid.vtk"));
  REQUIRE(grid.size() == 2);
  CHECK(grid.corners[5] == Vec3{0, 1, 0});
  REQUIRE(grid.warnings.size() == 1);
  CHECK(grid.warnings[0] == "mesh file '" + data("square_ugrid.vtk") +
                                "': 1 cell(s) that are not triangles or polygons were ignored");
  // VTK 5.1 layout with OFFSETS / CONNECTIVITY
  const auto v51 = sm::parse_vtk(
      "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 1 1 0 "
      "0 1 0\nPOLYGONS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n",
      "v51.vtk");
  REQUIRE(v51.size() == 2);  // one quad → two triangles
  CHECK(v51.corners[5] == Vec3{0, 1, 0});
}

TEST_CASE("other formats through assimp: OFF") {
  const auto soup = sm::read_mesh_file(data("tetra.off"));
  REQUIRE(soup.size() == 4);
  const auto built = sm::build_mesh(soup);
  CHECK(built.mesh.node_count() == 4);
  // closed tetrahedron: each edge shared by two non-coplanar faces, active on one
  int active = 0;
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) active += built.mesh.edge_active(t, k);
  CHECK(active == 6);
}

TEST_CASE("transforms in the order written") {
  auto soup = sm::read_mesh_file(data("square_ascii.stl"));
  sm::scale_soup(soup, 2.0);               // (1,0,0.1) → (2,0,0.2)
  sm::move_soup(soup, {1, 0, 0});          // → (3,0,0.2)
  sm::rotate_soup(soup, {0, 0, 5}, 90.0);  // about z: → (0,3,0.2)
  CHECK(near(soup.corners[1], {0, 3, 0.2}, 1e-15));
  CHECK(near(soup.corners[0], {0, 1, 0.2}, 1e-15));  // origin → (1,0,0.2) → (0,1,0.2)

  auto other = sm::read_mesh_file(data("square_ascii.stl"));
  sm::rotate_soup(other, {0, 0, 1}, 90.0);  // rotate first, then move: a different place
  sm::move_soup(other, {1, 0, 0});
  CHECK(near(other.corners[1], {1, 1, 0.1}, 1e-15));

  auto tilt = sm::read_mesh_file(data("square_ascii.stl"));
  sm::rotate_soup(tilt, {1, 0, 0}, 30.0);
  const double a = std::numbers::pi / 6;
  CHECK(near(tilt.corners[2], {1, std::cos(a) - 0.1 * std::sin(a), std::sin(a) + 0.1 * std::cos(a)},
             1e-15));
  const Error e = error_of([&] { sm::rotate_soup(tilt, {0, 0, 1e-6}, 10.0); });
  CHECK(e.kind() == ErrorKind::setup);
  CHECK(e.message() == "illegal magnitude of rotation axis");
}

TEST_CASE("duplicate triangles: error, or removed with a warning when healing") {
  const std::string f = data("duplicate.stl");
  const auto soup = sm::read_mesh_file(f);
  REQUIRE(soup.size() == 3);
  const Error e = error_of([&] { sm::build_mesh(soup); });
  CHECK(e.kind() == ErrorKind::setup);
  CHECK(e.message() == "mesh file '" + f +
                           "': triangle 3 is a duplicate of triangle 1; use 'heal "
                           "auto_remove_duplicates' to remove it");
  sm::MeshBuildOptions heal;
  heal.heal = true;
  const auto built = sm::build_mesh(soup, heal);
  CHECK(built.mesh.size() == 2);
  REQUIRE(built.warnings.size() == 1);
  CHECK(built.warnings[0] ==
        "mesh file '" + f + "': removed triangle 3, a duplicate of triangle 1");
}

TEST_CASE("degenerate triangles: error naming the file and triangle") {
  const std::string f = data("degenerate.stl");
  const auto soup = sm::read_mesh_file(f);
  const Error e = error_of([&] { sm::build_mesh(soup); });
  CHECK(e.kind() == ErrorKind::setup);
  CHECK(e.message() == "mesh file '" + f +
                           "': triangle 2 is degenerate: edge 1 is 0 m long, shorter than the "
                           "precision 1e-08 m; use 'heal auto_remove_duplicates' to remove it");
  sm::MeshBuildOptions heal;
  heal.heal = true;
  const auto built = sm::build_mesh(soup, heal);
  CHECK(built.mesh.size() == 2);
  CHECK(built.mesh.file_index(1) == 3);  // ids renumbered, file numbers kept for messages
  REQUIRE(built.warnings.size() == 1);
  CHECK(built.warnings[0] == "mesh file '" + f +
                                 "': removed degenerate triangle 2 (edge 1 is 0 m long, shorter "
                                 "than the precision 1e-08 m)");

  sm::TriangleSoup flat{"flat.stl", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}};
  CHECK(error_of([&] { sm::build_mesh(flat); }).message() ==
        "mesh file 'flat.stl': triangle 1 is degenerate: its area is zero (height below the "
        "precision 1e-08 m); use 'heal auto_remove_duplicates' to remove it");
}

TEST_CASE("sliver triangle below the curvature angle") {
  sm::TriangleSoup sliver{"sliver.stl", {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-3, 0}}, {}};
  sm::MeshBuildOptions o;
  o.curvature_cos = std::cos(1.0 * std::numbers::pi / 180);  // 1°
  const Error e = error_of([&] { sm::build_mesh(sliver, o); });
  CHECK(
      e.message().starts_with("mesh file 'sliver.stl': triangle 1 has an angle of 0.114591° at "
                              "corner 1, below the curvature angle 1°"));
  o.curvature_tolerant = true;
  const auto built = sm::build_mesh(sliver, o);
  CHECK(built.warnings.size() == 1);
  CHECK(built.mesh.size() == 1);
}

TEST_CASE("file errors name the file") {
  Error e = error_of([] { sm::read_mesh_file("no/such/mesh.stl"); });
  CHECK(e.kind() == ErrorKind::io);
  CHECK(e.message() == "mesh file 'no/such/mesh.stl' not found");

  e = error_of([] { sm::read_mesh_file(data("empty.stl")); });
  CHECK(e.kind() == ErrorKind::io);
  CHECK(e.message() == "mesh file '" + data("empty.stl") + "' contains no triangles");

  e = error_of([] { sm::read_mesh_file(data("broken.stl")); });
  CHECK(e.kind() == ErrorKind::io);
  CHECK(e.message() ==
        "mesh file '" + data("broken.stl") + "', line 5: expected a number for z, found 'zero'");

  e = error_of([] { sm::read_mesh_file(data("")); });
  CHECK(e.message() == "mesh file '" + data("") + "' is a directory");

  e = error_of([] { sm::parse_stl(std::string(100, 'x'), "junk.stl"); });
  CHECK(e.message() ==
        "mesh file 'junk.stl': binary STL announces 2021161080 triangles but "
        "holds only 100 bytes");

  e = error_of([] { sm::parse_vtk("# vtk DataFile Version 2.0\nt\nBINARY\n", "b.vtk"); });
  CHECK(e.message() == "mesh file 'b.vtk', line 3: binary VTK is not supported; use ASCII");

  e = error_of([] { sm::parse_obj("v 0 0 0\nf 1 2 3\n", "bad.obj"); });
  CHECK(e.message() == "mesh file 'bad.obj', line 2: vertex 2 does not exist (1 defined so far)");

  e = error_of([] { sm::parse_with_assimp("not a mesh", "ply", "x.ply"); });
  CHECK(e.kind() == ErrorKind::io);
  CHECK(e.message().starts_with("mesh file 'x.ply': cannot read it: "));
}
