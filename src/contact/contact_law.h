#pragma once
// Granular contact laws (LIGGGHTS 3.8 `pair gran` / `wall/gran` templates) as header-only,
// force-inlined kernels. The model choice is a template parameter, so a kernel has no branch on
// the model and no virtual call; pick the instantiation once per run with with_contact_law().
//
// Exactness: a pair evaluation is bit-antisymmetric under swapping i and j (n, v_rel and the
// history negate, ω and c swap): every sum of i and j terms is written in a commutative form.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "contact/materials.h"
#include "contact/model.h"
#include "util/lanes.h"
#include "util/vec3.h"

#if defined(__GNUC__)
#define SERVODEM_FORCE_INLINE inline __attribute__((always_inline))
#else
#define SERVODEM_FORCE_INLINE inline
#endif

namespace servodem::contact {

/// One touching contact, filled by the caller. For walls: j is the wall (infinite mass and
/// radius), so r_eff = R_i, m_eff = m_i, cj = 0, rj = 0, omega_j = 0. D is double for one
/// contact or Pd2 for two (lane 0 and lane 1 each a contact).
template <class D>
struct BasicContactGeometry {
  Vec3Of<D> n;        ///< unit normal from j to i (from the wall into the particle) [-]
  D delta_n = 0;      ///< overlap R_i + R_j - dist (> 0) [m]
  D r_eff = 0;        ///< R* = Ri·Rj/(Ri+Rj); walls: R_i [m]
  D m_eff = 0;        ///< m* = mi·mj/(mi+mj); walls: m_i [kg]
  D ci = 0;           ///< lever arm R_i - δn/2 [m]
  D cj = 0;           ///< lever arm R_j - δn/2; walls: 0 [m]
  D ri = 0;           ///< radius of i [m]
  D rj = 0;           ///< radius of j; walls: 0 [m]
  D dist = 0;         ///< centre distance; walls: centre-to-wall distance R_i - δn [m]
  Vec3Of<D> v_rel;    ///< v_i - v_j at the centres; walls: v_i - v_wall at the contact [m/s]
  Vec3Of<D> omega_i;  ///< angular velocity of i [rad/s]
  Vec3Of<D> omega_j;  ///< angular velocity of j; walls: 0 [rad/s]
};
using ContactGeometry = BasicContactGeometry<double>;

/// What one contact does. The force on j is -force_i (walls: the force on the wall).
template <class D>
struct BasicContactResult {
  Vec3Of<D> force_i;   ///< total force on i [N]
  Vec3Of<D> torque_i;  ///< torque on i about its centre [N m]
  Vec3Of<D> torque_j;  ///< torque on j about its centre (walls: 0) [N m]
  D fn_elastic = 0;    ///< elastic normal force kn·δn [N]
  D fn = 0;            ///< normal force kn·δn - γn·v_n (after limitForce, without cohesion) [N]
  D kn = 0;            ///< normal stiffness of this contact [N/m]
  D gamma_n = 0;       ///< normal damping coefficient of this contact [kg/s]
};
using ContactResult = BasicContactResult<double>;

/// The coefficients of two contacts' type pairs (lane 0 and lane 1).
struct PairCoeffsX2 {
  const PairCoeffs* lane0;
  const PairCoeffs* lane1;
};

/// One coefficient of a contact (double) or of two (Pd2).
SERVODEM_FORCE_INLINE double coef(const PairCoeffs& p, double PairCoeffs::*field) {
  return p.*field;
}
SERVODEM_FORCE_INLINE Pd2 coef(const PairCoeffsX2& p, double PairCoeffs::*field) {
  return Pd2::gather(&(p.lane0->*field), &(p.lane1->*field));
}

/// The history doubles of two contacts (lane 0 and lane 1; the same address is allowed, then
/// both lanes must hold the same contact).
struct HistoryX2 {
  double* lane0;
  double* lane1;
};

SERVODEM_FORCE_INLINE Vec3 load_history3(double* h, int offset) {
  return {h[offset], h[offset + 1], h[offset + 2]};
}
SERVODEM_FORCE_INLINE void store_history3(double* h, int offset, const Vec3& value) {
  h[offset] = value.x;
  h[offset + 1] = value.y;
  h[offset + 2] = value.z;
}
SERVODEM_FORCE_INLINE Vec3x2 load_history3(const HistoryX2& h, int offset) {
  return Vec3x2::gather3(h.lane0 + offset, h.lane1 + offset);
}
SERVODEM_FORCE_INLINE void store_history3(const HistoryX2& h, int offset, const Vec3x2& value) {
  value.scatter3(h.lane0 + offset, h.lane1 + offset);
}

/// x^e per lane (std::pow has no packed form).
SERVODEM_FORCE_INLINE double lane_pow(double x, double e) { return std::pow(x, e); }
SERVODEM_FORCE_INLINE Pd2 lane_pow(Pd2 x, double e) {
  return per_lane(x, [e](double a) { return std::pow(a, e); });
}

/// q0 = a0/b0 and q1 = a1/b1 in one packed division where the target has one. IEEE division
/// is correctly rounded either way, so the results are the same bits as two scalar divisions;
/// the divider is the kernels' bottleneck and a packed operation costs about one scalar one.
SERVODEM_FORCE_INLINE void divide_pair(double a0, double b0, double a1, double b1, double& q0,
                                       double& q1) {
#if defined(__SSE2__)
  const __m128d q = _mm_div_pd(_mm_set_pd(a1, a0), _mm_set_pd(b1, b0));
  q0 = _mm_cvtsd_f64(q);
  q1 = _mm_cvtsd_f64(_mm_unpackhi_pd(q, q));
#else
  q0 = a0 / b0;
  q1 = a1 / b1;
#endif
}

/// r0 = sqrt(s0) and r1 = sqrt(s1) in one packed square root where the target has one (the
/// same bits as std::sqrt: IEEE square root is correctly rounded).
SERVODEM_FORCE_INLINE void sqrt_pair(double s0, double s1, double& r0, double& r1) {
#if defined(__SSE2__)
  const __m128d r = _mm_sqrt_pd(_mm_set_pd(s1, s0));
  r0 = _mm_cvtsd_f64(r);
  r1 = _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
#else
  r0 = std::sqrt(s0);
  r1 = std::sqrt(s1);
#endif
}

/// Two lanes already use the packed unit: two packed square roots.
SERVODEM_FORCE_INLINE void sqrt_pair(Pd2 s0, Pd2 s1, Pd2& r0, Pd2& r1) {
  r0 = lane_sqrt(s0);
  r1 = lane_sqrt(s1);
}

/// Whether any of a contact's history doubles is non-zero (±0 count as clear, NaN as live),
/// without a branch per value.
SERVODEM_FORCE_INLINE bool history_live(const double* history, int size) {
  std::uint64_t bits = 0;
  for (int k = 0; k < size; ++k) {
    std::uint64_t b;
    std::memcpy(&b, history + k, sizeof b);
    bits |= b << 1;  // drop the sign bit: -0.0 is clear, as `h != 0.0` says
  }
  return bits != 0;
}

/// Zeroes a contact's history, as LIGGGHTS does when a pair is near but not touching.
SERVODEM_FORCE_INLINE void clear_history(double* history, int size) {
  for (int k = 0; k < size; ++k) history[k] = 0.0;
}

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

