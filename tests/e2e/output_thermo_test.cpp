// Thermo text as LIGGGHTS 3.8 prints it (names, layouts, formats) and the located errors of
// thermo_modify format. The same digits against LIGGGHTS itself: the thermo_text case of the
// compatibility suite (tests/liggghts/cases_thermo.py).

#include <doctest/doctest.h>

#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"

namespace {

// Two spheres in free fall: every printed value is known before the run.
const char* scene = R"X(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 0 2 units box
create_box 1 box
create_atoms 1 single 0 0 1
create_atoms 1 single 0.5 0 1
set group all diameter 0.1 density 1000
fix grav all gravity 10 vector 0 0 -1
fix integr all nve/sphere
timestep 0.001
compute zmax all reduce max z
compute averyverylongname all com
variable h equal c_zmax
)X";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The lines after the first "Memory usage" line up to "Loop time".
std::vector<std::string> block(const std::string& log, int which = 0) {
  std::vector<std::string> out;
  bool inside = false;
  int seen = -1;
  for (const auto& line : lines_of(log)) {
    if (line.rfind("Memory usage per processor", 0) == 0) {
      inside = ++seen == which;
      continue;
    }
    if (line.rfind("Loop time", 0) == 0) inside = false;
    if (inside) out.push_back(line);
  }
  return out;
}

e2e::RunResult run_scene(const std::string& tail) {
  e2e::TempDir dir;
  dir.write("in.t", std::string(scene) + tail);
  return e2e::run(dir, {"-in", "in.t", "-screen", "none"});
}

}  // namespace

TEST_CASE("thermo headers name c_, f_ and v_ keywords by 8 characters after the prefix") {
  const auto r = run_scene(
      "thermo_style custom step atoms ke erotate c_zmax c_averyverylongname[3] v_h time\n"
      "thermo 10\nrun 10\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = block(r.log);
  REQUIRE(b.size() == 3);
  CHECK(b[0] ==
        "    Step    Atoms         KinEng         RotEng           zmax       averyver          "
        "    h           Time ");
  // z = 1 - 5 t^2 at t = 0.01 s; ke = m (10 t)^2 with m = 1000 · π 0.05^3 · 4/3 each.
  CHECK(b[2] ==
        "      10        2   0.0052359878              0         0.9995         0.9995         "
        "0.9995           0.01 ");
}

TEST_CASE("thermo_modify format float, N and line multi print as LIGGGHTS 3.8 does") {
  const auto r = run_scene(
      "thermo_style custom step atoms c_zmax v_h\nthermo 10\n"
      "thermo_modify format float %.3g format 2 %4d\nrun 10\n"
      "thermo_modify line multi\nrun 10\n"
      "thermo_style custom step c_zmax\nrun 10\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto one = block(r.log, 0);
  REQUIRE(one.size() == 3);
  CHECK(one[0] == "    Step    Atoms           zmax              h ");
  CHECK(one[1] == "       0    2 1 1 ");
  const auto multi = block(r.log, 1);
  REQUIRE(multi.size() == 6);
  CHECK(multi[0] ==
        "---------------- Step       10 ----- CPU =      0.0000 (sec) ----------------");
  CHECK(multi[1] == "Step     =             10 Atoms    =    2 zmax     = 0.999 ");
  CHECK(multi[2] == "h        = 0.999 ");
  // A new thermo_style drops the formats and the layout, with LIGGGHTS' warning.
  CHECK(r.log.find("WARNING: in.t:21:1: New thermo_style command, previous thermo_modify settings "
                   "will be lost") != std::string::npos);
  const auto fresh = block(r.log, 2);
  REQUIRE(fresh.size() == 3);
  CHECK(fresh[0] == "    Step           zmax ");
  CHECK(fresh[1] == "      20          0.998 ");
}

TEST_CASE("thermo_style multi prints LIGGGHTS' multi-line layout of step atoms ke cpu") {
  const auto r = run_scene("thermo_style multi\nrun 10\n");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto b = block(r.log);
  REQUIRE(b.size() == 6);
  CHECK(b[0] == "---------------- Step        0 ----- CPU =      0.0000 (sec) ----------------");
  CHECK(b[1] == "Step     =              0 Atoms    =              2 KinEng   =         0.0000 ");
  CHECK(b[2] == "CPU      =         0.0000 ");
}

TEST_CASE("thermo_modify format errors point at the word") {
  struct Bad {
    const char* line;
    const char* message;
  };
  const Bad cases[] = {
      {"thermo_modify format line \"%d %g\"",
       "in.t:16:22: error: thermo_modify format line is not in LIGGGHTS 3.8; give 'int', 'float' "
       "or a column number N and one format each"},
      {"thermo_modify format 3 %g",
       "in.t:16:22: error: thermo_modify format 3: the thermo style has columns 1..2"},
      {"thermo_modify format float \"%g %g\"",
       "in.t:16:28: error: a thermo format needs exactly one printf conversion, '%g %g' has 2"},
      {"thermo_modify format int %g",
       "in.t:16:26: error: an integer thermo format needs an integer conversion (%d), got '%g'"},
      {"thermo_modify format 1 %s",
       "in.t:16:24: error: a thermo format needs a number conversion (%d, %g, %f, %e), got '%s'"},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.line);
    const auto r = run_scene(std::string("thermo_style custom step c_zmax\n") + c.line + "\n");
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(c.message, 0) == 0);
  }
}

TEST_CASE("dump_modify format prints each column with its printf format, as LIGGGHTS 3.8") {
  e2e::TempDir dir;
  dir.write("in.t", std::string(scene) +
                        "dump d all custom 10 out.dump id type z vx\n"
                        "dump_modify d sort id format \"%3d %d   %.4f %10.3e ignored\"\n"
                        "run 10\n");
  const auto r = e2e::run(dir, {"-in", "in.t", "-screen", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto lines = lines_of(dir.read("out.dump"));
  REQUIRE(lines.size() == 22);
  // Words past the last column are ignored; each value is followed by one space.
  CHECK(lines[9] == "  1 1 1.0000  0.000e+00 ");
  CHECK(lines[20] == "  1 1 0.9995  0.000e+00 ");
}

TEST_CASE("dump_modify format errors point at the format string") {
  struct Bad {
    const char* line;
    const char* message;
  };
  const Bad cases[] = {
      {"dump_modify d format \"%d %d\"",
       "in.t:16:22: error: dump_modify format string is too short: 2 format(s) for 3 columns"},
      {"dump_modify d format \"%g %d %g\"",
       "in.t:16:22: error: column 1 (id): an integer dump format needs an integer conversion "
       "(%d), got '%g'"},
      {"dump_modify d format \"%d %d %d\"",
       "in.t:16:22: error: column 3 (z): a floating-point dump format needs a %g, %f or %e "
       "conversion, got '%d'"},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.line);
    const auto r =
        run_scene(std::string("dump d all custom 10 out.dump id type z\n") + c.line + "\n");
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(c.message, 0) == 0);
  }
}
