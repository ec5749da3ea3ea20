#include "mesh/mesh_export.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/tri_mesh.h"
#include "mesh_fixtures.h"
#include "util/error.h"

using servodem::Vec3;
namespace sm = servodem::mesh;
namespace mt = servodem::mesh::testing;

namespace {

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / "servodem_mesh_test";
  std::filesystem::create_directories(d);
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Not inlined on purpose: written inline in the loop below, GCC 12.2 at -O2/-O3 dropped the
// float rounding of x and y (SLP vectorizer), and the check compared unrounded values.
[[gnu::noinline]] double float_rounded(double v) {
  return static_cast<double>(static_cast<float>(v));
}

sm::TriMesh tilted_grid() {
  std::vector<Vec3> c = mt::grid_corners(3, 2, 0.1, 0.05);
  for (Vec3& p : c) p = sm::rotate_point(p, Vec3{0.6, 0, 0.8}, {0.01, 0.02, 0.03}, 0.3);
  return sm::TriMesh(c);
}

}  // namespace

TEST_CASE("ASCII STL layout and exact round trip") {
  const sm::TriMesh one({{0, 0, 0}, {1, 0, 0}, {0, 0.5, 0}});
  const sm::TriMesh* list1[] = {&one};
  std::ostringstream os;
  sm::write_stl_ascii(os, list1);
  CHECK(os.str() ==
        "solid LIGGGHTS_STL_EXPORT\n"
        "  facet normal 0 0 1\n"
        "    outer loop\n"
        "      vertex 0 0 0\n"
        "      vertex 1 0 0\n"
        "      vertex 0 0.5 0\n"
        "    endloop\n"
        "  endfacet\n"
        "endsolid LIGGGHTS_STL_EXPORT\n");

  const sm::TriMesh a = tilted_grid(), b(mt::cube_corners());
  const sm::TriMesh* list[] = {&a, &b};
  const auto path = temp_dir() / "roundtrip.stl";
  sm::write_stl_file(path.string(), list);
  const auto back = sm::read_mesh_file(path.string());
  REQUIRE(back.size() == a.size() + b.size());
  for (int t = 0; t < a.size(); ++t)
    for (int k = 0; k < 3; ++k) REQUIRE(back.corners[3 * t + k] == a.node(t, k));  // bit exact
  for (int t = 0; t < b.size(); ++t)
    for (int k = 0; k < 3; ++k) REQUIRE(back.corners[3 * (a.size() + t) + k] == b.node(t, k));
  // and assimp reads our ASCII export too
  const auto via_assimp = sm::parse_with_assimp(slurp(path), "stl", path.string());
  CHECK(via_assimp.size() == back.size());
}

TEST_CASE("binary STL through assimp, read back by both readers") {
  const sm::TriMesh a = tilted_grid();
  const sm::TriMesh* list[] = {&a};
  const auto path = temp_dir() / "roundtrip_binary.stl";
  sm::write_stl_file(path.string(), list, sm::StlFormat::binary);
  const std::string bytes = slurp(path);
  CHECK(bytes.size() == 84 + 50 * static_cast<std::size_t>(a.size()));
  for (const auto& back :
       {sm::parse_stl(bytes, "b.stl"), sm::parse_with_assimp(bytes, "stl", "b.stl")}) {
    REQUIRE(back.size() == a.size());
    for (int t = 0; t < a.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = a.node(t, k);
        const Vec3 q = back.corners[3 * t + k];
        REQUIRE(q == Vec3{float_rounded(p.x), float_rounded(p.y), float_rounded(p.z)});
      }
  }
}

TEST_CASE("legacy VTK with per-triangle data") {
  const sm::TriMesh m(mt::grid_corners(1, 1, 1.0, 0.0));
  const sm::TriMesh* list[] = {&m};
  const double stress[] = {10.5, -2};
  const double id[] = {0, 1};
  const Vec3 vel[] = {{1, 0, 0}, {0, 0.25, 0}};
  const sm::CellScalars scalars[] = {{"normal_stress_average", stress}, {"id", id}};
  const sm::CellVectors vectors[] = {{"v", vel}};
  std::ostringstream os;
  sm::write_vtk_ascii(os, list, scalars, vectors);
  CHECK(os.str() ==
        "# vtk DataFile Version 2.0\n"
        "servodem mesh/VTK export\n"
        "ASCII\n"
        "DATASET UNSTRUCTURED_GRID\n"
        "POINTS 6 double\n"
        "0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n"
        "CELLS 2 8\n"
        "3 0 1 2\n3 3 4 5\n"
        "CELL_TYPES 2\n5\n5\n"
        "CELL_DATA 2\n"
        "SCALARS normal_stress_average double 1\nLOOKUP_TABLE default\n10.5\n-2\n"
        "SCALARS id double 1\nLOOKUP_TABLE default\n0\n1\n"
        "VECTORS v double\n1 0 0\n0 0.25 0\n");
  // our own VTK reader accepts it
  const auto back = sm::parse_vtk(os.str(), "out.vtk");
  REQUIRE(back.size() == 2);
  CHECK(back.corners[5] == Vec3{0, 1, 0});

  const double short_field[] = {1};
  const sm::CellScalars bad[] = {{"x", short_field}};
  std::ostringstream sink;
  CHECK_THROWS_AS(sm::write_vtk_ascii(sink, list, bad), std::invalid_argument);

  const auto path = temp_dir() / "mesh.vtk";
  sm::write_vtk_file(path.string(), list, scalars, vectors);
  CHECK(slurp(path) == os.str());
  try {
    sm::write_vtk_file("/nonexistent_dir/x.vtk", list);
    FAIL("no error");
  } catch (const servodem::Error& e) {
    CHECK(e.kind() == servodem::ErrorKind::io);
    CHECK(e.message().rfind("cannot write mesh file '/nonexistent_dir/x.vtk': ", 0) == 0);
    CHECK(e.message().find("No such file or directory") != std::string::npos);
  }
}

TEST_CASE("legacy VTK point data: each triangle's value on its three corners") {
  const sm::TriMesh m(mt::grid_corners(1, 1, 1.0, 0.0));
  const sm::TriMesh* list[] = {&m};
  const double area[] = {0.5, 0.25};
  const Vec3 vel[] = {{1, 0, 0}, {0, 0.25, 0}};
  const sm::CellScalars scalars[] = {{"area", area}};
  const sm::CellVectors vectors[] = {{"v", vel}};
  std::ostringstream os;
  sm::write_vtk_ascii(os, list, scalars, vectors, "t", sm::VtkData::points);
  const std::string s = os.str();
  const auto data = s.find("POINT_DATA 6\n");
  REQUIRE(data != std::string::npos);
  CHECK(s.find("CELL_DATA") == std::string::npos);
  CHECK(s.substr(data) ==
        "POINT_DATA 6\n"
        "SCALARS area double 1\nLOOKUP_TABLE default\n0.5\n0.5\n0.5\n0.25\n0.25\n0.25\n"
        "VECTORS v double\n1 0 0\n1 0 0\n1 0 0\n0 0.25 0\n0 0.25 0\n0 0.25 0\n");
  // The geometry is the face output's.
  std::ostringstream faces;
  sm::write_vtk_ascii(faces, list, scalars, vectors, "t");
  CHECK(faces.str().substr(0, faces.str().find("CELL_DATA")) == s.substr(0, data));
}