  /// The law, once, for D = double (one contact) and D = Pd2 (two). Where the scalar law
  /// branches, this selects per lane; a branch whose work is rare (sliding, capping) runs only
  /// if some lane needs it, so the scalar form still skips it.
  template <class D, class Coeffs, class History>
  static SERVODEM_FORCE_INLINE void evaluate_lanes(const ModelSettings& settings, const Coeffs& p,
                                                   const BasicContactGeometry<D>& g, double dt,
                                                   const History& history, bool update_history,
                                                   BasicContactResult<D>& out) {
    using V = Vec3Of<D>;
    const V& n = g.n;
    const D vn = dot(g.v_rel, n);

    // The relative tangential velocity at the contact and the updated shear history come
    // first, so that |ξ| and the damping root can share one packed square root.
    [[maybe_unused]] V vtr;
    [[maybe_unused]] V xi;
    [[maybe_unused]] D xi_mag = 0.0;
    if constexpr (T != TangentialModel::off) {
      const V vt = g.v_rel - vn * n;
      V spin;
      if constexpr (IsWall) {
        spin = g.ci * g.omega_i;
      } else {
        spin = g.ci * g.omega_i + g.cj * g.omega_j;
      }
      vtr = vt + cross(n, spin);
    }
    if constexpr (T == TangentialModel::history) {
      xi = load_history3(history, 0);
      if (update_history) {
        xi += vtr * dt;
        xi -= dot(xi, n) * n;  // onto the tangent plane, length not restored (as LIGGGHTS)
      }
    }

    // Normal law: stiffness and damping.
    D kn, kt, gamma_n, gamma_t;
    if constexpr (N == NormalModel::hertz) {
      const D y_eff = coef(p, &PairCoeffs::y_eff);
      const D a = lane_sqrt(g.r_eff * g.delta_n);
      const D sn = 2.0 * y_eff * a;
      kn = (4.0 / 3.0) * y_eff * a;
      kt = 8.0 * coef(p, &PairCoeffs::g_eff) * a;
      D root;
      if constexpr (T == TangentialModel::history) {
        sqrt_pair(sn * g.m_eff, norm2(xi), root, xi_mag);
      } else {
        root = lane_sqrt(sn * g.m_eff);
      }
      gamma_n = coef(p, &PairCoeffs::hertz_damp) * root;
      gamma_t =
          settings.tangential_damping ? gamma_n * coef(p, &PairCoeffs::hertz_gt_over_gn) : D(0.0);
    } else {
      kn = coef(p, &PairCoeffs::hooke_kn_coeff) *
           lane_pow(g.r_eff * g.r_eff * g.m_eff * coef(p, &PairCoeffs::hooke_v2), 0.2);
      kt = settings.kt_to_kn_user ? (2.0 / 7.0) * kn : kn;
      gamma_n = coef(p, &PairCoeffs::hooke_damp) * lane_sqrt(g.m_eff * kn);
      gamma_t = settings.tangential_damping ? gamma_n : D(0.0);
      if constexpr (T == TangentialModel::history) xi_mag = norm(xi);
    }
    const D fn_elastic = kn * g.delta_n;
    D fn = fn_elastic - gamma_n * vn;
    if (settings.limit_force) fn = select(fn < 0.0, D(0.0), fn);

    // Cohesion (simplified JKR): F = -k_coh·A along n, attractive.
    D f_coh = 0.0;
    if constexpr (C == CohesionModel::sjkr) {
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
      f_coh = -coef(p, &PairCoeffs::k_coh) * area;
    }
    // The normal force that friction and rolling see (LIGGGHTS' sidata.Fn).
    D fn_friction = fn;
    if constexpr (C == CohesionModel::sjkr) {
      if (settings.tangential_reduce) fn_friction = fn + f_coh;
    }

    V force = (fn + f_coh) * n;
    V torque_i{}, torque_j{};

    // Tangential law.
    if constexpr (T != TangentialModel::off) {
      const D ft_friction = coef(p, &PairCoeffs::mu) * lane_abs(fn_friction);
      V ft;
      if constexpr (T == TangentialModel::history) {
        ft = -kt * xi;
        const D ft_shear = kt * xi_mag;
        const auto sliding = ft_shear > ft_friction;
        if (any(sliding)) {
          // Gross sliding: cap at Coulomb, no damping on this step.
          const auto has_shear = xi_mag != 0.0;
          const V ft_capped = select(has_shear, ft * (ft_friction / ft_shear), V{});
          if (update_history) xi = select(sliding & has_shear, -ft_capped / kt, xi);
          ft = select(sliding, ft_capped, ft - gamma_t * vtr);
        } else {
          ft -= gamma_t * vtr;
        }
        if (update_history) store_history3(history, 0, xi);
      } else {
        const D vtr_mag = norm(vtr);
        D gamma = gamma_t;
        const auto capped = gamma_t * vtr_mag > ft_friction;
        if (any(capped)) gamma = select(capped, ft_friction / vtr_mag, gamma_t);
        ft = -gamma * vtr;
      }
      force += ft;
      const V nxft = cross(n, ft);
      torque_i = -g.ci * nxft;
      if constexpr (!IsWall) torque_j = -g.cj * nxft;
    }

    // Rolling resistance; applied as -τ on i and +τ on j.
    if constexpr (R == RollingModel::cdt) {
      V wr;
      D lever;
      if constexpr (IsWall) {
        wr = g.omega_i;  // LIGGGHTS' c·ω_i/dist has the same direction
        lever = g.ci;
      } else {
        wr = g.omega_i - g.omega_j;
        lever = g.r_eff;
      }
      const D wr_mag = norm(wr);
      const auto rolling = wr_mag > 0.0;
      if (any(rolling)) {
        V tau = wr * (coef(p, &PairCoeffs::mu_roll) * fn_elastic * lever / wr_mag);
        if (!settings.torsion_torque) tau -= dot(tau, n) * n;
        torque_i = select(rolling, torque_i - tau, torque_i);
        if constexpr (!IsWall) torque_j = select(rolling, torque_j + tau, torque_j);
      }
    } else if constexpr (R == RollingModel::epsd2) {
      V wr;
      if constexpr (IsWall) {
        wr = g.omega_i * (g.ci / g.dist);
      } else {
        wr = g.omega_i - g.omega_j;
      }
      const D reff = g.r_eff;
      const V wr_t = wr - dot(wr, n) * n;
      const D kr = kt * reff * reff;
      V m = load_history3(history, rolling_offset);
      m += wr_t * (dt * kr);
      const D m_mag = norm(m);
      const D m_max = lane_abs(fn_friction) * reff * coef(p, &PairCoeffs::mu_roll);
      const auto capped = m_mag > m_max;
      if (any(capped)) m = select(capped, m * (m_max / m_mag), m);
      if (update_history) store_history3(history, rolling_offset, m);
      torque_i -= m;
      if constexpr (!IsWall) torque_j += m;
    }

    out.force_i = force;
    out.torque_i = torque_i;
    out.torque_j = torque_j;
    out.fn_elastic = fn_elastic;
    out.fn = fn;
    out.kn = kn;
    out.gamma_n = gamma_n;
  }
};

