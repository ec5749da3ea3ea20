// Output files go where the script says and nowhere else (issue 10): a script that writes a
// log, print and fix print files, three kinds of dump, the thermo table, periodic and explicit
// restart files and a data file, all under out/, leaves exactly those files and no stray or
// temporary file in the working directory.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const char* plate_stl = R"(solid plate
  facet normal 0 0 1
    outer loop
      vertex -0.02 -0.02 0.05
      vertex 0.02 -0.02 0.05
      vertex 0.02 0.02 0.05
    endloop
  endfacet
endsolid plate
)";

const std::string script = R"X(units si
atom_style granular
atom_modify map array
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
create_atoms 1 single 0.0 0.0 0.01
create_atoms 1 single 0.005 0.0 0.02
set group all diameter 0.004 density 2500
)X" + scenes::contact_block() +
                           R"X(timestep 1e-5
fix grav all gravity 9.81 vector 0 0 -1
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix lid all mesh/surface file plate.stl type 1
fix integr all nve/sphere
dump d1 all custom 10 out/dump/d.*.txt id x y z
dump d2 all custom/vtk 10 out/vtk/p_*.vtk id type radius
dump d3 all mesh/stl 20 out/mesh/lid*.stl lid
print "first" file out/print.txt
print "second" append out/print.txt
fix pr all print 10 "step $(step)" file out/fixprint.txt screen no
thermo_log out/thermo.csv
restart 10 out/a.rst out/b.rst
thermo 10
run 20
write_restart out/final.*
write_data out/state.data
log out/second.log
run 10
)X";

std::set<std::string> files_under(const std::filesystem::path& root) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (!e.is_directory()) out.insert(std::filesystem::relative(e.path(), root).string());
  return out;
}

}  // namespace

TEST_CASE("every output file is where the script says, and there is no other") {
  e2e::TempDir dir;
  dir.write("plate.stl", plate_stl);
  dir.write("in.paths", script);
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.paths", "-log", "main.log"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const std::set<std::string> expected{
      // the test harness's and the script's own files
      ".stdin", ".stdout", ".stderr", "in.paths", "plate.stl",
      // -log, then `log`
      "main.log", "out/second.log",
      // dump custom every 10 of 30 steps, custom/vtk with its time-series index and box
      // outlines, mesh/stl every 20
      "out/dump/d.0.txt", "out/dump/d.10.txt", "out/dump/d.20.txt", "out/dump/d.30.txt",
      "out/vtk/p_0.vtk", "out/vtk/p_10.vtk", "out/vtk/p_20.vtk", "out/vtk/p_30.vtk",
      "out/vtk/p.vtk.series", "out/vtk/p_boundingBox_0.vtk", "out/vtk/p_boundingBox_10.vtk",
      "out/vtk/p_boundingBox_20.vtk", "out/vtk/p_boundingBox_30.vtk",  // as LIGGGHTS writes them
      "out/mesh/lid0.stl", "out/mesh/lid20.stl",
      // print, fix print, thermo_log
      "out/print.txt", "out/fixprint.txt", "out/thermo.csv",
      // restart 10 with two names in turn (steps 10, 20, 30), write_restart, write_data
      "out/a.rst", "out/b.rst", "out/final.20", "out/state.data"};
  CHECK(files_under(dir.path()) == expected);
  CHECK(dir.read("out/print.txt") == "first\nsecond\n");
  CHECK(dir.read("out/second.log").find("Loop time of") != std::string::npos);
}

TEST_CASE("a log folder that does not exist is an I/O error naming the file, not a stray file") {
  e2e::TempDir dir;
  dir.write("in.x", "print hi\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "nowhere/run.log"});
  CHECK(r.exit_code == 5);
  CHECK(r.err.find("nowhere/run.log") != std::string::npos);
  CHECK(files_under(dir.path()) == std::set<std::string>{".stdin", ".stdout", ".stderr", "in.x"});
}

TEST_CASE("shell is refused: scripts come from other people") {
  e2e::TempDir dir;
  dir.write("in.x", "shell touch pwned\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("'shell touch' is not supported") != std::string::npos);
  CHECK(!dir.exists("pwned"));
}
