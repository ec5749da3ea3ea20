// The pair loop evaluates two contacts at once (Pd2 lanes), or four (Pd4, AVX2). Each lane must
// give exactly the bits of the scalar law, for every model combination and on both sides of every
// branch the law takes (sliding or sticking, limitForce clipping, rolling torque capped or not).

#include <doctest/doctest.h>

#include <array>
#include <cstring>
#include <random>
#include <string>

#include "contact/contact_law.h"
#include "util/lanes.h"

using namespace servodem;
using namespace servodem::contact;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

Vec3 random_vec(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

/// A touching pair of spheres, as the pair loop builds it.
ContactGeometry random_geometry(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double ri = 1e-3 * (0.5 + u(rng)), rj = 1e-3 * (0.5 + u(rng));            // [m]
  const double mi = 2500 * 4.19 * ri * ri * ri, mj = 2500 * 4.19 * rj * rj * rj;  // [kg]
  Vec3 d = random_vec(rng, 1.0);
  d = d * (1.0 / norm(d));
  const double dist = (ri + rj) * (1.0 - 0.02 * u(rng));  // overlap up to 2 % [m]
  ContactGeometry g;
  g.r_eff = ri * rj / (ri + rj);
  g.m_eff = mi * mj / (mi + mj);
  g.mi = mi;
  g.mj = mj;
  g.n = d;
  g.delta_n = ri + rj - dist;
  g.ci = ri - 0.5 * g.delta_n;
  g.cj = rj - 0.5 * g.delta_n;
  g.ri = ri;
  g.rj = rj;
  g.dist = dist;
  g.v_rel = random_vec(rng, u(rng) < 0.5 ? 1e-3 : 1.0);    // slow (sticking) or fast [m/s]
  g.omega_i = random_vec(rng, u(rng) < 0.3 ? 0.0 : 50.0);  // [rad/s]
  g.omega_j = random_vec(rng, 50.0);
  return g;
}

/// Lane l holds contact g[l].
template <class P>
BasicContactGeometry<P> pack(const ContactGeometry* g) {
  auto lanes = [&](double ContactGeometry::*field) {
    return P::from([&](int l) { return g[l].*field; });
  };
  auto vectors = [&](Vec3 ContactGeometry::*field) {
    return Vec3Lanes<P>{P::from([&](int l) { return (g[l].*field).x; }),
                        P::from([&](int l) { return (g[l].*field).y; }),
                        P::from([&](int l) { return (g[l].*field).z; })};
  };
  BasicContactGeometry<P> out;
  out.n = vectors(&ContactGeometry::n);
  out.delta_n = lanes(&ContactGeometry::delta_n);
  out.r_eff = lanes(&ContactGeometry::r_eff);
  out.m_eff = lanes(&ContactGeometry::m_eff);
  out.mi = lanes(&ContactGeometry::mi);
  out.mj = lanes(&ContactGeometry::mj);
  out.ci = lanes(&ContactGeometry::ci);
  out.cj = lanes(&ContactGeometry::cj);
  out.ri = lanes(&ContactGeometry::ri);
  out.rj = lanes(&ContactGeometry::rj);
  out.dist = lanes(&ContactGeometry::dist);
  out.v_rel = vectors(&ContactGeometry::v_rel);
  out.omega_i = vectors(&ContactGeometry::omega_i);
  out.omega_j = vectors(&ContactGeometry::omega_j);
  return out;
}

/// The lane register's coefficient and history handles.
inline PairCoeffsX2 coeff_lanes(const PairCoeffs* c, const int* pick, Pd2) {
  return {&c[pick[0]], &c[pick[1]]};
}
inline HistoryX2 history_lanes(std::array<double, 6>* h, Pd2) { return {h[0].data(), h[1].data()}; }
#if defined(__AVX2__)
inline PairCoeffsX4 coeff_lanes(const PairCoeffs* c, const int* pick, Pd4) {
  return {{&c[pick[0]], &c[pick[1]], &c[pick[2]], &c[pick[3]]}};
}
inline HistoryX4 history_lanes(std::array<double, 6>* h, Pd4) {
  return {{h[0].data(), h[1].data(), h[2].data(), h[3].data()}};
}
#endif

struct Case {
  std::string name;
  ModelSettings settings;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (NormalModel nm : {NormalModel::hertz, NormalModel::hooke, NormalModel::hooke_stiffness,
                         NormalModel::hertz_stiffness})
    for (TangentialModel tm :
         {TangentialModel::off, TangentialModel::no_history, TangentialModel::history})
      for (RollingModel rm : {RollingModel::off, RollingModel::cdt, RollingModel::epsd2,
                              RollingModel::epsd, RollingModel::epsd3})
        for (CohesionModel cm : {CohesionModel::off, CohesionModel::sjkr, CohesionModel::sjkr2})
          for (int flags = 0; flags < 4; ++flags) {
            ModelSettings s;
            s.normal = nm;
            s.tangential = tm;
            s.rolling = rm;
            s.cohesion = cm;
            s.limit_force = flags & 1;
            s.tangential_damping = !(flags & 2);
            s.torsion_torque = flags & 2;
            s.tangential_reduce = flags & 1;
            s.kt_to_kn_user = flags & 2;
            s.absolute_damping = flags & 1;
            cases.push_back({"normal " + std::to_string(int(nm)) + " tangential " +
                                 std::to_string(int(tm)) + " rolling " + std::to_string(int(rm)) +
                                 " cohesion " + std::to_string(int(cm)) + " flags " +
                                 std::to_string(flags),
                             s});
          }
  return cases;
}

/// For every model combination, P::width random contacts in one lane register give the
/// scalar law's bits in each lane (force, torques, normal force, stiffness, history).
template <class P>
void check_lanes_against_scalar() {
  constexpr int W = P::width;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int sliding_lanes = 0, sticking_lanes = 0;
  for (const Case& c : all_cases()) {
    CAPTURE(c.name);
    with_contact_law<false>(c.settings, [&]<class Law>() {
      constexpr int hs = Law::history_size;
      for (int trial = 0; trial < 200; ++trial) {
        // Two type pairs: the lanes read different coefficients.
        std::array<PairCoeffs, 2> coeffs{
            make_pair_coeffs(5e6 + 1e8 * u(rng), 0.3 * u(rng), 2e7, 0.25, 0.2 + 0.7 * u(rng),
                             u(rng), 0.3 * u(rng), 1e5 * u(rng), 1.0),
            make_pair_coeffs(1e7, 0.3, 3e7 + 1e8 * u(rng), 0.2, 0.9, 0.1 * u(rng), 0.1,
                             3e5 * u(rng), 0.5)};
        for (PairCoeffs& pc : coeffs) {  // the /stiffness and epsd coefficients
          pc.stiff_kn = 1e3 + 1e4 * u(rng);
          pc.stiff_kt = 1e3 * u(rng);
          pc.stiff_gamma_n = 100.0 * u(rng);
          pc.stiff_gamma_t = 50.0 * u(rng);
          pc.roll_stiffness = 0.5 + 2.0 * u(rng);
          pc.roll_visc = u(rng);
        }
        ContactGeometry g[W];
        int pick[W];
        // History: fresh, small or large against the Coulomb cap (both branches).
        std::array<double, 6> h[W] = {}, scalar_h[W];
        for (int l = 0; l < W; ++l) {
          g[l] = random_geometry(rng);
          pick[l] = (l + trial) % 2;
          for (int k = 0; k < hs; ++k)
            h[l][k] = ((trial + l) % 3 == 0) ? 0.0 : 1e-5 * (u(rng) - 0.5) * (1 + l % 3);
          scalar_h[l] = h[l];
        }
        const bool update = trial % 7 != 0;
        ContactResult scalar[W];
        for (int l = 0; l < W; ++l)
          Law::evaluate(c.settings, coeffs[pick[l]], g[l], 1e-6,
                        hs > 0 ? scalar_h[l].data() : nullptr, update, scalar[l]);
        BasicContactResult<P> r;
        Law::evaluate(c.settings, coeff_lanes(coeffs.data(), pick, P{}), pack<P>(g), 1e-6,
                      history_lanes(h, P{}), update, r);
        for (int l = 0; l < W; ++l) {
          CAPTURE(l);
          REQUIRE(same_bits(r.force_i.lane(l), scalar[l].force_i));
          REQUIRE(same_bits(r.torque_i.lane(l), scalar[l].torque_i));
          REQUIRE(same_bits(r.torque_j.lane(l), scalar[l].torque_j));
          REQUIRE(same_bits(lane_at(r.fn, l), scalar[l].fn));
          REQUIRE(same_bits(lane_at(r.kn, l), scalar[l].kn));
          REQUIRE(same_bits(lane_at(r.gamma_n, l), scalar[l].gamma_n));
          REQUIRE(same_bits(lane_at(r.fn_elastic, l), scalar[l].fn_elastic));
          for (int k = 0; k < hs; ++k) REQUIRE(same_bits(h[l][k], scalar_h[l][k]));
        }
        if constexpr (Law::tangential == TangentialModel::history) {
          // Count which branch lane 0 took: |ft| at the Coulomb cap means sliding.
          const double cap = coeffs[pick[0]].mu * std::fabs(scalar[0].fn);
          const Vec3 ft = scalar[0].force_i - scalar[0].fn * g[0].n;
          (std::fabs(norm(ft) - cap) < 1e-9 * (cap + 1e-30) ? sliding_lanes : sticking_lanes)++;
        }
      }
    });
  }
  // Both branches of the Coulomb cap were exercised.
  CHECK(sliding_lanes > 100);
  CHECK(sticking_lanes > 100);
}

}  // namespace

