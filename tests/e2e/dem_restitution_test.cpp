// Effective restitution of head-on impacts at dt = 0.5 % of the Rayleigh time, run as scripts:
// two equal spheres at ±0.5 m/s and one sphere against a primitive zplane wall, hertz and
// hooke, for e = 0.1, 0.5, 0.9. Within 1 % of the input (LIGGGHTS 3.8, hertz two-body:
// −0.56 %, −0.055 %, −0.002 %).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

constexpr double radius = 0.002, rho = 2500, young = 5e6, poisson = 0.45, speed = 0.5;

double rayleigh_time() {
  const double g = young / (2 * (1 + poisson));
  return M_PI * radius * std::sqrt(rho / g) / (0.1631 * poisson + 0.8766);
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Returns the measured restitution for `model` (hertz|hooke), `e`, wall or two-body.
double measure(const std::string& model, double e, bool wall) {
  e2e::TempDir dir;
  const double gap = 5e-5;
  std::string s =
      "atom_style granular\natom_modify map array\nboundary f f f\nunits si\n"
      "region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box\ncreate_box 1 box\n"
      "neighbor 0.001 bin\nneigh_modify delay 0\n";
  s += scenes::materials({.restitution = num(e), .friction = "0.0"});
  s += "fix m5 all property/global characteristicVelocity scalar " + num(2 * speed) + "\n";
  s += "pair_style gran model " + model + " tangential no_history\npair_coeff * *\n";
  if (wall) {
    s += "create_atoms 1 single 0 0 " + num(radius + gap) + "\n";
    s += "set atom 1 diameter " + num(2 * radius) + " density 2500 vz " + num(-speed) + "\n";
    s += "fix w all wall/gran model " + model +
         " tangential no_history primitive type 1 zplane 0.0\n";
    s += "variable a equal vz[1]\nvariable b equal 0\n";
  } else {
    s += "create_atoms 1 single " + num(-radius - gap / 2) + " 0 0\n";
    s += "create_atoms 1 single " + num(radius + gap / 2) + " 0 0\n";
    s += "set atom 1 diameter " + num(2 * radius) + " density 2500 vx " + num(speed) + "\n";
    s += "set atom 2 diameter " + num(2 * radius) + " density 2500 vx " + num(-speed) + "\n";
    s += "variable a equal vx[1]\nvariable b equal vx[2]\n";
  }
  s += "fix integr all nve/sphere\ntimestep " + num(0.005 * rayleigh_time()) + "\n";
  s +=
      "thermo_style custom step v_a v_b\nthermo_modify format float %.17g\nthermo 3000\nrun 3000\n";
  dir.write("in.e", s);
  const auto r = e2e::run(dir, {"-in", "in.e"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& last = blocks[0].rows.back();
  return wall ? last[1] / speed : (last[2] - last[1]) / (2 * speed);
}

}  // namespace

TEST_CASE("restitution within 1 % at dt = 0.5 % of the Rayleigh time (two-body and wall)") {
  for (const char* model : {"hertz", "hooke"})
    for (bool wall : {false, true})
      for (double e : {0.1, 0.5, 0.9}) {
        const double got = measure(model, e, wall);
        const double err = (got - e) / e;
        const std::string what = std::string(model) + (wall ? " wall" : " two-body");
        MESSAGE(what, " e = ", e, ": measured ", got, " (", 100 * err, " %)");
        CHECK(std::abs(err) < 0.01);
      }
}
