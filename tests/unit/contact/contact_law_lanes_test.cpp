// The pair loop evaluates two contacts at once (Pd2 lanes). Each lane must give exactly the
// bits of the scalar law, for every model combination and on both sides of every branch the
// law takes (sliding or sticking, limitForce clipping, rolling torque capped or not).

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

BasicContactGeometry<Pd2> pack(const ContactGeometry& a, const ContactGeometry& b) {
  auto v2 = [](const Vec3& p, const Vec3& q) {
    return Vec3x2{Pd2(p.x, q.x), Pd2(p.y, q.y), Pd2(p.z, q.z)};
  };
  BasicContactGeometry<Pd2> g;
  g.n = v2(a.n, b.n);
  g.delta_n = Pd2(a.delta_n, b.delta_n);
  g.r_eff = Pd2(a.r_eff, b.r_eff);
  g.m_eff = Pd2(a.m_eff, b.m_eff);
  g.mi = Pd2(a.mi, b.mi);
  g.mj = Pd2(a.mj, b.mj);
  g.ci = Pd2(a.ci, b.ci);
  g.cj = Pd2(a.cj, b.cj);
  g.ri = Pd2(a.ri, b.ri);
  g.rj = Pd2(a.rj, b.rj);
  g.dist = Pd2(a.dist, b.dist);
  g.v_rel = v2(a.v_rel, b.v_rel);
  g.omega_i = v2(a.omega_i, b.omega_i);
  g.omega_j = v2(a.omega_j, b.omega_j);
  return g;
}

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

}  // namespace

TEST_CASE("two-lane contact law: each lane is the scalar law's bits") {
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
        const ContactGeometry g0 = random_geometry(rng), g1 = random_geometry(rng);
        // History: fresh, small or large against the Coulomb cap (both branches).
        std::array<double, 6> h0{}, h1{};
        for (int k = 0; k < hs; ++k) {
          h0[k] = (trial % 3 == 0) ? 0.0 : 1e-5 * (u(rng) - 0.5) * (trial % 3);
          h1[k] = (trial % 5 == 0) ? 0.0 : 1e-4 * (u(rng) - 0.5);
        }
        const bool update = trial % 7 != 0;
        std::array<double, 6> s0 = h0, s1 = h1;  // scalar copies
        ContactResult r0, r1;
        Law::evaluate(c.settings, coeffs[0], g0, 1e-6, hs > 0 ? s0.data() : nullptr, update, r0);
        Law::evaluate(c.settings, coeffs[1], g1, 1e-6, hs > 0 ? s1.data() : nullptr, update, r1);
        BasicContactResult<Pd2> r;
        Law::evaluate(c.settings, PairCoeffsX2{&coeffs[0], &coeffs[1]}, pack(g0, g1), 1e-6,
                      HistoryX2{h0.data(), h1.data()}, update, r);
        REQUIRE(same_bits(r.force_i.lane0(), r0.force_i));
        REQUIRE(same_bits(r.force_i.lane1(), r1.force_i));
        REQUIRE(same_bits(r.torque_i.lane0(), r0.torque_i));
        REQUIRE(same_bits(r.torque_i.lane1(), r1.torque_i));
        REQUIRE(same_bits(r.torque_j.lane0(), r0.torque_j));
        REQUIRE(same_bits(r.torque_j.lane1(), r1.torque_j));
        REQUIRE(same_bits(r.fn.lane0(), r0.fn));
        REQUIRE(same_bits(r.fn.lane1(), r1.fn));
        REQUIRE(same_bits(r.kn.lane1(), r1.kn));
        REQUIRE(same_bits(r.gamma_n.lane0(), r0.gamma_n));
        REQUIRE(same_bits(r.fn_elastic.lane1(), r1.fn_elastic));
        for (int k = 0; k < hs; ++k) {
          REQUIRE(same_bits(h0[k], s0[k]));
          REQUIRE(same_bits(h1[k], s1[k]));
        }
        if constexpr (Law::tangential == TangentialModel::history) {
          // Count which branch lane 0 took: |ft| at the Coulomb cap means sliding.
          const double cap = coeffs[0].mu * std::fabs(r0.fn);
          const Vec3 ft = r0.force_i - r0.fn * g0.n;
          (std::fabs(norm(ft) - cap) < 1e-9 * (cap + 1e-30) ? sliding_lanes : sticking_lanes)++;
        }
      }
    });
  }
  // Both branches of the Coulomb cap were exercised.
  CHECK(sliding_lanes > 100);
  CHECK(sticking_lanes > 100);
}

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
