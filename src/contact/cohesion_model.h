#pragma once
// Cohesion sub-models of the contact law (`cohesion off|sjkr|sjkr2`), on one contact (double) or
// two
// (Pd2 lanes): the cohesive force along n, and the normal force that friction sees.
// A new cohesion model is one CohesionLaw specialisation here, its CohesionModel value and its
// word.

#include <numbers>

#include "contact/contact_geometry.h"

namespace servodem::contact {
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

template <CohesionModel C>
struct CohesionLaw;

template <>
struct CohesionLaw<CohesionModel::off> {
  /// The cohesive force along n [N]: none.
  template <bool IsWall, class D, class Coeffs>
  static SERVODEM_FORCE_INLINE D force(const Coeffs&, const BasicContactGeometry<D>&) {
    return D(0.0);
  }
  /// The normal force friction and rolling see (LIGGGHTS' sidata.Fn) [N].
  template <class D>
  static SERVODEM_FORCE_INLINE D friction_normal(const ModelSettings&, D fn, D /*f_coh*/) {
    return fn;
  }
};

/// Simplified JKR: F = -k_coh·A along n (attractive), A the area of the overlap's circle.
template <>
struct CohesionLaw<CohesionModel::sjkr> {
  template <bool IsWall, class D, class Coeffs>
  static SERVODEM_FORCE_INLINE D force(const Coeffs& p, const BasicContactGeometry<D>& g) {
    D area;
    if constexpr (IsWall) {
      area = std::numbers::pi * (g.ri * g.ri - g.dist * g.dist);
    } else {
      const D r = g.dist;
      const D rsum = g.ri + g.rj;
      const D rdiff = g.ri - g.rj;  // negates under i<->j; (r+d)(r-d) stays exact
      area = -(std::numbers::pi / 4.0) * ((r - rsum) * ((r + rdiff) * (r - rdiff)) * (r + rsum)) /
             (r * r);
    }
    return -coef(p, &PairCoeffs::k_coh) * area;
  }
  /// With tangential_reduce, friction sees Fn + F_coh [N].
  template <class D>
  static SERVODEM_FORCE_INLINE D friction_normal(const ModelSettings& settings, D fn, D f_coh) {
    D fn_friction = fn;
    if (settings.tangential_reduce) fn_friction = fn + f_coh;
    return fn_friction;
  }
};

/// Simplified JKR, second form: F = -k_coh·A with A = 2π·(2R*)·δn for pairs and
/// 2π·R_i·(R_i - dist) for walls, a linear area where sjkr takes the overlap circle's
/// π·a² (for equal spheres sjkr2 gives about twice sjkr's force at small δn).
template <>
struct CohesionLaw<CohesionModel::sjkr2> {
  template <bool IsWall, class D, class Coeffs>
  static SERVODEM_FORCE_INLINE D force(const Coeffs& p, const BasicContactGeometry<D>& g) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    D area;
    if constexpr (IsWall) {
      area = two_pi * g.ri * (g.ri - g.dist);
    } else {
      const D rsum = g.ri + g.rj;
      area = two_pi * ((2.0 * g.ri * g.rj) / rsum) * (rsum - g.dist);
    }
    return -coef(p, &PairCoeffs::k_coh) * area;
  }
  template <class D>
  static SERVODEM_FORCE_INLINE D friction_normal(const ModelSettings& settings, D fn, D f_coh) {
    return CohesionLaw<CohesionModel::sjkr>::friction_normal(settings, fn, f_coh);
  }
};

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
