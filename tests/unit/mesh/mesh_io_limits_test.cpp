// Mesh files from CAD exports and from nowhere (issues 16 and 19): ASCII STL with `#` comment
// and blank lines before `solid` reads as ASCII (as in LIGGGHTS 3.8); a file is binary only
// when it cannot be ASCII; counts that claim more than the file holds are input errors with
// the file and line, not allocations; devices are refused.
#include <doctest/doctest.h>

#include <string>

#include "mesh/mesh_io.h"
#include "util/error.h"

using servodem::Error;
using servodem::ErrorKind;
using servodem::Vec3;
namespace sm = servodem::mesh;

namespace {

const std::string facets = R"(solid part
  facet normal 0 0 1
    outer loop
      vertex 0 0 0.1
      vertex 1 0 0.1
      vertex 0 1 0.1
    endloop
  endfacet
endsolid part
)";

std::string message_of(const std::string& vtk) {
  try {
    sm::parse_vtk(vtk, "big.vtk");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    return e.message();
  }
  return "";
}

}  // namespace

TEST_CASE("ASCII STL with comment and blank lines before 'solid' reads as ASCII") {
  for (const std::string& head :
       {std::string("# exported by SomeCAD 2024\n# units: m\n"), std::string("\n\n"),
        std::string("#\r\n\r\n# part 7\r\n"), std::string("   # indented comment\n\n")}) {
    CAPTURE(head);
    const auto soup = sm::parse_stl(head + facets, "cad.stl");
    REQUIRE(soup.size() == 1);
    CHECK(soup.corners[1] == Vec3{1, 0, 0.1});  // double precision: read as ASCII
  }
  // A comment after `solid` is still a mistake in the facet records.
  CHECK_THROWS_AS(sm::parse_stl("solid x\n# no\n" + facets.substr(11), "x.stl"), Error);
}

TEST_CASE("a file that starts as ASCII STL but does not parse as one is binary if it fits") {
  // 80-byte header starting with "solid", one triangle.
  std::string b = "solid binary header";
  b.resize(80, ' ');
  const std::uint32_t n = 1;
  b.append(reinterpret_cast<const char*>(&n), 4);
  const float rec[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  b.append(reinterpret_cast<const char*>(rec), sizeof rec);
  b.append(2, '\0');
  const auto soup = sm::parse_stl(b, "b.stl");
  REQUIRE(soup.size() == 1);
  CHECK(soup.corners[1] == Vec3{1, 0, 0});
  // Broken ASCII that does not fit the binary layout keeps its ASCII error.
  try {
    sm::parse_stl("# c\nsolid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n", "a.stl");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message() == "mesh file 'a.stl', line 5: expected a number for z, found 'zero'");
  }
}

TEST_CASE("VTK counts beyond what the file holds are input errors with the line") {
  const std::string head = "# vtk DataFile Version 2.0\ntitle\nASCII\nDATASET POLYDATA\n";
  CHECK(message_of(head + "POINTS 4000000000 float\n0 0 0\n") ==
        "mesh file 'big.vtk', line 5: point count 4000000000 is more than the file holds (3 "
        "numbers follow)");
  const std::string pts = "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  CHECK(message_of(head + pts + "POLYGONS 3000000000 4\n3 0 1 2\n").find("line 7: cell count") !=
        std::string::npos);
  CHECK(message_of(head + pts + "POLYGONS 1 4\n2000000000 0 1 2\n").find("line 8: cell size") !=
        std::string::npos);
  CHECK(message_of(head + pts +
                   "POLYGONS 2 3000000000\nOFFSETS vtktypeint64\n0 3\n"
                   "CONNECTIVITY vtktypeint64\n0 1 2\n")
            .find("connectivity size 3000000000 is more than the file holds") != std::string::npos);
  const std::string grid = "# vtk DataFile Version 2.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  CHECK(message_of(grid + pts + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 5000000000\n5\n")
            .find("cell type count 5000000000") != std::string::npos);
  CHECK(message_of(head + "POINTS -1 float\n").find("negative point count") != std::string::npos);
}

TEST_CASE("a device is not a mesh file") {
  try {
    sm::read_mesh_file("/dev/zero");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message() == "mesh file '/dev/zero' is not a regular file");
  }
}
