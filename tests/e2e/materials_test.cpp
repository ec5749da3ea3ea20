// LIGGGHTS' material range checks and their escapes, through a script.
#include <doctest/doctest.h>

#include "e2e_support.h"
#include "scenes.h"

namespace {
std::string script(const std::string& youngs, const std::string& settings) {
  return "units si\natom_style granular\nboundary f f f\nregion box block -1 1 -1 1 -1 1 units "
         "box\n"
         "create_box 1 box\ncreate_atoms 1 single 0 0 0\nset atom 1 diameter 0.01 density 2500\n" +
         scenes::materials({.young = youngs, .poisson = "0.3", .restitution = "0.5"}) +
         scenes::hertz_history_pair(settings) + "fix integ all nve/sphere\ntimestep 1e-5\nrun 10\n";
}
}  // namespace

TEST_CASE(
    "a Young's modulus outside LIGGGHTS' range is a setup error unless soft/hard_particles yes") {
  e2e::TempDir dir;
  dir.write("in.soft", script("1e5", ""));
  auto r = e2e::run(dir, {"-in", "in.soft", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 3);
  CHECK(r.err ==
        "in.soft:12:1: error: youngsModulus >= 5e6 required for SI units (type 1 has 100000; use "
        "keyword "
        "'soft_particles yes' to override)\n"
        "pair_style gran model hertz tangential history\n"
        "^~~~~~~~~~\n");
  dir.write("in.soft", script("1e5", " soft_particles yes"));
  r = e2e::run(dir, {"-in", "in.soft", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 0);
  dir.write("in.hard", script("1e11", ""));
  r = e2e::run(dir, {"-in", "in.hard", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("use keyword 'hard_particles yes' to override") != std::string::npos);
  dir.write("in.hard", script("1e11", " hard_particles yes"));
  r = e2e::run(dir, {"-in", "in.hard", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 0);
}
