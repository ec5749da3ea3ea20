#include "contact/materials.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::contact {

namespace {

std::string num(double v) { return format_g(v, 6); }

std::string types_text(int ti, int tj) { return std::to_string(ti) + " " + std::to_string(tj); }

void require_defined(bool defined, const std::string& name, const std::string& caller) {
  if (!defined)
    setup_error("Could not locate a fix/property storing value(s) for " + name +
                " as requested by " + caller + ".");
}

void check_length(std::size_t have, int ntypes, const std::string& name,
                  const std::string& caller) {
  if (have < static_cast<std::size_t>(ntypes))
    setup_error("Length not sufficient for variable " + name + " for usage with " + caller + " (" +
                std::to_string(have) + " values for " + std::to_string(ntypes) + " atom types)");
}

void check_matrix(const TypePairMatrix& m, int ntypes, const std::string& name,
                  const std::string& caller) {
  require_defined(m.defined(), name, caller);
  if (m.values.size() != static_cast<std::size_t>(m.n) * static_cast<std::size_t>(m.n))
    setup_error(name + ": per-atomtype property matrix must be square (" +
                std::to_string(m.values.size()) + " values for " + std::to_string(m.n) +
                " columns)");
  check_length(static_cast<std::size_t>(m.n), ntypes, name, caller);
  for (int i = 1; i <= m.n; ++i)
    for (int j = i + 1; j <= m.n; ++j)
      if (m.at(i, j) != m.at(j, i))
        setup_error("per-atomtype property matrix must be symmetric: " + name + " has " +
                    num(m.at(i, j)) + " for types " + types_text(i, j) + " but " + num(m.at(j, i)) +
                    " for types " + types_text(j, i));
}

}  // namespace

PairCoeffs make_pair_coeffs(double y_i, double nu_i, double y_j, double nu_j, double e, double mu,
                            double mu_roll, double k_coh, double char_vel) {
  PairCoeffs p;
  p.y_eff = 1.0 / ((1.0 - nu_i * nu_i) / y_i + (1.0 - nu_j * nu_j) / y_j);
  p.g_eff =
      1.0 / (2.0 * (2.0 - nu_i) * (1.0 + nu_i) / y_i + 2.0 * (2.0 - nu_j) * (1.0 + nu_j) / y_j);
  p.restitution = e;
  const double log_e = std::log(e);
  p.beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
  p.mu = mu;
  p.mu_roll = mu_roll;
  p.k_coh = k_coh;
  p.hertz_damp = -2.0 * std::sqrt(5.0 / 6.0) * p.beta;
  p.hertz_gt_over_gn = std::sqrt(4.0 * p.g_eff / p.y_eff);
  p.hooke_kn_coeff = std::pow(16.0 / 15.0 * p.y_eff, 0.8);
  p.hooke_v2 = char_vel * char_vel;
  p.hooke_damp = -2.0 * p.beta;
  return p;
}

