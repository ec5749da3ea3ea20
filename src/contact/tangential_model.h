#pragma once
// Tangential sub-models of the contact law (`tangential off|no_history|history`), on one
// contact (double) or two (Pd2 lanes): the tangential motion at the contact, then the
// tangential force capped at Coulomb, and its torques.
// A new tangential model is one TangentialLaw specialisation here, its TangentialModel value,
// its history size (model.h) and its word.

#include "contact/contact_geometry.h"

namespace servodem::contact {
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

/// The tangential motion of a contact. Spring: the law keeps a shear displacement ξ.
template <class D, bool Spring>
struct ShearMotion {
  Vec3Of<D> vtr;   ///< relative tangential velocity at the contact point [m/s]
  Vec3Of<D> xi;    ///< shear displacement, updated for this step (Spring only) [m]
  D xi_mag = 0.0;  ///< |ξ| (Spring only), set by root_and_length() or length() [m]

  /// sqrt(s); with a spring also |ξ|, in the same packed square root (the normal law's
  /// damping root and the shear length are independent, and the divider is the bottleneck).
  SERVODEM_FORCE_INLINE D root_and_length(D s) {
    if constexpr (Spring) {
      D root;
      sqrt_pair(s, norm2(xi), root, xi_mag);
      return root;
    } else {
      return lane_sqrt(s);
    }
  }
  /// |ξ| on its own, for a normal law without a root to share.
  SERVODEM_FORCE_INLINE void length() {
    if constexpr (Spring) xi_mag = norm(xi);
  }
};

namespace detail {

/// v_t,rel at the contact: the tangential part of v_rel plus the surface velocities of the
/// spins (walls do not spin).
template <bool IsWall, class D>
SERVODEM_FORCE_INLINE Vec3Of<D> contact_tangential_velocity(const BasicContactGeometry<D>& g,
                                                            D vn) {
  const Vec3Of<D> vt = g.v_rel - vn * g.n;
  Vec3Of<D> spin;
  if constexpr (IsWall) {
    spin = g.ci * g.omega_i;
  } else {
    spin = g.ci * g.omega_i + g.cj * g.omega_j;
  }
  return vt + cross(g.n, spin);
}

/// Adds the tangential force ft [N] to force and sets the torques it makes about the centres
/// (the first torques of the contact) [N m].
template <bool IsWall, class D>
SERVODEM_FORCE_INLINE void apply_tangential_force(const BasicContactGeometry<D>& g,
                                                  const Vec3Of<D>& ft, Vec3Of<D>& force,
                                                  Vec3Of<D>& torque_i, Vec3Of<D>& torque_j) {
  force += ft;
  const Vec3Of<D> nxft = cross(g.n, ft);
  torque_i = -g.ci * nxft;
  if constexpr (!IsWall) torque_j = -g.cj * nxft;
}

}  // namespace detail

template <TangentialModel T>
struct TangentialLaw;

/// No tangential force at all.
template <>
struct TangentialLaw<TangentialModel::off> {
  template <class D>
  using Motion = ShearMotion<D, false>;

  /// The motion at the contact; vn = v_rel·n [m/s], dt [s].
  template <bool IsWall, class D, class History>
  static SERVODEM_FORCE_INLINE Motion<D> motion(const BasicContactGeometry<D>&, D, double,
                                                const History&, bool) {
    return {};
  }
  /// Adds the tangential force to force and torques; kt [N/m], gamma_t [kg/s], fn_friction
  /// the normal force friction sees [N].
  template <bool IsWall, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const Coeffs&, const BasicContactGeometry<D>&, Motion<D>&,
                                          D, D, D, const History&, bool, Vec3Of<D>&, Vec3Of<D>&,
                                          Vec3Of<D>&) {}
};

/// A viscous tangential force -γt·v_t,rel, capped at μ|Fn|.
template <>
struct TangentialLaw<TangentialModel::no_history> {
  template <class D>
  using Motion = ShearMotion<D, false>;

  template <bool IsWall, class D, class History>
  static SERVODEM_FORCE_INLINE Motion<D> motion(const BasicContactGeometry<D>& g, D vn, double,
                                                const History&, bool) {
    Motion<D> m;
    m.vtr = detail::contact_tangential_velocity<IsWall>(g, vn);
    return m;
  }
  template <bool IsWall, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const Coeffs& p, const BasicContactGeometry<D>& g,
                                          Motion<D>& m, D /*kt*/, D gamma_t, D fn_friction,
                                          const History&, bool, Vec3Of<D>& force,
                                          Vec3Of<D>& torque_i, Vec3Of<D>& torque_j) {
    const D ft_friction = coef(p, &PairCoeffs::mu) * lane_abs(fn_friction);
    const D vtr_mag = norm(m.vtr);
    D gamma = gamma_t;
    const auto capped = gamma_t * vtr_mag > ft_friction;
    if (any(capped)) gamma = select(capped, ft_friction / vtr_mag, gamma_t);
    detail::apply_tangential_force<IsWall>(g, -gamma * m.vtr, force, torque_i, torque_j);
  }
};

/// A spring on the shear displacement ξ (history doubles 0..2) with damping, capped at μ|Fn|
/// (gross sliding: the spring is shortened to the cap, no damping on that step).
template <>
struct TangentialLaw<TangentialModel::history> {
  template <class D>
  using Motion = ShearMotion<D, true>;

  /// Also advances ξ by v_t,rel·dt and projects it onto the tangent plane (its length is not
  /// restored, as LIGGGHTS), if update_history.
  template <bool IsWall, class D, class History>
  static SERVODEM_FORCE_INLINE Motion<D> motion(const BasicContactGeometry<D>& g, D vn, double dt,
                                                const History& history, bool update_history) {
    Motion<D> m;
    m.vtr = detail::contact_tangential_velocity<IsWall>(g, vn);
    m.xi = load_history3(history, 0);
    if (update_history) {
      m.xi += m.vtr * dt;
      m.xi -= dot(m.xi, g.n) * g.n;
    }
    return m;
  }
  template <bool IsWall, class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void apply(const Coeffs& p, const BasicContactGeometry<D>& g,
                                          Motion<D>& m, D kt, D gamma_t, D fn_friction,
                                          const History& history, bool update_history,
                                          Vec3Of<D>& force, Vec3Of<D>& torque_i,
                                          Vec3Of<D>& torque_j) {
    using V = Vec3Of<D>;
    const D ft_friction = coef(p, &PairCoeffs::mu) * lane_abs(fn_friction);
    V ft = -kt * m.xi;
    const D ft_shear = kt * m.xi_mag;
    const auto sliding = ft_shear > ft_friction;
    if (any(sliding)) {
      const auto has_shear = m.xi_mag != 0.0;
      const V ft_capped = select(has_shear, ft * (ft_friction / ft_shear), V{});
      if (update_history) m.xi = select(sliding & has_shear, -ft_capped / kt, m.xi);
      ft = select(sliding, ft_capped, ft - gamma_t * m.vtr);
    } else {
      ft -= gamma_t * m.vtr;
    }
    if (update_history) store_history3(history, 0, m.xi);
    detail::apply_tangential_force<IsWall>(g, ft, force, torque_i, torque_j);
  }
};

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
