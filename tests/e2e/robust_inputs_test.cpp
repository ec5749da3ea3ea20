// Inputs that never end or claim absurd sizes, and other small traps (issue 19): a device
// where a file belongs, a VTK mesh that claims 4e9 points, an inverted box in a data file, a
// folder as the script (or an include, a jump), a FIFO to include, a chain of includes deeper
// than 200 files, NUL bytes and terminal escapes in a script's error text.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "e2e_support.h"

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string box = R"(units si
atom_style granular
boundary f f f
region box block 0 1 0 1 0 1 units box
create_box 1 box
)";

}  // namespace

TEST_CASE("restart-info and restart2data refuse a device instead of reading it for ever") {
  e2e::TempDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"restart-info", "/dev/zero"},
        std::vector<std::string>{"restart2data", "/dev/zero", "out.data"}}) {
    const e2e::RunResult r = e2e::run(dir, args);
    CHECK(r.exit_code == 5);
    CHECK(has(r.err, "restart file '/dev/zero' is a character device, not a regular file"));
  }
  // Under a memory limit as well: never an uncaught bad_alloc (exit 70). (A sanitizer build
  // cannot start under such a limit: then only the plain case above is checked.)
  const auto limited = [&](const std::string& args) {
    const std::string cmd = "cd '" + dir.path().string() + "' && sh -c \"ulimit -v 400000; exec '" +
                            e2e::binary() + "' " + args + "\" > o.txt 2> e.txt";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  if (limited("-version") == 0) CHECK(limited("restart-info /dev/zero") == 5);
  dir.write("in.x", "units si\natom_style granular\nread_restart /dev/zero\n");
  const e2e::RunResult script = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK(script.exit_code == 5);
  CHECK(has(script.err, "in.x:3:14: error: restart file '/dev/zero' is a character device"));
}

TEST_CASE("a VTK mesh that claims 4e9 points is an input error with the file and line") {
  e2e::TempDir dir;
  dir.write("big.vtk",
            "# vtk DataFile Version 2.0\nplate\nASCII\nDATASET POLYDATA\nPOINTS 4000000000 "
            "float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n");
  dir.write("in.x", box + "fix m all mesh/surface file big.vtk type 1\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK(r.exit_code == 5);
  CHECK_MESSAGE(has(r.err,
                    "mesh file 'big.vtk', line 5: point count 4000000000 is more than the "
                    "file holds"),
                r.err);
  CHECK(has(r.err, "in.x:6:"));
}

TEST_CASE("an ASCII STL with comment lines before 'solid' is read, as LIGGGHTS reads it") {
  e2e::TempDir dir;
  dir.write("cad.stl", R"(# exported by a CAD program
# units: metres

solid plate
  facet normal 0 0 1
    outer loop
      vertex 0.1 0.1 0.5
      vertex 0.9 0.1 0.5
      vertex 0.1 0.9 0.5
    endloop
  endfacet
endsolid plate
)");
  dir.write("in.x", box + "fix m all mesh/surface file cad.stl type 1\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK_MESSAGE(r.exit_code == 0, r.err);
}

TEST_CASE("an inverted box in a data file is an error at its line, not a run that loses all") {
  e2e::TempDir dir;
  dir.write("bed.data", R"(LAMMPS data file

1 atoms
1 atom types

0 1 xlo xhi
1 0 ylo yhi
0 1 zlo zhi

Atoms

1 1 0.01 2500 0.5 0.5 0.5
)");
  dir.write("in.x", "units si\natom_style granular\nboundary f f f\nread_data bed.data\nrun 1\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK(r.exit_code == 5);
  CHECK_MESSAGE(has(r.err,
                    "in.x:4:11: error: bed.data:7: the box is empty or inverted in y: ylo "
                    "1 is not below yhi 0"),
                r.err);
}

TEST_CASE("a folder given as the script is an error, not an empty script") {
  e2e::TempDir dir;
  std::filesystem::create_directory(dir.path() / "scripts");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"-in", "scripts"}, std::vector<std::string>{"scripts"}}) {
    const e2e::RunResult r = e2e::run(dir, args);
    CHECK(r.exit_code == 5);
    CHECK(has(r.err, "cannot read input script 'scripts': it is a directory"));
  }
}

TEST_CASE("include and jump refuse a folder and a FIFO at the word that names them") {
  e2e::TempDir dir;
  std::filesystem::create_directory(dir.path() / "parts");
  REQUIRE(::mkfifo((dir.path() / "pipe").c_str(), 0600) == 0);
  dir.write("in.inc", "print start\ninclude parts\n");
  dir.write("in.jump", "print start\njump parts\n");
  dir.write("in.fifo", "include pipe\n");
  const e2e::RunResult inc = e2e::run(dir, {"-in", "in.inc", "-log", "none"});
  CHECK(inc.exit_code == 5);
  CHECK(has(inc.err, "in.inc:2:9: error: cannot open input script 'parts': it is a directory"));
  const e2e::RunResult jump = e2e::run(dir, {"-in", "in.jump", "-log", "none"});
  CHECK(jump.exit_code == 5);
  CHECK(has(jump.err, "in.jump:2:6: error: cannot open input script 'parts': it is a directory"));
  // Nobody writes the FIFO: reading it would block for ever, past any -timeout.
  const e2e::RunResult fifo = e2e::run(dir, {"-in", "in.fifo", "-log", "none"});
  CHECK(fifo.exit_code == 5);
  CHECK(has(fifo.err, "in.fifo:1:9: error: cannot open input script 'pipe': it is a pipe (FIFO)"));
}

