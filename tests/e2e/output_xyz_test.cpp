// dump xyz (the XYZ layout LIGGGHTS 3.8 writes, sorted by id), dump stl (3.8's other name of
// mesh/stl) and dump mesh/vtk's `output face|interpolate`, on a small script of our own.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"

namespace {

// Three spheres created out of id order's spatial order; a two-triangle floor.
const std::string scene = R"(atom_style granular
atom_modify map array
boundary f f f
newton off
units si
region box block -0.05 0.05 -0.05 0.05 0 0.1 units box
create_box 2 box
create_atoms 2 single 0.03 0.02 0.06
create_atoms 1 single -0.01 0.0 0.07
create_atoms 1 single -0.03 0.01 0.05
set group all diameter 0.004 density 2500
fix m1 all property/global youngsModulus peratomtype 5e6 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.8 0.8 0.8 0.8
fix m4 all property/global coefficientFriction peratomtypepair 2 0.4 0.4 0.4 0.4
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix floor all mesh/surface file floor.stl type 1
fix wall all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor
fix integr all nve/sphere
)";

const char* floor_stl = R"(solid floor
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0.01
vertex 0.05 -0.05 0.01
vertex 0.05 0.05 0.01
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0.01
vertex 0.05 0.05 0.01
vertex -0.05 0.05 0.01
endloop
endfacet
endsolid floor
)";

}  // namespace

TEST_CASE("dump xyz: count, timestep line, then type x y z by id, as LIGGGHTS 3.8 writes") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  dir.write("in.x", scene + R"(dump a all xyz 5 post/a*.xyz
dump b all xyz 5 post/all.xyz
run 5
)");
  const auto r = e2e::run(dir, {"-in", "in.x"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(dir.read("post/a0.xyz") ==
        "3\nAtoms. Timestep: 0\n2 0.03 0.02 0.06\n1 -0.01 0 0.07\n1 -0.03 0.01 0.05\n");
  CHECK(dir.read("post/all.xyz") == dir.read("post/a0.xyz") + dir.read("post/a5.xyz"));
}

TEST_CASE("dump xyz follows dump_modify sort off and takes no fields") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  dir.write("in.x", scene + "dump a all xyz 5 a.xyz id\n");
  const auto r = e2e::run(dir, {"-in", "in.x"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("in.x:22:24: error: dump xyz takes no fields after the file name, got 'id'") !=
        std::string::npos);
  dir.write("in.y", scene + "dump a all xyz 5 a.xyz\ndump_modify a sort off\nrun 0\n");
  const auto ok = e2e::run(dir, {"-in", "in.y"});
  REQUIRE_MESSAGE(ok.exit_code == 0, ok.err);
  CHECK(dir.read("a.xyz").substr(0, 3) == "3\nA");
}

TEST_CASE("dump stl is mesh/stl, and mesh/vtk output interpolate writes point data") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  dir.write("in.m", scene + R"(dump s all stl 5 post/s*.stl
dump t all mesh/stl 5 post/t*.stl
dump f all mesh/vtk 5 post/f*.vtk output face area id
dump i all mesh/vtk 5 post/i*.vtk output interpolate area id floor
run 5
)");
  const auto r = e2e::run(dir, {"-in", "in.m"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(dir.read("post/s5.stl") == dir.read("post/t5.stl"));
  const std::string face = dir.read("post/f5.vtk"), point = dir.read("post/i5.vtk");
  CHECK(face.find("CELL_DATA 2\nSCALARS meshid double 1\nLOOKUP_TABLE default\n0\n1\n") !=
        std::string::npos);
  CHECK(point.find("POINT_DATA 6\nSCALARS meshid double 1\nLOOKUP_TABLE default\n0\n0\n0\n1\n1\n"
                   "1\n") != std::string::npos);
  dir.write("in.bad", scene + "dump i all mesh/vtk 5 post/i*.vtk output faces area\n");
  const auto bad = e2e::run(dir, {"-in", "in.bad"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("expected face or interpolate") != std::string::npos);
}

TEST_CASE("dump_modify element names the types in dump xyz") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  dir.write("in.x", scene + "dump a all xyz 5 a.xyz\ndump_modify a element Glass Steel\nrun 0\n");
  const auto r = e2e::run(dir, {"-in", "in.x"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(dir.read("a.xyz") ==
        "3\nAtoms. Timestep: 0\nSteel 0.03 0.02 0.06\nGlass -0.01 0 0.07\n"
        "Glass -0.03 0.01 0.05\n");
  dir.write("in.few", scene + "dump a all xyz 5 a.xyz\ndump_modify a element Glass\n");
  const auto few = e2e::run(dir, {"-in", "in.few"});
  CHECK(few.exit_code == 2);
  CHECK(few.err.find("expected an element name for atom type 2 of 2") != std::string::npos);
  dir.write("in.custom", scene + "dump a all custom 5 a.txt id type\ndump_modify a element A B\n");
  const auto custom = e2e::run(dir, {"-in", "in.custom"});
  CHECK(custom.exit_code == 2);
  CHECK(custom.err.find("dump_modify element applies to dump xyz, not custom") !=
        std::string::npos);
}
