#pragma once
// Rolling-resistance sub-models of the contact law (`rolling_friction off|cdt|epsd|epsd2|epsd3`),
// on one
// contact (double) or two (Pd2 lanes): a torque τ applied as -τ on i and +τ on j.
// A new rolling model is one RollingLaw specialisation here, its RollingModel value, its
// history size (model.h) and its word.

#include "contact/contact_geometry.h"
#include "contact/normal_model.h"

namespace servodem::contact {
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

template <RollingModel R>
struct RollingLaw;

template <>
struct RollingLaw<RollingModel::off> {
  /// Adds the rolling torques. k the contact's stiffness, fn_elastic kn·δn [N], fn_friction the
  /// normal force
  /// friction sees [N], dt [s]; Offset: where the rolling history starts in a contact's block.
  template <bool IsWall, int Offset, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const ModelSettings&, const Coeffs&,
                                          const BasicContactGeometry<D>&, const NormalStiffness<D>&,
                                          D, D, double, const History&, bool, Vec3Of<D>&,
                                          Vec3Of<D>&) {}
};

/// Constant directional torque: μr·kn·δn·R along the relative spin (walls: R_i - δn/2 and ω_i,
/// whose direction is LIGGGHTS' c·ω_i/dist); the part along n is dropped unless torsionTorque.
template <>
struct RollingLaw<RollingModel::cdt> {
  template <bool IsWall, int Offset, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const ModelSettings& settings, const Coeffs& p,
                                          const BasicContactGeometry<D>& g,
                                          const NormalStiffness<D>& /*k*/, D fn_elastic,
                                          D /*fn_friction*/, double, const History&, bool,
                                          Vec3Of<D>& torque_i, Vec3Of<D>& torque_j) {
    using V = Vec3Of<D>;
    V wr;
    D lever;
    if constexpr (IsWall) {
      wr = g.omega_i;
      lever = g.ci;
    } else {
      wr = g.omega_i - g.omega_j;
      lever = g.r_eff;
    }
    const D wr_mag = norm(wr);
    const auto rolling = wr_mag > 0.0;
    if (any(rolling)) {
      V tau = wr * (coef(p, &PairCoeffs::mu_roll) * fn_elastic * lever / wr_mag);
      if (!settings.torsion_torque) tau -= dot(tau, g.n) * g.n;
      torque_i = select(rolling, torque_i - tau, torque_i);
      if constexpr (!IsWall) torque_j = select(rolling, torque_j + tau, torque_j);
    }
  }
};

/// Elastic-plastic spring-dashpot without the dashpot: a spring torque M (history doubles
/// Offset..Offset+2) on the tangential relative spin, kr = kt·R*², capped at μr·|Fn|·R*.
template <>
struct RollingLaw<RollingModel::epsd2> {
  template <bool IsWall, int Offset, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const ModelSettings&, const Coeffs& p,
                                          const BasicContactGeometry<D>& g,
                                          const NormalStiffness<D>& k, D /*fn_elastic*/,
                                          D fn_friction, double dt, const History& history,
                                          bool update_history, Vec3Of<D>& torque_i,
                                          Vec3Of<D>& torque_j) {
    using V = Vec3Of<D>;
    V wr;
    if constexpr (IsWall) {
      wr = g.omega_i * (g.ci / g.dist);
    } else {
      wr = g.omega_i - g.omega_j;
    }
    const D reff = g.r_eff;
    const V wr_t = wr - dot(wr, g.n) * g.n;
    const D kr = k.kt * reff * reff;
    V m = load_history3(history, Offset);
    m += wr_t * (dt * kr);
    const D m_mag = norm(m);
    const D m_max = lane_abs(fn_friction) * reff * coef(p, &PairCoeffs::mu_roll);
    const auto capped = m_mag > m_max;
    if (any(capped)) m = select(capped, m * (m_max / m_mag), m);
    if (update_history) store_history3(history, Offset, m);
    torque_i -= m;
    if constexpr (!IsWall) torque_j += m;
  }
};

/// Elastic-plastic spring-dashpot (Ai et al. 2011): a spring torque M (history doubles
/// Offset..Offset+2) on the relative spin without its part along n (kept with torsionTorque),
/// kr = c·kn·μr²·R*² (c = 2.25 for epsd, `rollingStiffness` for epsd3), capped at μr·|Fn|·R*;
/// below the cap a dashpot η_r·2·sqrt(I·kr) on the same spin, I = 1.4·(mi Ri²·mj Rj²)/
/// (mi Ri² + mj Rj²) (walls: 1.4·mi·Ri²). Only the spring part is stored.
template <>
struct RollingLaw<RollingModel::epsd> {
  template <bool IsWall, int Offset, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const ModelSettings& settings, const Coeffs& p,
                                          const BasicContactGeometry<D>& g,
                                          const NormalStiffness<D>& k, D /*fn_elastic*/,
                                          D fn_friction, double dt, const History& history,
                                          bool update_history, Vec3Of<D>& torque_i,
                                          Vec3Of<D>& torque_j) {
    using V = Vec3Of<D>;
    V wr;
    D inertia;
    const D reff = g.r_eff;
    if constexpr (IsWall) {
      wr = g.omega_i * (g.ci / g.dist);
      inertia = 1.4 * g.mi * reff * reff;
    } else {
      wr = g.omega_i - g.omega_j;
      const D red_i = g.mi * g.ri * g.ri;
      const D red_j = g.mj * g.rj * g.rj;
      // Written symmetric in i and j, so swapping them keeps the bits.
      inertia = 1.4 * (red_i * red_j) / (red_i + red_j);
    }
    if (!settings.torsion_torque) wr = wr - dot(wr, g.n) * g.n;
    const D mu_r = coef(p, &PairCoeffs::mu_roll);
    const D kr = coef(p, &PairCoeffs::roll_stiffness) * k.kn * mu_r * mu_r * reff * reff;
    V m = load_history3(history, Offset);
    m += wr * (dt * kr);
    const D m_mag = norm(m);
    const D m_max = lane_abs(fn_friction) * reff * mu_r;
    const auto capped = m_mag > m_max;
    if (any(capped)) m = select(capped, m * (m_max / m_mag), m);
    if (update_history) store_history3(history, Offset, m);
    // The dashpot acts only while the spring holds (no damping at full mobilisation).
    const D c_r = coef(p, &PairCoeffs::roll_visc) * 2.0 * lane_sqrt(inertia * kr);
    const V tau = select(capped, m, m + c_r * wr);
    torque_i -= tau;
    if constexpr (!IsWall) torque_j += tau;
  }
};

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
