#pragma once
// Normal sub-models of the contact law (`model hertz|hooke|hooke/stiffness|hertz/stiffness`),
// on one contact (double) or two (Pd2 lanes): the stiffness and damping of a touching contact,
// then the normal force.
// A new normal model is one NormalLaw specialisation here, its NormalModel value and its word.

#include "contact/contact_geometry.h"

namespace servodem::contact {
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

/// The spring and dashpot coefficients of one contact (or two, per lane).
template <class D>
struct NormalStiffness {
  D kn;       ///< normal stiffness [N/m]
  D kt;       ///< tangential stiffness [N/m]
  D gamma_n;  ///< normal damping [kg/s]
  D gamma_t;  ///< tangential damping [kg/s]
};

/// The normal force without cohesion.
template <class D>
struct NormalForce {
  D elastic;  ///< kn·δn [N]
  D total;    ///< kn·δn - γn·vn, 0 if negative with limitForce [N]
};

template <NormalModel N>
struct NormalLaw;

/// Hertz: kn = 4/3 Y* a, kt = 8 G* a with a = sqrt(R* δn); γn from Sn = 2 Y* a and m*.
template <>
struct NormalLaw<NormalModel::hertz> {
  /// `shear` (the tangential motion) gets |ξ| from the same packed square root as the damping.
  template <class D, class Coeffs, class Shear>
  static SERVODEM_FORCE_INLINE NormalStiffness<D> stiffness(const ModelSettings& settings,
                                                            const Coeffs& p,
                                                            const BasicContactGeometry<D>& g,
                                                            Shear& shear) {
    const D y_eff = coef(p, &PairCoeffs::y_eff);
    const D a = lane_sqrt(g.r_eff * g.delta_n);
    const D sn = 2.0 * y_eff * a;
    NormalStiffness<D> k;
    k.kn = (4.0 / 3.0) * y_eff * a;
    k.kt = 8.0 * coef(p, &PairCoeffs::g_eff) * a;
    const D root = shear.root_and_length(sn * g.m_eff);
    k.gamma_n = coef(p, &PairCoeffs::hertz_damp) * root;
    k.gamma_t =
        settings.tangential_damping ? k.gamma_n * coef(p, &PairCoeffs::hertz_gt_over_gn) : D(0.0);
    return k;
  }
};

/// Hooke: kn from the characteristic velocity, kt = kn (2/7 kn with ktToKnUser), γn from m*·kn.
template <>
struct NormalLaw<NormalModel::hooke> {
  template <class D, class Coeffs, class Shear>
  static SERVODEM_FORCE_INLINE NormalStiffness<D> stiffness(const ModelSettings& settings,
                                                            const Coeffs& p,
                                                            const BasicContactGeometry<D>& g,
                                                            Shear& shear) {
    NormalStiffness<D> k;
    k.kn = coef(p, &PairCoeffs::hooke_kn_coeff) *
           lane_pow(g.r_eff * g.r_eff * g.m_eff * coef(p, &PairCoeffs::hooke_v2), 0.2);
    k.kt = settings.kt_to_kn_user ? (2.0 / 7.0) * k.kn : k.kn;
    k.gamma_n = coef(p, &PairCoeffs::hooke_damp) * lane_sqrt(g.m_eff * k.kn);
    k.gamma_t = settings.tangential_damping ? k.gamma_n : D(0.0);
    shear.length();
    return k;
  }
};

/// hooke/stiffness and hertz/stiffness: the script's kn, kt, gamman, gammat per type pair.
/// hooke/stiffness: kn, kt as given, γ = m*·gamma (absolute_damping: γ = gamma_abs).
/// hertz/stiffness: each times sqrt(R*·δn), γ = sqrt(R*·δn)·m*·gamma. `settings.normal` says
/// which (a run-constant branch: the two share this kernel, see model.h).
template <>
struct NormalLaw<NormalModel::hooke_stiffness> {
  template <class D, class Coeffs, class Shear>
  static SERVODEM_FORCE_INLINE NormalStiffness<D> stiffness(const ModelSettings& settings,
                                                            const Coeffs& p,
                                                            const BasicContactGeometry<D>& g,
                                                            Shear& shear) {
    NormalStiffness<D> k;
    const D kn = coef(p, &PairCoeffs::stiff_kn);
    const D kt = coef(p, &PairCoeffs::stiff_kt);
    const D gamma_n = coef(p, &PairCoeffs::stiff_gamma_n);
    const D gamma_t = coef(p, &PairCoeffs::stiff_gamma_t);
    if (settings.normal == NormalModel::hertz_stiffness) {
      const D poly = shear.root_and_length(g.r_eff * g.delta_n);
      const D poly_m = poly * g.m_eff;
      k.kn = poly * kn;
      k.kt = poly * kt;
      k.gamma_n = poly_m * gamma_n;
      k.gamma_t = poly_m * gamma_t;
    } else {
      shear.length();
      k.kn = kn;
      k.kt = kt;
      k.gamma_n = settings.absolute_damping ? gamma_n : g.m_eff * gamma_n;
      k.gamma_t = settings.absolute_damping ? gamma_t : g.m_eff * gamma_t;
    }
    if (!settings.tangential_damping) k.gamma_t = D(0.0);
    return k;
  }
};

/// The normal force of stiffness k at overlap delta_n [m] and approach velocity vn [m/s].
template <class D>
SERVODEM_FORCE_INLINE NormalForce<D> normal_force(const ModelSettings& settings,
                                                  const NormalStiffness<D>& k, D delta_n, D vn) {
  const D fn_elastic = k.kn * delta_n;
  D fn = fn_elastic - k.gamma_n * vn;
  if (settings.limit_force) fn = select(fn < 0.0, D(0.0), fn);
  return {fn_elastic, fn};
}

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