namespace detail {
template <bool W, NormalModel N, TangentialModel T, RollingModel R, class F>
decltype(auto) pick_cohesion(const ModelSettings& s, F&& f) {
  if (s.cohesion == CohesionModel::sjkr)
    return f.template operator()<ContactLaw<N, T, R, CohesionModel::sjkr, W>>();
  return f.template operator()<ContactLaw<N, T, R, CohesionModel::off, W>>();
}
template <bool W, NormalModel N, TangentialModel T, class F>
decltype(auto) pick_rolling(const ModelSettings& s, F&& f) {
  switch (s.rolling) {
    case RollingModel::cdt:
      return pick_cohesion<W, N, T, RollingModel::cdt>(s, f);
    case RollingModel::epsd2:
      return pick_cohesion<W, N, T, RollingModel::epsd2>(s, f);
    case RollingModel::off:
      break;
  }
  return pick_cohesion<W, N, T, RollingModel::off>(s, f);
}
template <bool W, NormalModel N, class F>
decltype(auto) pick_tangential(const ModelSettings& s, F&& f) {
  switch (s.tangential) {
    case TangentialModel::history:
      return pick_rolling<W, N, TangentialModel::history>(s, f);
    case TangentialModel::no_history:
      return pick_rolling<W, N, TangentialModel::no_history>(s, f);
    case TangentialModel::off:
      break;
  }
  return pick_rolling<W, N, TangentialModel::off>(s, f);
}
}  // namespace detail

/// Calls `f.template operator()<Law>()` with the ContactLaw that `settings` selects, e.g.
/// `with_contact_law<false>(s, [&]<class Law>() { run_pairs<Law>(…); })`. Call it once per
/// run (or per force pass), not per contact.
template <bool IsWall, class F>
decltype(auto) with_contact_law(const ModelSettings& settings, F&& f) {
  if (settings.normal == NormalModel::hooke)
    return detail::pick_tangential<IsWall, NormalModel::hooke>(settings, f);
  return detail::pick_tangential<IsWall, NormalModel::hertz>(settings, f);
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

}  // namespace servodem::contact
