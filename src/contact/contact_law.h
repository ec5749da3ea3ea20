#pragma once
// Granular contact laws (LIGGGHTS 3.8 `pair gran` / `wall/gran` templates) as header-only,
// force-inlined kernels. The model choice is a template parameter, so a kernel has no branch on
// the model and no virtual call; pick the instantiation once per run with with_contact_law().
// A law is composed of four sub-models, each in its own header: normal (normal_model.h),
// cohesion (cohesion_model.h), tangential (tangential_model.h) and rolling (rolling_model.h).
//
// Exactness: a pair evaluation is bit-antisymmetric under swapping i and j (n, v_rel and the
// history negate, ω and c swap): every sum of i and j terms is written in a commutative form.

#include <cmath>
#include <numbers>

#include "contact/cohesion_model.h"
#include "contact/contact_geometry.h"
#include "contact/model.h"
#include "contact/normal_model.h"
#include "contact/rolling_model.h"
#include "contact/tangential_model.h"

namespace servodem::contact {
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

/// The contact law for one combination of models. IsWall selects the wall forms (lever arm,
/// rolling direction c·ω_i/dist, cohesion area π(R_i² - dist²)).
template <NormalModel N, TangentialModel T, RollingModel R, CohesionModel C, bool IsWall>
struct ContactLaw {
  static constexpr NormalModel normal = N;
  static constexpr TangentialModel tangential = T;
  static constexpr RollingModel rolling = R;
  static constexpr CohesionModel cohesion = C;
  static constexpr bool is_wall = IsWall;
  /// Doubles of history per contact; 0 ⇒ evaluate() accepts history == nullptr.
  static constexpr int history_size = tangential_history_size(T) + rolling_history_size(R);
  static constexpr int rolling_offset = rolling_history_offset(T);
  /// Whether the law can make a torque: without a tangential force and rolling friction the
  /// torques stay +0, and callers need not add them (the same bits: +0 + +0 is +0).
  static constexpr bool makes_torque = T != TangentialModel::off || R != RollingModel::off;

  /// Evaluates one touching contact (δn > 0). `settings` supplies the on/off settings (its
  /// model fields must match the template parameters), `dt` the time step [s], `history` the
  /// contact's history_size doubles (ξ [m], then M [N m]), updated only if `update_history`
  /// (false during setup, as LIGGGHTS' shearupdate).
  static SERVODEM_FORCE_INLINE void evaluate(const ModelSettings& settings, const PairCoeffs& p,
                                             const ContactGeometry& g, double dt, double* history,
                                             bool update_history, ContactResult& out) {
    evaluate_lanes<double>(settings, p, g, dt, history, update_history, out);
  }

  /// Two touching contacts at once, lane by lane the same bits as evaluate().
  static SERVODEM_FORCE_INLINE void evaluate(const ModelSettings& settings, const PairCoeffsX2& p,
                                             const BasicContactGeometry<Pd2>& g, double dt,
                                             const HistoryX2& history, bool update_history,
                                             BasicContactResult<Pd2>& out) {
    evaluate_lanes<Pd2>(settings, p, g, dt, history, update_history, out);
  }

#if defined(__AVX2__)
  /// Four touching contacts at once (the AVX2 pair kernel), lane by lane evaluate()'s bits.
  static SERVODEM_FORCE_INLINE void evaluate(const ModelSettings& settings, const PairCoeffsX4& p,
                                             const BasicContactGeometry<Pd4>& g, double dt,
                                             const HistoryX4& history, bool update_history,
                                             BasicContactResult<Pd4>& out) {
    evaluate_lanes<Pd4>(settings, p, g, dt, history, update_history, out);
  }
#endif

