#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "contact/materials.h"
#include "util/error.h"

using namespace servodem;
using namespace servodem::contact;

namespace {

TypePairMatrix matrix(int n, std::vector<double> values) {
  return TypePairMatrix{n, std::move(values)};
}

MaterialProperties two_types() {
  MaterialProperties m;
  m.youngs_modulus = {5e6, 1e8};
  m.poisson_ratio = {0.45, 0.3};
  m.restitution = matrix(2, {0.9, 0.8, 0.8, 0.7});
  m.friction = matrix(2, {0.5, 0.4, 0.4, 0.3});
  m.rolling_friction = matrix(2, {0.1, 0.1, 0.1, 0.1});
  m.cohesion_energy_density = matrix(2, {1e5, 2e5, 2e5, 3e5});
  m.has_characteristic_velocity = true;
  m.characteristic_velocity = 2.0;
  return m;
}

std::string build_error(const MaterialProperties& m, const ModelSettings& s, int ntypes = 2) {
  try {
    MaterialTable::build(m, s, ntypes, "pair gran");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::setup);
    return e.message();
  }
  return "no error";
}

ModelSettings full_models() {
  ModelSettings s;
  s.tangential = TangentialModel::history;
  s.rolling = RollingModel::epsd2;
  s.cohesion = CohesionModel::sjkr;
  return s;
}

}  // namespace

TEST_CASE("pair coefficients combine the types as LIGGGHTS does") {
  const PairCoeffs p = make_pair_coeffs(48e9, 0.2, 48e9, 0.2, 0.5, 0.3, 0.1, 1e5, 2.0);
  CHECK(p.y_eff == doctest::Approx(25e9).epsilon(1e-14));
  CHECK(p.g_eff == doctest::Approx(48e9 / 8.64).epsilon(1e-14));
  const double beta = std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI);
  CHECK(p.beta == doctest::Approx(beta).epsilon(1e-14));
  CHECK(p.beta < 0.0);
  CHECK(p.hertz_damp == doctest::Approx(-2 * std::sqrt(5.0 / 6.0) * beta).epsilon(1e-14));
  CHECK(p.hooke_damp == doctest::Approx(-2 * beta).epsilon(1e-14));
  CHECK(p.hooke_v2 == 4.0);
  CHECK(p.mu == 0.3);
  CHECK(p.mu_roll == 0.1);
  CHECK(p.k_coh == 1e5);
  // Unlike types: Y* = 1/((1-νi²)/Yi + (1-νj²)/Yj).
  const PairCoeffs q = make_pair_coeffs(1e7, 0.3, 2e7, 0.4, 0.9, 0, 0, 0, 0);
  CHECK(q.y_eff == doctest::Approx(1.0 / (0.91 / 1e7 + 0.84 / 2e7)).epsilon(1e-14));
  CHECK(q.g_eff ==
        doctest::Approx(1.0 / (2 * 1.7 * 1.3 / 1e7 + 2 * 1.6 * 1.4 / 2e7)).epsilon(1e-14));
  CHECK(make_pair_coeffs(1e7, 0.3, 1e7, 0.3, 1.0, 0, 0, 0, 0).beta == 0.0);
}

TEST_CASE("the table is indexed by (ti-1)*ntypes + (tj-1)") {
  const MaterialTable t = MaterialTable::build(two_types(), full_models(), 2, "pair gran");
  CHECK(t.ntypes() == 2);
  CHECK(t.pair(1, 1).restitution == 0.9);
  CHECK(t.pair(1, 2).restitution == 0.8);
  CHECK(t.pair(2, 2).restitution == 0.7);
  CHECK(t.pair(2, 2).mu == 0.3);
  CHECK(t.pair(1, 2).k_coh == 2e5);
  CHECK(&t.pair(2, 1) == t.data() + 2);
  CHECK(t.pair(1, 2).y_eff == t.pair(2, 1).y_eff);
  CHECK(t.pair(1, 2).y_eff == doctest::Approx(1.0 / ((1 - 0.45 * 0.45) / 5e6 + 0.91 / 1e8)));
}