MaterialTable MaterialTable::build(const MaterialProperties& props, const ModelSettings& settings,
                                   int ntypes, const std::string& caller) {
  if (ntypes < 1) setup_error("no atom types for the contact law of " + caller);

  // The /stiffness models take their constants from the script: LIGGGHTS reads no Young's
  // modulus, Poisson ratio or restitution for them, and checks none.
  const bool elastic = !is_stiffness_model(settings.normal);
  if (elastic) {
    require_defined(!props.youngs_modulus.empty(), "youngsModulus", caller);
    check_length(props.youngs_modulus.size(), ntypes, "youngsModulus", caller);
    require_defined(!props.poisson_ratio.empty(), "poissonsRatio", caller);
    check_length(props.poisson_ratio.size(), ntypes, "poissonsRatio", caller);
    for (int t = 1; t <= ntypes; ++t) {
      const double y = props.youngs_modulus[static_cast<std::size_t>(t - 1)];
      const double nu = props.poisson_ratio[static_cast<std::size_t>(t - 1)];
      if (!std::isfinite(y) || y <= 0.0)
        setup_error("youngsModulus > 0 required (type " + std::to_string(t) + " has " + num(y) +
                    ")");
      if (props.si_units && y < 5e6 && !props.soft_particles)
        setup_error("youngsModulus >= 5e6 required for SI units (type " + std::to_string(t) +
                    " has " + num(y) + "; use command 'soft_particles yes' to override)");
      if (props.si_units && y > 1e9 && !props.hard_particles)
        setup_error("youngsModulus <= 1e9 required for SI units (type " + std::to_string(t) +
                    " has " + num(y) + "; use command 'hard_particles yes' to override)");
      if (!(nu >= 0.0 && nu <= 0.5))
        setup_error("0 <= poissonsRatio <= 0.5 required (type " + std::to_string(t) + " has " +
                    num(nu) + ")");
    }

    check_matrix(props.restitution, ntypes, "coefficientRestitution", caller);
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j) {
        const double e = props.restitution.at(i, j);
        if (!(e > 0.05 && e <= 1.0))
          setup_error("0.05 < coefficientRestitution <= 1 required (types " + types_text(i, j) +
                      " have " + num(e) + ")");
      }
  }
  const bool need_friction = settings.tangential != TangentialModel::off;
  const bool need_rolling = settings.rolling != RollingModel::off;
  const bool need_cohesion = settings.cohesion != CohesionModel::off;
  const bool need_char_vel = settings.normal == NormalModel::hooke;
  const bool need_epsd =
      settings.rolling == RollingModel::epsd || settings.rolling == RollingModel::epsd3;
  if (need_friction) check_matrix(props.friction, ntypes, "coefficientFriction", caller);
  if (need_rolling)
    check_matrix(props.rolling_friction, ntypes, "coefficientRollingFriction", caller);
  if (need_cohesion)
    check_matrix(props.cohesion_energy_density, ntypes, "cohesionEnergyDensity", caller);
  if (need_epsd)
    check_matrix(props.rolling_viscous_damping, ntypes, "coefficientRollingViscousDamping", caller);
  double roll_stiffness = 2.25;  // epsd's fixed prefactor
  if (settings.rolling == RollingModel::epsd3) {
    require_defined(props.has_rolling_stiffness, "rollingStiffness", caller);
    roll_stiffness = props.rolling_stiffness;
    if (props.si_units && !(roll_stiffness >= 1.0))
      setup_error("rollingStiffness >= 1 required for SI units (have " + num(roll_stiffness) + ")");
  }
  if (!elastic) {
    const bool abs = settings.absolute_damping;
    check_matrix(props.kn, ntypes, "kn", caller);
    check_matrix(props.kt, ntypes, "kt", caller);
    check_matrix(props.gamman, ntypes, abs ? "gamman_abs" : "gamman", caller);
    check_matrix(props.gammat, ntypes, abs ? "gammat_abs" : "gammat", caller);
  }
  double char_vel = 0.0;
  if (need_char_vel) {
    require_defined(props.has_characteristic_velocity, "characteristicVelocity", caller);
    char_vel = props.characteristic_velocity;
    if (props.si_units && !(char_vel >= 1e-2))
      setup_error("characteristicVelocity >= 1e-2 required for SI units (have " + num(char_vel) +
                  ")");
  }

  std::vector<PairCoeffs> table;
  table.reserve(static_cast<std::size_t>(ntypes) * static_cast<std::size_t>(ntypes));
  for (int i = 1; i <= ntypes; ++i)
    for (int j = 1; j <= ntypes; ++j) {
      const auto ti = static_cast<std::size_t>(i - 1), tj = static_cast<std::size_t>(j - 1);
      const double mu = need_friction ? props.friction.at(i, j) : 0.0;
      const double mu_roll = need_rolling ? props.rolling_friction.at(i, j) : 0.0;
      const double k_coh = need_cohesion ? props.cohesion_energy_density.at(i, j) : 0.0;
      PairCoeffs c;
      if (elastic) {
        c = make_pair_coeffs(props.youngs_modulus[ti], props.poisson_ratio[ti],
                             props.youngs_modulus[tj], props.poisson_ratio[tj],
                             props.restitution.at(i, j), mu, mu_roll, k_coh, char_vel);
      } else {
        c.mu = mu;
        c.mu_roll = mu_roll;
        c.k_coh = k_coh;
        c.stiff_kn = props.kn.at(i, j);
        c.stiff_kt = props.kt.at(i, j);
        c.stiff_gamma_n = props.gamman.at(i, j);
        c.stiff_gamma_t = props.gammat.at(i, j);
      }
      if (need_epsd) {
        c.roll_stiffness = roll_stiffness;
        c.roll_visc = props.rolling_viscous_damping.at(i, j);
      }
      table.push_back(c);
    }
  return from_coeffs(ntypes, std::move(table));
}

MaterialTable MaterialTable::from_coeffs(int ntypes, std::vector<PairCoeffs> coeffs) {
  MaterialTable t;
  t.ntypes_ = ntypes;
  t.table_ = std::move(coeffs);
  return t;
}

}  // namespace servodem::contact
