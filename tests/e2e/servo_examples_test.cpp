// The flagship examples as users run them, and `mode adaptive` on their beds: the compaction
// plate settles and holds its target within vel_max; from the same packings, adaptive
// settles within 1 % where P with kp 1 (and, on the stirrer, `mode auto`) chatter.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "e2e_support.h"

namespace {

struct Trace {
  std::vector<double> pv, speed;
};

Trace read_trace(const e2e::TempDir& dir, const std::string& name, int columns_pv_speed[2]) {
  Trace t;
  std::ifstream in(dir.path() / name);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> v;
    double x;
    while (row >> x) v.push_back(x);
    t.pv.push_back(v.at(static_cast<std::size_t>(columns_pv_speed[0])));
    t.speed.push_back(v.at(static_cast<std::size_t>(columns_pv_speed[1])));
  }
  return t;
}

/// First index after which |pv − s| ≤ band·|s| holds to the end; size() if never.
std::size_t settled_from(const std::vector<double>& pv, double s, double band) {
  std::size_t from = 0;
  for (std::size_t k = 0; k < pv.size(); ++k)
    if (std::abs(pv[k] - s) > band * std::abs(s)) from = k + 1;
  return from;
}

// Runs examples/servo_adaptive/in.servo_phase in a copy of `settled` with the scene's servo
// line and `controller`; returns the trace of `pv` and the wall velocity.
Trace run_phase(const e2e::TempDir& settled, const std::string& mesh, const std::string& servo,
                const std::string& controller, const std::string& pv, int steps,
                std::string* diagnostics) {
  e2e::TempDir dir;
  dir.write("settled.data", settled.read("settled.data"));
  dir.write(mesh, settled.read(mesh));
  dir.copy_from_repo("examples/servo_adaptive/in.servo_phase", "in.servo_phase");
  const auto r = e2e::run(dir, {"-in", "in.servo_phase", "-var", "servo", servo, "-var",
                                "controller", controller, "-var", "pv", pv, "-var", "steps",
                                std::to_string(steps), "-log", "log.phase", "-screen", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  if (diagnostics) *diagnostics = r.err + dir.read("log.phase");
  int columns[2] = {0, 1};
  return read_trace(dir, "trace.txt", columns);
}

}  // namespace

TEST_CASE("servo examples: compaction holds 20 N, adaptive settles where P with kp 1 chatters") {
  e2e::TempDir dir;
  dir.copy_from_repo("examples/servo_compaction/in.servo_compaction", "in.servo_compaction");
  dir.copy_from_repo("examples/servo_compaction/plate.stl", "plate.stl");
  const auto r =
      e2e::run(dir, {"-in", "in.servo_compaction", "-log", "log.run", "-screen", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);

  // The example as written (P, kp 0.3): the trace has time, force [N], wall height [m] every
  // 100 steps. It reaches 20 N within 1 %, then stays within 2 %; the wall never outruns vel_max.
  int columns[2] = {1, 2};
  const Trace t = read_trace(dir, "servo_trace.txt", columns);
  REQUIRE(t.pv.size() > 100);
  const auto reached =
      std::find_if(t.pv.begin(), t.pv.end(), [](double f) { return std::abs(f - 20.0) <= 0.2; });
  REQUIRE(reached != t.pv.end());
  for (auto f = reached; f != t.pv.end(); ++f) CHECK(std::abs(*f - 20.0) <= 0.4);
  for (std::size_t k = 1; k < t.speed.size(); ++k)  // the height column: |Δz| ≤ vel_max·100·dt
    CHECK(std::abs(t.speed[k] - t.speed[k - 1]) <= 0.5 * 100 * 2e-5 * (1 + 1e-12));

  // The same packing for the other controllers (the example wrote it after the servo phase
  // started from it; take the settled bed instead: rerun the settle only).
  e2e::TempDir settled;
  settled.copy_from_repo("examples/servo_compaction/in.servo_compaction", "in.settle");
  settled.copy_from_repo("examples/servo_compaction/plate.stl", "plate.stl");
  REQUIRE(e2e::run(settled,
                   {"-in", "in.settle", "-var", "nservo", "0", "-log", "none", "-screen", "none"})
              .exit_code == 0);
  settled.write("settled.data", settled.read("compacted.data"));

  const std::string line =
      "file plate.stl type 1 com 0. 0. 0.040 ctrlPV force axis 0. 0. 1. target_val -20 "
      "vel_max 0.5";
  std::string diagnostics;
  const Trace adaptive =
      run_phase(settled, "plate.stl", line, "mode adaptive", "f_servo[3]", 3000, &diagnostics);
  CHECK(settled_from(adaptive.pv, 20.0, 0.01) < 2500);
  CHECK(*std::max_element(adaptive.pv.begin(), adaptive.pv.end()) <= 20.0 * 1.02);
  CHECK(*std::max_element(adaptive.speed.begin(), adaptive.speed.end()) <= 0.5);
  CHECK(diagnostics.find("chatter") == std::string::npos);

  const Trace p1 = run_phase(settled, "plate.stl", line, "kp 1", "f_servo[3]", 5000, &diagnostics);
  CHECK(settled_from(p1.pv, 20.0, 0.01) == p1.pv.size());
  CHECK(diagnostics.find("reverses at ±vel_max on every step") != std::string::npos);
}

TEST_CASE("servo examples: on the stirrer, adaptive settles where P and mode auto chatter") {
  e2e::TempDir settled;
  settled.copy_from_repo("examples/servo_stirrer/in.servo_stirrer", "in.settle");
  settled.copy_from_repo("examples/servo_stirrer/paddle.stl", "paddle.stl");
  settled.write("in.settle", settled.read("in.settle") + "\nwrite_data settled.data\n");
  REQUIRE(e2e::run(settled,
                   {"-in", "in.settle", "-var", "nstir", "0", "-log", "none", "-screen", "none"})
              .exit_code == 0);

  // At equilibrium the torque the bed exerts about +z is −target: f_servo[6] = −0.005 N m.
  const std::string line =
      "file paddle.stl type 1 com 0. 0. 0.017 ctrlPV torque axis 0. 0. 1. target_val 0.005 "
      "vel_max 0.05";
  std::string diagnostics;
  const Trace adaptive =
      run_phase(settled, "paddle.stl", line, "mode adaptive", "f_servo[6]", 4000, &diagnostics);
  CHECK(settled_from(adaptive.pv, -0.005, 0.01) < 3500);
  CHECK(diagnostics.find("chatter") == std::string::npos);
  // ω never above vel_max / r_max (r_max 0.03 m: the paddle's half width).
  CHECK(*std::max_element(adaptive.speed.begin(), adaptive.speed.end()) <= 0.05 / 0.03 + 1e-9);

  for (const char* chattering : {"mode auto ratio 0.002", "kp 1"}) {
    CAPTURE(chattering);
    const Trace t =
        run_phase(settled, "paddle.stl", line, chattering, "f_servo[6]", 2000, &diagnostics);
    CHECK(settled_from(t.pv, -0.005, 0.01) == t.pv.size());
    CHECK(diagnostics.find("reverses at ±vel_max on every step") != std::string::npos);
  }
}