TEST_CASE("material range checks and their messages") {
  const ModelSettings s = full_models();
  CHECK(build_error(two_types(), s) == "no error");

  MaterialProperties m = two_types();
  m.youngs_modulus[0] = 1e6;
  CHECK(build_error(m, s) ==
        "youngsModulus >= 5e6 required for SI units (type 1 has 1e+06; use command "
        "'soft_particles yes' to override)");
  m.soft_particles = true;
  CHECK(build_error(m, s) == "no error");

  m = two_types();
  m.youngs_modulus[1] = 48e9;
  CHECK(build_error(m, s) ==
        "youngsModulus <= 1e9 required for SI units (type 2 has 4.8e+10; use command "
        "'hard_particles yes' to override)");
  m.hard_particles = true;
  CHECK(build_error(m, s) == "no error");

  m = two_types();
  m.poisson_ratio[1] = 0.6;
  CHECK(build_error(m, s) == "0 <= poissonsRatio <= 0.5 required (type 2 has 0.6)");
  m.poisson_ratio[1] = 0.5;
  CHECK(build_error(m, s) == "no error");

  m = two_types();
  m.restitution = matrix(2, {0.9, 0.05, 0.05, 0.7});
  CHECK(build_error(m, s) == "0.05 < coefficientRestitution <= 1 required (types 1 2 have 0.05)");
  m.restitution = matrix(2, {1.0, 0.06, 0.06, 0.7});
  CHECK(build_error(m, s) == "no error");

  m = two_types();
  m.friction = matrix(2, {0.5, 0.4, 0.3, 0.3});
  CHECK(build_error(m, s) ==
        "per-atomtype property matrix must be symmetric: coefficientFriction has 0.4 for types "
        "1 2 but 0.3 for types 2 1");
}

TEST_CASE("missing or short properties") {
  ModelSettings s = full_models();
  MaterialProperties m = two_types();
  m.friction = {};
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for coefficientFriction as requested "
        "by pair gran.");
  s.tangential = TangentialModel::off;  // no friction needed then
  CHECK(build_error(m, s) == "no error");

  m = two_types();
  CHECK(build_error(m, full_models(), 3) ==
        "Length not sufficient for variable youngsModulus for usage with pair gran (2 values for "
        "3 atom types)");

  m = two_types();
  m.cohesion_energy_density = {};
  CHECK(build_error(m, full_models()) ==
        "Could not locate a fix/property storing value(s) for cohesionEnergyDensity as "
        "requested by pair gran.");

  ModelSettings hooke;
  hooke.normal = NormalModel::hooke;
  m = two_types();
  m.has_characteristic_velocity = false;
  CHECK(build_error(m, hooke) ==
        "Could not locate a fix/property storing value(s) for characteristicVelocity as "
        "requested by pair gran.");
  m.has_characteristic_velocity = true;
  m.characteristic_velocity = 1e-3;
  CHECK(build_error(m, hooke) ==
        "characteristicVelocity >= 1e-2 required for SI units (have 0.001)");
}

TEST_CASE("the /stiffness models read kn, kt, gamman, gammat and no elastic constants") {
  ModelSettings s;
  s.normal = NormalModel::hooke_stiffness;
  s.tangential = TangentialModel::history;
  MaterialProperties m;  // no youngsModulus, poissonsRatio or coefficientRestitution
  m.friction = matrix(2, {0.5, 0.4, 0.4, 0.3});
  m.kn = matrix(2, {1e3, 2e3, 2e3, 3e3});
  m.kt = matrix(2, {4e2, 5e2, 5e2, 6e2});
  m.gamman = matrix(2, {10, 20, 20, 30});
  m.gammat = matrix(2, {1, 2, 2, 3});
  const MaterialTable t = MaterialTable::build(m, s, 2, "pair gran");
  CHECK(t.pair(1, 2).stiff_kn == 2e3);
  CHECK(t.pair(2, 2).stiff_kt == 6e2);
  CHECK(t.pair(2, 1).stiff_gamma_n == 20);
  CHECK(t.pair(1, 1).stiff_gamma_t == 1);
  CHECK(t.pair(1, 2).mu == 0.4);

  m.gamman = {};
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for gamman as requested by pair gran.");
  s.absolute_damping = true;  // the same table under the _abs names
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for gamman_abs as requested by pair "
        "gran.");
  s.normal = NormalModel::hertz_stiffness;
  m.kn = {};
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for kn as requested by pair gran.");
}

TEST_CASE("epsd and epsd3 need the rolling damping, epsd3 a rollingStiffness >= 1 in SI") {
  ModelSettings s = full_models();
  s.rolling = RollingModel::epsd;
  MaterialProperties m = two_types();
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for coefficientRollingViscousDamping "
        "as requested by pair gran.");
  m.rolling_viscous_damping = matrix(2, {0.3, 0.2, 0.2, 0.1});
  CHECK(MaterialTable::build(m, s, 2, "pair gran").pair(1, 2).roll_stiffness == 2.25);
  CHECK(MaterialTable::build(m, s, 2, "pair gran").pair(1, 2).roll_visc == 0.2);
  s.rolling = RollingModel::epsd3;
  CHECK(build_error(m, s) ==
        "Could not locate a fix/property storing value(s) for rollingStiffness as requested by "
        "pair gran.");
  m.has_rolling_stiffness = true;
  m.rolling_stiffness = 0.8;
  CHECK(build_error(m, s) == "rollingStiffness >= 1 required for SI units (have 0.8)");
  m.rolling_stiffness = 1.6;
  CHECK(MaterialTable::build(m, s, 2, "pair gran").pair(2, 2).roll_stiffness == 1.6);
}
