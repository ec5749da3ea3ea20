// fix adapt with a stand-in for the interpreter's variables, and the time-step estimates of
// check/timestep/gran against hand-computed Rayleigh and Hertz times.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "fix/adapt.h"
#include "fix/check_timestep_gran.h"

using namespace servodem;

namespace {

// An atom-style variable "d" that gives every particle diameter `value`.
class FakeVariables : public core::VariableAccess, public fix::AtomVariableAccess {
 public:
  double value = 0.005;
  bool is_equal_style(const std::string&) const override { return false; }
  double evaluate_equal(const std::string&) override { return 0; }
  bool is_atom_style(const std::string& name) const override { return name == "d"; }
  void evaluate_atom(const std::string&, std::vector<double>& out) override {
    out.assign(size, value);
  }
  std::size_t size = 0;
};

struct Scene {
  Console console;
  core::Simulation sim{console};
  FakeVariables vars;
  Scene() {
    console.set_screen(nullptr);
    sim.variables = &vars;
    sim.box.defined = true;
    sim.box.hi = {1, 1, 1};
    sim.ntypes = 1;
    for (int k = 0; k < 3; ++k) sim.particles.add(k + 1, 1, {0.1 + 0.2 * k, 0.5, 0.5}, 0.002, 2500);
    vars.size = sim.particles.size();
  }
};

}  // namespace

TEST_CASE("fix adapt sets diameters from the variable, mass follows the density") {
  Scene s;
  fix::AdaptParams p;
  p.every = 10;
  p.variable = "d";
  fix::Adapt adapt("grow", 1u, p);
  s.vars.value = 0.0045;
  s.sim.forces_current = true;
  adapt.init(s.sim);  // applied at set-up, as LIGGGHTS' setup_pre_force does
  CHECK(s.sim.particles.radius[0] == 0.00225);
  CHECK(!s.sim.forces_current);  // the set-up forces must see the new radii
  s.vars.value = 0.005;
  s.sim.step = 10;
  CHECK(adapt.pre_exchange(s.sim));
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(s.sim.particles.radius[i] == 0.0025);
    CHECK(s.sim.particles.mass[i] ==
          doctest::Approx(4.0 / 3.0 * M_PI * 0.0025 * 0.0025 * 0.0025 * 2500));
  }
  s.vars.value = 0.006;
  s.sim.step = 15;
  CHECK(!adapt.pre_exchange(s.sim));  // not a multiple of 10
  s.sim.step = 20;
  CHECK(adapt.pre_exchange(s.sim));
  CHECK(s.sim.particles.radius[0] == 0.003);
  CHECK(!adapt.pre_exchange(s.sim));  // unchanged diameters: no rebuild
  // A continued run applies again at its set-up.
  s.vars.value = 0.007;
  adapt.init(s.sim);
  CHECK(s.sim.particles.radius[0] == 0.0035);
  s.vars.value = -1;
  s.sim.step = 30;
  CHECK_THROWS_WITH(adapt.pre_exchange(s.sim),
                    doctest::Contains("gives diameter -1 for particle 1 at step 30"));
}

TEST_CASE("Rayleigh and Hertz time estimates") {
  Scene s;
  core::GlobalProperty y{"youngsModulus", "peratomtype", 1, {5e6}, "m1", {}};
  core::GlobalProperty nu{"poissonsRatio", "peratomtype", 1, {0.45}, "m2", {}};
  s.sim.properties["youngsModulus"] = y;
  s.sim.properties["poissonsRatio"] = nu;
  s.sim.dt = 2e-5;
  fix::TimestepEstimate e = fix::estimate_timestep(s.sim);
  REQUIRE(e.have_particles);
  REQUIRE(e.have_materials);
  const double g = 5e6 / (2 * 1.45);
  const double t_r = M_PI * 0.002 * std::sqrt(2500 / g) / (0.1631 * 0.45 + 0.8766);
  CHECK(e.rayleigh == doctest::Approx(t_r).epsilon(1e-12));
  CHECK(e.hertz == 0.0);  // nothing moves
  CHECK(fix::timestep_report_line(s.sim, e).find("Hertz time not defined") != std::string::npos);
  s.sim.particles.v[1] = {0.5, 0, 0};
  e = fix::estimate_timestep(s.sim);
  CHECK(e.v_rel == 1.0);
  const double m = s.sim.particles.mass[0], y_eff = 5e6 / (2 * (1 - 0.45 * 0.45));
  CHECK(
      e.hertz ==
      doctest::Approx(2.87 * std::pow(m * m / (0.001 * y_eff * y_eff * 1.0), 0.2)).epsilon(1e-12));
  const std::string line = fix::timestep_report_line(s.sim, e);
  CHECK(line.find("Time step: dt = 2e-05 s is") != std::string::npos);
  CHECK(line.find("% of the Rayleigh time") != std::string::npos);
}
