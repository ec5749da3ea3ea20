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
        "command "
        "'soft_particles yes' to override)\n"
        "pair_style gran model hertz tangential history\n"
        "^~~~~~~~~~\n");
  dir.write("in.soft", script("1e5", " soft_particles yes"));
  r = e2e::run(dir, {"-in", "in.soft", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 0);
  dir.write("in.hard", script("1e11", ""));
  r = e2e::run(dir, {"-in", "in.hard", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("use command 'hard_particles yes' to override") != std::string::npos);
  dir.write("in.hard", script("1e11", " hard_particles yes"));
  r = e2e::run(dir, {"-in", "in.hard", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 0);
}

TEST_CASE("hard_particles and soft_particles are top-level commands, as in LIGGGHTS 3.8") {
  e2e::TempDir dir;
  // Anywhere before the run, as LIGGGHTS reads them.
  dir.write("in.hard", "hard_particles yes\n" + script("6.3e10", ""));
  auto r = e2e::run(dir, {"-in", "in.hard", "-log", "none"});
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.out.find("servodem extension") == std::string::npos);
  std::string soft = script("1e5", "");
  soft.insert(soft.find("run 10"), "soft_particles yes\n");
  dir.write("in.soft", soft);
  r = e2e::run(dir, {"-in", "in.soft", "-log", "none"});
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  // `no` switches the check back on.
  dir.write("in.off", "hard_particles yes\nhard_particles no\n" + script("6.3e10", ""));
  r = e2e::run(dir, {"-in", "in.off", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 3);
  dir.write("in.bad", "hard_particles maybe\n");
  r = e2e::run(dir, {"-in", "in.bad", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("in.bad:1:16: error: expected 'yes' or 'no'") == 0);
  // The older spelling on the pair_style line still works, with a located note once.
  dir.write("in.old", script("6.3e10", " hard_particles yes"));
  r = e2e::run(dir, {"-in", "in.old", "-log", "none"});
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  const std::string note =
      "warning: servodem extension: LIGGGHTS 3.8 rejects 'hard_particles' on this line; write "
      "the command 'hard_particles yes' on a line of its own";
  const auto at = r.out.find(note);
  REQUIRE(at != std::string::npos);
  CHECK(r.out.rfind("in.old:12:", at) != std::string::npos);  // located at the word
  CHECK(r.out.find(note, at + 1) == std::string::npos);       // once
}