  /// The law, once, for D = double (one contact) and D = Pd2 (two): the sub-models in turn.
  /// Where the scalar law branches, they select per lane; a branch whose work is rare
  /// (sliding, capping) runs only if some lane needs it, so the scalar form still skips it.
  template <class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void evaluate_lanes(const ModelSettings& settings, const Coeffs& p,
                                                   const BasicContactGeometry<D>& g, double dt,
                                                   const History& history, bool update_history,
                                                   BasicContactResult<D>& out) {
    using Tangential = TangentialLaw<T>;
    const D vn = dot(g.v_rel, g.n);
    // The tangential motion (and updated shear history) comes first, so that |ξ| and the
    // normal damping root can share one packed square root.
    auto shear = Tangential::template motion<IsWall>(g, vn, dt, history, update_history);
    const NormalStiffness<D> k = NormalLaw<N>::stiffness(settings, p, g, shear);
    const NormalForce<D> fn = normal_force(settings, k, g.delta_n, vn);
    const D f_coh = CohesionLaw<C>::template force<IsWall>(p, g);
    const D fn_friction = CohesionLaw<C>::friction_normal(settings, fn.total, f_coh);

    Vec3Of<D> force = (fn.total + f_coh) * g.n;
    Vec3Of<D> torque_i{}, torque_j{};
    Tangential::template apply<IsWall>(p, g, shear, k.kt, k.gamma_t, fn_friction, history,
                                       update_history, force, torque_i, torque_j);
    RollingLaw<R>::template apply<IsWall, rolling_offset>(settings, p, g, k, fn.elastic,
                                                          fn_friction, dt, history, update_history,
                                                          torque_i, torque_j);

    out.force_i = force;
    out.torque_i = torque_i;
    out.torque_j = torque_j;
    out.fn_elastic = fn.elastic;
    out.fn = fn.total;
    out.kn = k.kn;
    out.gamma_n = k.gamma_n;
  }
};

namespace detail {
/// Calls f.template operator()<V>() for the V of the list that equals `value` (the last one
/// if none does: the enums are closed).
template <auto First, auto... Rest, class E, class F>
decltype(auto) pick_model(ModelList<First, Rest...>, E value, F&& f) {
  if constexpr (sizeof...(Rest) == 0) {
    return f.template operator()<First>();
  } else {
    if (value == First) return f.template operator()<First>();
    return pick_model(ModelList<Rest...>{}, value, f);
  }
}
}  // namespace detail

/// Calls `f.template operator()<Law>()` with the ContactLaw that `settings` selects, e.g.
/// `with_contact_law<false>(s, [&]<class Law>() { run_pairs<Law>(…); })`. Call it once per
/// run (or per force pass), not per contact. Every combination of the kernels listed in
/// model.h is instantiated (hertz/stiffness runs the hooke/stiffness kernel, epsd3 epsd's).
template <bool IsWall, class F>
decltype(auto) with_contact_law(const ModelSettings& settings, F&& f) {
  return detail::pick_model(
      NormalModels{}, normal_kernel(settings.normal), [&]<NormalModel N>() -> decltype(auto) {
        return detail::pick_model(
            TangentialModels{}, settings.tangential, [&]<TangentialModel T>() -> decltype(auto) {
              return detail::pick_model(
                  RollingModels{}, rolling_kernel(settings.rolling),
                  [&]<RollingModel R>() -> decltype(auto) {
                    return detail::pick_model(
                        CohesionModels{}, settings.cohesion,
                        [&]<CohesionModel C>() -> decltype(auto) {
                          return f.template operator()<ContactLaw<N, T, R, C, IsWall>>();
                        });
                  });
            });
      });
}

/// Rayleigh time π r sqrt(ρ/G)/(0.1631 ν + 0.8766), G = Y/(2(1+ν)), as LIGGGHTS'
/// check/timestep/gran. radius [m], density [kg/m^3], youngs_modulus [Pa], poisson [-] → [s].
inline double rayleigh_time(double radius, double density, double youngs_modulus, double poisson) {
  const double shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson));
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson + 0.8766);
}

/// Hertz time as LIGGGHTS' check/timestep/gran estimates it for a particle hitting its own
/// kind: 2.87·(m²/(R·Y*²·v))^(1/5) with the full mass m, R = r/2, Y* = Y/(2(1-ν²)).
/// radius [m], density [kg/m^3], youngs_modulus [Pa], poisson [-], v_rel [m/s] → [s].
inline double hertz_time(double radius, double density, double youngs_modulus, double poisson,
                         double v_rel) {
  const double mass = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
  const double r_half = 0.5 * radius;
  const double y_eff = youngs_modulus / (2.0 * (1.0 - poisson * poisson));
  return 2.87 * std::pow(mass * mass / (r_half * y_eff * y_eff * v_rel), 0.2);
}

/// Duration of an elastic Hertz impact from theory: 2.868·(m*²/(R*·Y*²·v))^(1/5).
/// m_eff [kg], r_eff [m], y_eff [Pa], v_impact (normal approach speed) [m/s] → [s].
inline double hertz_contact_time(double m_eff, double r_eff, double y_eff, double v_impact) {
  // t_c = 2·I·δmax/v with I = ∫0..1 dx/sqrt(1-x^(5/2)) = sqrt(π)·Γ(7/5)/Γ(9/10) and
  // δmax = (15 m* v²/(16 Y* sqrt(R*)))^(2/5).
  const double integral = std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9);
  const double c = 2.0 * integral * std::pow(15.0 / 16.0, 0.4);
  return c * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v_impact), 0.2);
}

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
