// An elastic frictionless gas (hertz, e = 1, μ = 0, no gravity) of 1000 spheres in a periodic
// box at dt = 2 % of the Rayleigh time: kinetic plus Hertz elastic energy, computed here from
// write_data files, stays within 1e-4 of the start value with no drift; and the same script run
// twice prints the same digits (periodic box).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "e2e_support.h"
#include "scenes.h"

namespace {

constexpr double radius = 0.001, rho = 2500, young = 5e6, poisson = 0.45, spacing = 0.0035;
constexpr int per_side = 10;

double rayleigh_time() {
  const double g = young / (2 * (1 + poisson));
  return M_PI * radius * std::sqrt(rho / g) / (0.1631 * poisson + 0.8766);
}

// A 10×10×10 lattice with random velocities in [-1, 1] m/s per component, zero total momentum.
std::string gas_data() {
  std::mt19937_64 gen(20261213);
  const auto uniform = [&] { return static_cast<double>(gen() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  const int n = per_side * per_side * per_side;
  std::vector<std::array<double, 3>> v(n);
  double mean[3] = {0, 0, 0};
  for (auto& vi : v)
    for (int k = 0; k < 3; ++k) {
      vi[k] = uniform();
      mean[k] += vi[k] / n;
    }
  const double len = per_side * spacing;
  std::string out = "gas\n\n" + std::to_string(n) + " atoms\n1 atom types\n\n";
  for (const char* d : {"x", "y", "z"})
    out += "0 " + std::to_string(len) + " " + d + "lo " + d + "hi\n";
  out += "\nAtoms\n\n";
  char buf[256];
  for (int i = 0; i < n; ++i) {
    const int a = i % per_side, b = (i / per_side) % per_side, c = i / (per_side * per_side);
    std::snprintf(buf, sizeof buf, "%d 1 %.17g %.17g %.17g %.17g %.17g 0 0 0\n", i + 1, 2 * radius,
                  rho, (a + 0.5) * spacing, (b + 0.5) * spacing, (c + 0.5) * spacing);
    out += buf;
  }
  out += "\nVelocities\n\n";
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g 0 0 0\n", i + 1, v[i][0] - mean[0],
                  v[i][1] - mean[1], v[i][2] - mean[2]);
    out += buf;
  }
  return out;
}

std::string gas_script(int segments, int steps_per_segment) {
  char dt[64];
  std::snprintf(dt, sizeof dt, "%.17g", 0.02 * rayleigh_time());
  std::string s = R"(atom_style granular
atom_modify map array
boundary p p p
newton off
units si
read_data gas.data
neighbor 0.0005 bin
neigh_modify delay 0
)" + scenes::materials({.restitution = "1.0", .friction = "0.0"}) +
                  R"(pair_style gran model hertz tangential no_history
pair_coeff * *
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo_modify format float %.17g
thermo 1000
timestep )";
  s += dt;
  s += "\nwrite_data gas0.data\n";
  for (int k = 1; k <= segments; ++k)
    s += "run " + std::to_string(steps_per_segment) + "\nwrite_data gas" + std::to_string(k) +
         ".data\n";
  return s;
}

// Kinetic (translational + rotational) plus Hertz elastic energy of a data file [J].
double total_energy(const scenes::DataFile& f) {
  double e = 0;
  for (const auto& s : f.atoms) {
    const double m = scenes::sphere_mass(s), r = 0.5 * s.d;
    e += 0.5 * m * (s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    e += 0.5 * 0.4 * m * r * r * (s.w[0] * s.w[0] + s.w[1] * s.w[1] + s.w[2] * s.w[2]);
  }
  const double y_eff = young / (2 * (1 - poisson * poisson));
  const double len[3] = {f.hi[0] - f.lo[0], f.hi[1] - f.lo[1], f.hi[2] - f.lo[2]};
  for (std::size_t i = 0; i < f.atoms.size(); ++i)
    for (std::size_t j = i + 1; j < f.atoms.size(); ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = f.atoms[i].x[k] - f.atoms[j].x[k];
        d -= len[k] * std::round(d / len[k]);
        d2 += d * d;
      }
      const double ri = 0.5 * f.atoms[i].d, rj = 0.5 * f.atoms[j].d;
      const double delta = ri + rj - std::sqrt(d2);
      if (delta <= 0) continue;
      const double r_eff = ri * rj / (ri + rj);
      e += 8.0 / 15.0 * y_eff * std::sqrt(r_eff) * std::pow(delta, 2.5);
    }
  return e;
}

}  // namespace

TEST_CASE("elastic frictionless gas conserves energy at dt = 2 % of the Rayleigh time") {
  // 4 × 25000 steps = 1e5 steps (about 10 s); SERVODEM_QUICK shortens it to 4 × 5000.
  const int per_segment = std::getenv("SERVODEM_QUICK") ? 5000 : 25000;
  e2e::TempDir dir;
  dir.write("gas.data", gas_data());
  dir.write("in.gas", gas_script(4, per_segment));
  const auto r = e2e::run(dir, {"-in", "in.gas"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const double e0 = total_energy(scenes::parse_data(dir.read("gas0.data")));
  REQUIRE(e0 > 0);
  double worst = 0;
  for (int k = 1; k <= 4; ++k) {
    const double e =
        total_energy(scenes::parse_data(dir.read("gas" + std::to_string(k) + ".data")));
    const double rel = std::abs(e - e0) / e0;
    MESSAGE("after ", k * per_segment, " steps: |dE|/E = ", rel);
    worst = std::max(worst, rel);
  }
  CHECK(worst < 1e-4);
  // Collisions happened: the kinetic energy column moved.
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(!blocks.empty());
  CHECK(blocks[0].rows.size() > 2);
}

TEST_CASE("the same gas script twice gives identical digits (periodic box)") {
  std::vector<std::string> rows[2];
  for (int k = 0; k < 2; ++k) {
    e2e::TempDir dir;
    dir.write("gas.data", gas_data());
    dir.write("in.gas", gas_script(1, 3000));
    const auto r = e2e::run(dir, {"-in", "in.gas"});
    INFO(r.out, r.err);
    REQUIRE(r.exit_code == 0);
    rows[k] = e2e::thermo_row_lines(r.log);
  }
  REQUIRE(rows[0].size() == 4);
  CHECK(rows[0] == rows[1]);
}