TEST_CASE("two-lane contact law: each lane is the scalar law's bits") {
  check_lanes_against_scalar<Pd2>();
}

#if defined(__AVX2__)
// Built only into test_contact_avx2 (tests/CMakeLists.txt), which runs where the processor has
// AVX2: the four-lane law of the AVX2 pair kernel.
TEST_CASE("four-lane contact law (AVX2): each lane is the scalar law's bits") {
  check_lanes_against_scalar<Pd4>();
}

TEST_CASE("Pd4: lane operations are the scalar operations") {
  const Pd4 a(1.0 / 3.0, -0.0, 5.0, std::nan("")), b(7.0, 2.0, -3.0, 1.0);
  CHECK(same_bits(lane_at(a + b, 0), 1.0 / 3.0 + 7.0));
  CHECK(same_bits(lane_at(a - b, 1), -0.0 - 2.0));
  CHECK(same_bits(lane_at(a / b, 2), 5.0 / -3.0));
  CHECK(same_bits(lane_at(-a, 1), 0.0));
  CHECK(same_bits(lane_at(lane_sqrt(b), 1), std::sqrt(2.0)));
  CHECK(same_bits(lane_at(lane_abs(b), 2), 3.0));
  CHECK(any(b > Pd4(6.0)));
  CHECK_FALSE(any(b > Pd4(7.0)));
  CHECK_FALSE(any(a > Pd4(1e300, 1e300, 1e300, 0.0)));  // NaN compares false
  const Pd4 s = select(a != Pd4(5.0), Pd4(1.0), Pd4(0.0));
  CHECK(lane_at(s, 0) == 1.0);
  CHECK(lane_at(s, 2) == 0.0);
  CHECK(lane_at(s, 3) == 1.0);  // NaN != 5: true, as scalar !=
  double out[4];
  const double in[4] = {1, 2, 3, 4};
  Pd4::gather(&in[3], &in[2], &in[1], &in[0]).scatter(&out[0], &out[1], &out[2], &out[3]);
  CHECK(out[0] == 4.0);
  CHECK(out[3] == 1.0);
}
#endif

TEST_CASE("Pd2: lane operations are the scalar operations") {
  const Pd2 a(1.0 / 3.0, -0.0), b(7.0, 2.0);
  CHECK(same_bits((a + b).lane0(), 1.0 / 3.0 + 7.0));
  CHECK(same_bits((a - b).lane1(), -0.0 - 2.0));
  CHECK(same_bits((a / b).lane0(), (1.0 / 3.0) / 7.0));
  CHECK(same_bits((-a).lane1(), 0.0));
  CHECK(same_bits(lane_sqrt(b).lane1(), std::sqrt(2.0)));
  CHECK(same_bits(lane_abs(a).lane1(), 0.0));
  const Pd2 s = select(a < b, Pd2(1.0), Pd2(2.0));
  CHECK(s.lane0() == 1.0);
  CHECK(s.lane1() == 1.0);
  CHECK(any(b > Pd2(6.0)));
  CHECK_FALSE(any(b > Pd2(7.0)));
  const Pd2 nan(std::nan(""), 1.0);
  CHECK_FALSE(any(nan > Pd2(0.0, 2.0)));  // NaN compares false, as in scalar code
  CHECK(select(nan != Pd2(0.0), Pd2(1.0), Pd2(0.0)).lane0() == 1.0);
}