TEST_CASE("a script named by a pipe (process substitution, /dev/stdin) is read once") {
  e2e::TempDir dir;
  dir.write("in.x", "print \"read through a pipe\"\n");
  const std::string cmd = "cd '" + dir.path().string() + "' && cat in.x | '" + e2e::binary() +
                          "' /dev/stdin -log none > o.txt 2> e.txt";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(has(dir.read("o.txt"), "read through a pipe"));
}

TEST_CASE("a chain of includes deeper than 200 files is a located error, not a crash") {
  e2e::TempDir dir;
  for (int i = 1; i <= 260; ++i)
    dir.write("in.c" + std::to_string(i), "include in.c" + std::to_string(i + 1) + "\n");
  dir.write("in.c261", "print bottom\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.c1", "-log", "none"});
  CHECK(r.exit_code == 2);  // a script error
  CHECK_MESSAGE(has(r.err, "in.c201:1:9: error: include nested more than 200 files deep"), r.err);
  // A chain within the bound runs to its bottom.
  dir.write("in.c60", "print bottom\n");
  const e2e::RunResult ok = e2e::run(dir, {"-in", "in.c1", "-log", "none"});
  CHECK(ok.exit_code == 0);
  CHECK(has(ok.out, "bottom"));
}

TEST_CASE("NUL bytes and terminal escapes in a script show escaped in its error text") {
  e2e::TempDir dir;
  dir.write("in.nul", std::string("units si\nfoo\0bar baz\n", 21));
  const e2e::RunResult nul = e2e::run(dir, {"-in", "in.nul", "-log", "none"});
  CHECK(nul.exit_code == 2);
  CHECK_MESSAGE(has(nul.err,
                    "in.nul:2:1: error: unknown command 'foo\\x00bar'\nfoo\\x00bar baz\n"
                    "^~~~~~~~~~\n"),
                nul.err);
  dir.write("in.esc", "units si\nprint \"hi\" screen \x1b[2Jmaybe\n");
  const e2e::RunResult esc = e2e::run(dir, {"-in", "in.esc", "-log", "none"});
  CHECK(esc.exit_code == 2);
  CHECK(esc.err.find('\x1b') == std::string::npos);
  CHECK_MESSAGE(has(esc.err, "\\x1b[2Jmaybe"), esc.err);
}

TEST_CASE("a step number beyond 2^53 is refused by reset_timestep and by run") {
  e2e::TempDir dir;
  const std::string particle = box +
                               "create_atoms 1 single 0.5 0.5 0.5\n"
                               "set atom * diameter 0.1 density 1000\n"
                               "fix i all nve/sphere\n";
  // 9e18 once printed the same step for every row, and 2^63 - 2 wrapped to a negative step.
  dir.write("in.big", particle + "reset_timestep 9000000000000000000\nrun 3\n");
  const e2e::RunResult big = e2e::run(dir, {"-in", "in.big", "-log", "none"});
  CHECK(big.exit_code == 2);
  CHECK_MESSAGE(has(big.err,
                    "in.big:9:16: error: the step number must be at most "
                    "9007199254740992 (2^53)"),
                big.err);
  dir.write("in.edge", particle + "reset_timestep 9007199254740990\nrun 2\nrun 1\n");
  const e2e::RunResult edge = e2e::run(dir, {"-in", "in.edge", "-log", "none"});
  CHECK(edge.exit_code == 2);
  CHECK(has(edge.out, "9007199254740992"));
  CHECK_MESSAGE(has(edge.err,
                    "in.edge:11:5: error: this run would end after step "
                    "9007199254740992 (2^53)"),
                edge.err);
}

TEST_CASE("a variable doubled in a loop ends at a line of 16 Mi characters, located") {
  // Before, the line grew until memory ran out, in commands too long for -timeout to stop.
  e2e::TempDir dir;
  dir.write("in.x", "variable s string x\nlabel top\nvariable s string ${s}${s}\njump SELF top\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none", "-echo", "none"});
  CHECK(r.exit_code == 2);
  CHECK_MESSAGE(has(r.err,
                    "in.x:3:23: error: substituting '${s}' (8388608 characters) makes "
                    "the line longer than 16777216 characters"),
                r.err);
}

TEST_CASE("echo shows a script's terminal escapes as text, never sends them raw") {
  e2e::TempDir dir;
  dir.write("in.x", "echo screen\nvariable t string \"\x1b]0;title\x07\"\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "variable t string \"\\x1b]0;title\\x07\""));
  CHECK_FALSE(has(r.out, "\x1b"));
}
