#pragma once
// What every contact sub-model works with: the geometry of a touching contact and its result,
// for one contact (double) or two (Pd2 lanes), and the lane helpers the laws share (the
// coefficients and history of one or two contacts, packed square roots and divisions).

#include <cmath>
#include <cstdint>
#include <cstring>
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
// Per target, as util/lanes.h says: the AVX2 pair kernel includes these too.
inline namespace SERVODEM_ISA {

/// One touching contact, filled by the caller. For walls: j is the wall (infinite mass and
/// radius), so r_eff = R_i, m_eff = m_i, cj = 0, rj = 0, omega_j = 0. D is double for one
/// contact or Pd2 for two (lane 0 and lane 1 each a contact).
template <class D>
struct BasicContactGeometry {
  Vec3Of<D> n;        ///< unit normal from j to i (from the wall into the particle) [-]
  D delta_n = 0;      ///< overlap R_i + R_j - dist (> 0) [m]
  D r_eff = 0;        ///< R* = Ri·Rj/(Ri+Rj); walls: R_i [m]
  D m_eff = 0;        ///< m* = mi·mj/(mi+mj); walls: m_i [kg]
  D mi = 0;           ///< mass of i (epsd rolling inertia) [kg]
  D mj = 0;           ///< mass of j; walls: 0 [kg]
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

/// The geometry of particle i touching a wall (infinite mass and radius, not spinning).
/// n: unit normal from the wall into the particle [-]; delta_n: overlap [m]; dist: centre to
/// the wall's closest point [m] (R_i - δn up to rounding: each caller has its own exact form);
/// ri [m], mi [kg]; v_rel: v_i - v_wall at the contact [m/s]; omega_i [rad/s].
SERVODEM_FORCE_INLINE ContactGeometry wall_geometry(const Vec3& n, double delta_n, double dist,
                                                    double ri, double mi, const Vec3& v_rel,
                                                    const Vec3& omega_i) {
  ContactGeometry g;
  g.n = n;
  g.delta_n = delta_n;
  g.r_eff = ri;
  g.m_eff = mi;
  g.mi = mi;
  g.mj = 0;
  g.ci = ri - 0.5 * delta_n;
  g.cj = 0;
  g.ri = ri;
  g.rj = 0;
  g.dist = dist;
  g.v_rel = v_rel;
  g.omega_i = omega_i;
  g.omega_j = Vec3{};
  return g;
}

/// The geometry of two touching spheres i and j from their centre difference d = x_i - x_j [m]
/// (|d|² = rsq [m²]), radii [m] and masses [kg]: everything but the velocities, which the
/// caller gathers. The one form of the force pass and of every re-evaluation (output), so both
/// see the same bits.
template <class D>
SERVODEM_FORCE_INLINE void set_pair_geometry(BasicContactGeometry<D>& g, const Vec3Of<D>& d, D rsq,
                                             D ri, D rj, D mi, D mj) {
  const D radsum = ri + rj;
  g.r_eff = (ri * rj) / radsum;
  g.m_eff = (mi * mj) / (mi + mj);
  g.mi = mi;
  g.mj = mj;
  const D dist = lane_sqrt(rsq);
  const D inv = 1.0 / dist;
  g.n = d * inv;
  g.delta_n = radsum - dist;
  g.ci = ri - 0.5 * g.delta_n;
  g.cj = rj - 0.5 * g.delta_n;
  g.ri = ri;
  g.rj = rj;
  g.dist = dist;
}

/// The effective mass of one contact when a fix freeze exists [kg]: the other particle's mass
/// if one of them is frozen (LIGGGHTS tests i, then j).
SERVODEM_FORCE_INLINE double frozen_meff(const double* mass, const std::uint32_t* mask,
                                         std::uint32_t freeze_bit, std::uint32_t i,
                                         std::uint32_t j) {
  double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
  if (mask[i] & freeze_bit) meff = mass[j];
  if (mask[j] & freeze_bit) meff = mass[i];
  return meff;
}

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

#if defined(__AVX2__)
/// The coefficients and history of four contacts (lanes 0..3), as PairCoeffsX2 and HistoryX2.
struct PairCoeffsX4 {
  const PairCoeffs* lane[4];
};
struct HistoryX4 {
  double* lane[4];
};
SERVODEM_FORCE_INLINE Pd4 coef(const PairCoeffsX4& p, double PairCoeffs::*field) {
  return Pd4::gather(&(p.lane[0]->*field), &(p.lane[1]->*field), &(p.lane[2]->*field),
                     &(p.lane[3]->*field));
}
SERVODEM_FORCE_INLINE Vec3Lanes<Pd4> load_history3(const HistoryX4& h, int offset) {
  return Vec3Lanes<Pd4>::gather3(h.lane[0] + offset, h.lane[1] + offset, h.lane[2] + offset,
                                 h.lane[3] + offset);
}
SERVODEM_FORCE_INLINE void store_history3(const HistoryX4& h, int offset,
                                          const Vec3Lanes<Pd4>& value) {
  value.scatter3(h.lane[0] + offset, h.lane[1] + offset, h.lane[2] + offset, h.lane[3] + offset);
}
#endif

/// x^e per lane (std::pow has no packed form).
SERVODEM_FORCE_INLINE double lane_pow(double x, double e) { return std::pow(x, e); }
template <class P>
requires(P::width > 1) SERVODEM_FORCE_INLINE P lane_pow(P x, double e) {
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

/// Lanes already use the packed unit: two packed square roots.
template <class P>
requires(P::width > 1) SERVODEM_FORCE_INLINE void sqrt_pair(P s0, P s1, P& r0, P& r1) {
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

}  // namespace SERVODEM_ISA
}  // namespace servodem::contact
