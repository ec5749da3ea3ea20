// Exact continuation: a run of 2N steps and a run of N steps, a restart file, a new process
// that reads it, redefines the physics and runs N steps print the same thermo rows from step N
// on in every digit (%.17g). The scene has friction history between particles, primitive walls
// and the servo's mesh wall in contact with the bed, in PID and in auto mode; the restart is
// written by write_restart, by `restart N` (two names in turn) and inside `run … every`.
#include <doctest/doctest.h>

#include "scenes.h"

namespace {

using scenes::rows_by_step;

// Every row of `continued` must equal the reference row of the same step; returns the count.
int compare_rows(const std::string& reference_log, const std::string& continued_log,
                 long long from) {
  const auto ref = rows_by_step(reference_log);
  const auto got = rows_by_step(continued_log);
  int compared = 0;
  for (const auto& row : got) {
    const auto& step = row.first;  // not a structured binding: clang 14 cannot capture those
    const auto& line = row.second;
    CHECK(step >= from);
    auto it = ref.find(step);
    REQUIRE_MESSAGE(it != ref.end(), "step ", step, " is not in the reference run");
    CHECK_MESSAGE(it->second == line, "step ", step, "\nreference: ", it->second,
                  "\ncontinued: ", line);
    ++compared;
  }
  return compared;
}

void continuation(const std::string& servo_extra) {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) {
    MESSAGE("shared/ not found: restart scene test skipped");
    return;
  }
  const std::string physics = scenes::physics(servo_extra);
  dir.write("in.full", scenes::head(physics) + "run 600\n");
  dir.write("in.first", scenes::head(physics) + "run 300\nwrite_restart state.*\n");
  dir.write("in.second", scenes::tail("state.300", physics) + "run 300\n");
  const auto full = e2e::run(dir, {"-in", "in.full"});
  REQUIRE_MESSAGE(full.exit_code == 0, full.err);
  const auto first = e2e::run(dir, {"-in", "in.first", "-log", "log.first"});
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  REQUIRE(dir.exists("state.300"));
  CHECK_FALSE(dir.exists("state.300.tmp"));
  const auto second = e2e::run(dir, {"-in", "in.second", "-log", "log.second"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  CHECK(dir.read("log.second").find("WARNING") == std::string::npos);
  CHECK(compare_rows(full.log, dir.read("log.second"), 300) == 31);
  // The plate touches the bed by then: the servo, mesh history and friction all matter.
  const auto rows = rows_by_step(full.log);
  std::istringstream row(rows.at(600));
  double v[7] = {};
  for (double& x : v) row >> x;
  CHECK(v[6] > 0.5);  // f_servo[3] [N]
}

}  // namespace

TEST_CASE(
    "restart: write_restart, a new process, read_restart continues exactly (servo PID mode)") {
  continuation("");
}

TEST_CASE("restart: exact continuation with the servo in auto mode") {
  continuation("mode auto ratio 0.01");
}

TEST_CASE("restart: a servo saturated at the restart (kp 5, ki 1) resumes without a jump") {
  // kp·vel_max = 2.5 m/s is clamped to vel_max in free flight, with anti-windup active; the
  // continued rows (wall position included) match the uninterrupted run digit for digit.
  continuation("kp 5 ki 1");
}

TEST_CASE("restart: files from `restart N FILE1 FILE2` and from `run … every` continue exactly") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  const std::string physics = scenes::physics();
  dir.write("in.toggle", scenes::head(physics) + "restart 150 a.rst b.rst\nrun 600\n");
  const auto toggle = e2e::run(dir, {"-in", "in.toggle", "-log", "log.toggle"});
  REQUIRE_MESSAGE(toggle.exit_code == 0, toggle.err);
  // Written at 150 (a), 300 (b), 450 (a), 600 (b).
  const auto info_a = e2e::run(dir, {"restart-info", "a.rst"});
  REQUIRE(info_a.exit_code == 0);
  CHECK(info_a.out.find("step           450\n") != std::string::npos);
  const auto info_b = e2e::run(dir, {"restart-info", "b.rst"});
  CHECK(info_b.out.find("step           600\n") != std::string::npos);
  dir.write("in.from_a", scenes::tail("a.rst", physics) + "run 150\n");
  const auto from_a = e2e::run(dir, {"-in", "in.from_a", "-log", "log.from_a"});
  REQUIRE_MESSAGE(from_a.exit_code == 0, from_a.err);
  CHECK(compare_rows(dir.read("log.toggle"), dir.read("log.from_a"), 450) == 16);

  dir.write("in.every", scenes::head(physics) + "run 600 every 200 \"write_restart e.*\"\n");
  const auto every = e2e::run(dir, {"-in", "in.every", "-log", "log.every"});
  REQUIRE_MESSAGE(every.exit_code == 0, every.err);
  CHECK(dir.exists("e.200"));
  CHECK(dir.exists("e.400"));
  dir.write("in.from_e", scenes::tail("e.*", physics) + "run 200\n");  // the newest: e.400
  const auto from_e = e2e::run(dir, {"-in", "in.from_e", "-log", "log.from_e"});
  REQUIRE_MESSAGE(from_e.exit_code == 0, from_e.err);
  CHECK(compare_rows(dir.read("log.every"), dir.read("log.from_e"), 400) == 21);
  // And the chunked run itself equals the `restart N` run (one uninterrupted 600 steps).
  CHECK(compare_rows(dir.read("log.toggle"), dir.read("log.every"), 0) > 60);
}

TEST_CASE(
    "restart: restart-info describes a file and restart2data exports a data file read_data takes") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.first", scenes::head(scenes::physics()) + "run 100\nwrite_restart s.rst\n");
  REQUIRE(e2e::run(dir, {"-in", "in.first"}).exit_code == 0);
  const auto info = e2e::run(dir, {"restart-info", "s.rst"});
  REQUIRE_MESSAGE(info.exit_code == 0, info.err);
  for (const char* text : {"format version 2", "step           100", "particles      2500",
                           "pair contacts", "servo mesh/surface/stress/servo",
                           "servowall wall/gran", "zw1 wall/gran", "boundary ff ff ff"})
    CHECK_MESSAGE(info.out.find(text) != std::string::npos, text, " missing in\n", info.out);
  const auto conv = e2e::run(dir, {"restart2data", "s.rst", "s.data"});
  REQUIRE_MESSAGE(conv.exit_code == 0, conv.err);
  CHECK(conv.out.find("contact history") != std::string::npos);
  dir.write("in.data", "atom_style granular\nboundary f f f\nunits si\nread_data s.data\n");
  const auto rd = e2e::run(dir, {"-in", "in.data"});
  REQUIRE_MESSAGE(rd.exit_code == 0, rd.err);
  CHECK(rd.log.find("2500 atoms") != std::string::npos);
  CHECK(e2e::run(dir, {"restart-info"}).exit_code == 1);
  CHECK(e2e::run(dir, {"restart-info", "s.data"}).exit_code == 5);
}
