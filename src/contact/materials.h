#pragma once
// Material properties (`fix property/global …`) checked and turned into a flat table of
// per-type-pair coefficients that the contact kernels read without further arithmetic.

#include <string>
#include <vector>

#include "contact/model.h"

namespace servodem::contact {

/// A square per-type-pair matrix as `fix property/global NAME peratomtypepair N v11 v12 …`
/// gives it: `n` columns, `values` row-major (n·n entries). Empty (n == 0) = not defined.
struct TypePairMatrix {
  int n = 0;
  std::vector<double> values;

  bool defined() const { return n > 0; }
  /// Entry for types ti, tj (1-based).
  double at(int ti, int tj) const {
    return values[static_cast<std::size_t>((ti - 1) * n + (tj - 1))];
  }
};

/// Everything the script supplied for the contact laws, before checking. Per-type vectors are
/// indexed by type-1; an empty vector or matrix means the property was not defined.
struct MaterialProperties {
  std::vector<double> youngs_modulus;      ///< `youngsModulus` per type [Pa]
  std::vector<double> poisson_ratio;       ///< `poissonsRatio` per type [-]
  TypePairMatrix restitution;              ///< `coefficientRestitution` [-]
  TypePairMatrix friction;                 ///< `coefficientFriction` μ [-]
  TypePairMatrix rolling_friction;         ///< `coefficientRollingFriction` μ_r [-]
  TypePairMatrix cohesion_energy_density;  ///< `cohesionEnergyDensity` k_coh [J/m^3]
  /// `coefficientRollingViscousDamping` η_r (epsd, epsd3) [-]
  TypePairMatrix rolling_viscous_damping;
  bool has_rolling_stiffness = false;  ///< `rollingStiffness` defined (epsd3)
  double rolling_stiffness = 0.0;      ///< `rollingStiffness`: kr = it·kn·μr²·R*² (epsd3) [-]
  /// hooke/stiffness, hertz/stiffness: `kn`, `kt` (hooke [N/m], hertz [N/m^2]), and `gamman`,
  /// `gammat` (hooke [1/s], hertz [1/(m s)]) or, with absolute_damping, `gamman_abs`,
  /// `gammat_abs` (hooke [kg/s]).
  TypePairMatrix kn, kt, gamman, gammat;
  bool has_characteristic_velocity = false;  ///< `characteristicVelocity` defined
  double characteristic_velocity = 0.0;      ///< `characteristicVelocity` V [m/s] (hooke)
  bool soft_particles = false;               ///< `soft_particles yes`: allow Y < 5e6 Pa
  bool hard_particles = false;               ///< `hard_particles yes`: allow Y > 1e9 Pa
  bool si_units = true;                      ///< range checks on Y and V apply in `units si`
};

/// Precomputed coefficients of one type pair (i, j); every field is symmetric in i and j.
struct PairCoeffs {
  double y_eff = 0.0;        ///< Y* = 1/((1-νi²)/Yi + (1-νj²)/Yj) [Pa]
  double g_eff = 0.0;        ///< G* = 1/(2(2-νi)(1+νi)/Yi + 2(2-νj)(1+νj)/Yj) [Pa]
  double restitution = 1.0;  ///< e [-]
  double beta = 0.0;         ///< β = ln e / sqrt(ln²e + π²) (≤ 0) [-]
  double mu = 0.0;           ///< sliding friction μ [-]
  double mu_roll = 0.0;      ///< rolling friction μ_r [-]
  double k_coh = 0.0;        ///< cohesion energy density [J/m^3]
  /// hertz: -2·sqrt(5/6)·β (≥ 0), so γn = hertz_damp·sqrt(Sn·m*) [-]
  double hertz_damp = 0.0;
  /// hertz: sqrt(St/Sn) = sqrt(4 G*/Y*), so γt = γn·hertz_gt_over_gn [-]
  double hertz_gt_over_gn = 0.0;
  /// hooke: ((16/15)·Y*)^(4/5), so kn = hooke_kn_coeff·(R*²·m*·V²)^(1/5) [Pa^(4/5)]
  double hooke_kn_coeff = 0.0;
  /// hooke: V² [m²/s²] (characteristic velocity squared)
  double hooke_v2 = 0.0;
  /// hooke: -2β (≥ 0), so γn = hooke_damp·sqrt(m*·kn) [-]
  double hooke_damp = 0.0;
  /// hooke/stiffness, hertz/stiffness: the script's kn, kt, gamman, gammat (units as
  /// MaterialProperties::kn …), used as given.
  double stiff_kn = 0.0, stiff_kt = 0.0, stiff_gamma_n = 0.0, stiff_gamma_t = 0.0;
  /// epsd, epsd3: kr = roll_stiffness·kn·μr²·R*² (2.25 for epsd, `rollingStiffness` for
  /// epsd3) [-]
  double roll_stiffness = 0.0;
  /// epsd, epsd3: `coefficientRollingViscousDamping` η_r, Cr = η_r·2·sqrt(I·kr) [-]
  double roll_visc = 0.0;
};

/// Coefficients of one type pair computed from the raw per-type values; no range checks.
/// y: Young's moduli [Pa], nu: Poisson ratios [-], e restitution [-], mu, mu_roll [-],
/// k_coh [J/m^3], char_vel [m/s] (0 when unused).
PairCoeffs make_pair_coeffs(double y_i, double nu_i, double y_j, double nu_j, double e, double mu,
                            double mu_roll, double k_coh, double char_vel);

/// The per-type-pair table, indexed `[(ti-1)*ntypes + (tj-1)]` for 1-based types. Walls use the
/// same table with the wall's `type T`.
class MaterialTable {
 public:
  MaterialTable() = default;
  /// Checks `props` for what `settings` needs (with LIGGGHTS' range checks) and builds the
  /// table for types 1..ntypes. `caller` names the requester in messages (e.g.
  /// "pair gran" or "fix wall1 wall/gran"). Throws a setup error naming the property.
  static MaterialTable build(const MaterialProperties& props, const ModelSettings& settings,
                             int ntypes, const std::string& caller);
  /// A table from ready coefficients (tests, benchmarks); `coeffs` has ntypes² entries.
  static MaterialTable from_coeffs(int ntypes, std::vector<PairCoeffs> coeffs);

  int ntypes() const { return ntypes_; }
  /// Coefficients of types ti, tj (1-based).
  const PairCoeffs& pair(int ti, int tj) const {
    return table_[static_cast<std::size_t>((ti - 1) * ntypes_ + (tj - 1))];
  }
  /// The flat ntypes² array, row-major, for kernels that index it themselves.
  const PairCoeffs* data() const { return table_.data(); }

 private:
  int ntypes_ = 0;
  std::vector<PairCoeffs> table_;
};

}  // namespace servodem::contact
