// The contact models whose constants come from the script (hooke/stiffness, hertz/stiffness),
// the epsd/epsd3 rolling spring-dashpot and sjkr2 cohesion: LIGGGHTS' formulas, and two-body
// impacts against the theory of a linear and a Hertz spring.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "contact/contact_law.h"
#include "two_body.h"

using namespace servodem;
using namespace servodem::contact;
using servodem::contact::test::ImpactLog;
using servodem::contact::test::make_sphere;
using servodem::contact::test::run_impact;
using servodem::contact::test::Sphere;

namespace {

constexpr double kRadius = 0.001;  // [m]
constexpr double kRho = 2500;      // [kg/m^3]

template <NormalModel N, TangentialModel T = TangentialModel::off,
          RollingModel R = RollingModel::off, CohesionModel C = CohesionModel::off,
          bool IsWall = false>
using Law = ContactLaw<normal_kernel(N), T, rolling_kernel(R), C, IsWall>;

ModelSettings settings_for(NormalModel n, TangentialModel t = TangentialModel::off) {
  ModelSettings s;
  s.normal = n;
  s.tangential = t;
  return s;
}

PairCoeffs stiffness(double kn, double kt, double gamma_n, double gamma_t, double mu = 0.0) {
  PairCoeffs p;
  p.stiff_kn = kn;
  p.stiff_kt = kt;
  p.stiff_gamma_n = gamma_n;
  p.stiff_gamma_t = gamma_t;
  p.mu = mu;
  return p;
}

// Two equal spheres of radius R, centres along z at distance 2R - overlap, both masses set.
ContactGeometry resting_pair(double overlap) {
  const double m = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius * kRho;
  ContactGeometry g;
  g.n = {0, 0, 1};
  g.delta_n = overlap;
  g.r_eff = 0.5 * kRadius;
  g.m_eff = 0.5 * m;
  g.mi = g.mj = m;
  g.ci = g.cj = kRadius - 0.5 * overlap;
  g.ri = g.rj = kRadius;
  g.dist = 2 * kRadius - overlap;
  return g;
}

// A head-on impact of two equal spheres at relative speed v [m/s]: the log and e = -v'/v.
template <class L>
ImpactLog head_on(const ModelSettings& s, const PairCoeffs& p, double v, double dt,
                  double& restitution) {
  Sphere a = make_sphere(kRadius, kRho, {kRadius, 0, 0}, {-0.5 * v, 0, 0});
  Sphere b = make_sphere(kRadius, kRho, {-kRadius, 0, 0}, {0.5 * v, 0, 0});
  const ImpactLog log = run_impact<L>(s, p, a, b, dt, 10'000'000);
  restitution = (a.v.x - b.v.x) / v;
  return log;
}

}  // namespace

TEST_CASE("hooke/stiffness: kn, kt as given, gamma times m* unless absolute_damping") {
  using L = Law<NormalModel::hooke_stiffness, TangentialModel::history>;
  ModelSettings s = settings_for(NormalModel::hooke_stiffness, TangentialModel::history);
  const PairCoeffs p = stiffness(2000.0, 800.0, 40.0, 15.0, 1.0);
  ContactGeometry g = resting_pair(1e-5);
  g.v_rel = {0.2, 0, -0.5};
  double hist[3] = {};
  ContactResult out;
  L::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.kn == 2000.0);
  CHECK(out.gamma_n == g.m_eff * 40.0);
  CHECK(out.fn == doctest::Approx(2000.0 * 1e-5 + g.m_eff * 40.0 * 0.5).epsilon(1e-14));
  // ξ = 0.2 m/s · dt: the tangential spring is kt, its dashpot m*·gammat.
  CHECK(out.force_i.x == doctest::Approx(-800.0 * 0.2e-7 - g.m_eff * 15.0 * 0.2).epsilon(1e-13));

  s.absolute_damping = true;
  hist[0] = 0.0;
  L::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.gamma_n == 40.0);
  CHECK(out.force_i.x == doctest::Approx(-800.0 * 0.2e-7 - 15.0 * 0.2).epsilon(1e-13));

  s.tangential_damping = false;
  hist[0] = 0.0;
  L::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.force_i.x == doctest::Approx(-800.0 * 0.2e-7).epsilon(1e-13));

  // limitForce: a fast separation would pull; the normal force stops at 0.
  g.v_rel = {0, 0, 5.0};
  s.limit_force = true;
  L::evaluate(s, p, g, 1e-7, hist, false, out);
  CHECK(out.fn == 0.0);
}

TEST_CASE("hooke/stiffness impact: duration and restitution of a damped linear spring") {
  using L = Law<NormalModel::hooke_stiffness>;
  const double kn = 5000.0, v = 0.5;
  const double m = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius * kRho;
  const double m_eff = 0.5 * m;
  for (bool absolute : {false, true}) {
    CAPTURE(absolute);
    ModelSettings s = settings_for(NormalModel::hooke_stiffness);
    s.absolute_damping = absolute;
    // The same dashpot γ = 2e-2 kg/s either way: m*·gamman or gamman_abs.
    const double gamma = 2e-2;
    const PairCoeffs p = stiffness(kn, 0.0, absolute ? gamma : gamma / m_eff, 0.0);
    // m* x'' + γ x' + kn x = 0: half a damped period, e = exp(-γ/(2m*)·t_c).
    const double omega_d = std::sqrt(kn / m_eff - std::pow(gamma / (2 * m_eff), 2));
    const double t_c = std::numbers::pi / omega_d;
    const double e_theory = std::exp(-gamma / (2 * m_eff) * t_c);
    double e = 0.0;
    const ImpactLog log = head_on<L>(s, p, v, t_c / 4000, e);
    REQUIRE(log.separated);
    CHECK(log.t_end - log.t_start == doctest::Approx(t_c).epsilon(1e-3));
    CHECK(e == doctest::Approx(e_theory).epsilon(1e-3));
    CHECK(e < 0.95);  // the dashpot did act
  }
}

TEST_CASE("hertz/stiffness: every constant times sqrt(R* dn), gamma times m* as well") {
  using L = Law<NormalModel::hertz_stiffness, TangentialModel::history>;
  static_assert(L::normal == NormalModel::hooke_stiffness);  // the shared kernel
  ModelSettings s = settings_for(NormalModel::hertz_stiffness, TangentialModel::history);
  const PairCoeffs p = stiffness(3e7, 1e7, 4e4, 1e4, 1.0);
  ContactGeometry g = resting_pair(2e-5);
  g.v_rel = {0.2, 0, -0.5};
  const double poly = std::sqrt(g.r_eff * g.delta_n);
  double hist[3] = {};
  ContactResult out;
  L::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.kn == doctest::Approx(poly * 3e7).epsilon(1e-15));
  CHECK(out.gamma_n == doctest::Approx(poly * g.m_eff * 4e4).epsilon(1e-15));
  CHECK(out.force_i.x ==
        doctest::Approx(-poly * 1e7 * 0.2e-7 - poly * g.m_eff * 1e4 * 0.2).epsilon(1e-13));
  // absolute_damping belongs to hooke/stiffness; the parser rejects it here, the kernel
  // does not read it.
  s.absolute_damping = true;
  hist[0] = 0.0;
  ContactResult again;
  L::evaluate(s, p, g, 1e-7, hist, true, again);
  CHECK(again.gamma_n == out.gamma_n);
}

TEST_CASE("hertz/stiffness with kn = 4/3 Y* is Hertz: the elastic impact lasts Hertz' time") {
  using L = Law<NormalModel::hertz_stiffness>;
  const double y_eff = 2e7, v = 0.5;
  const ModelSettings s = settings_for(NormalModel::hertz_stiffness);
  const PairCoeffs p = stiffness(4.0 / 3.0 * y_eff, 0.0, 0.0, 0.0);
  const double m = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius * kRho;
  const double t_c = hertz_contact_time(0.5 * m, 0.5 * kRadius, y_eff, v);
  double e = 0.0;
  const ImpactLog log = head_on<L>(s, p, v, t_c / 4000, e);
  REQUIRE(log.separated);
  CHECK(log.t_end - log.t_start == doctest::Approx(t_c).epsilon(1e-3));
  CHECK(e == doctest::Approx(1.0).epsilon(1e-6));
  // The peak overlap of an elastic Hertz impact: (15 m* v² / (16 Y* sqrt(R*)))^(2/5).
  const double peak =
      std::pow(15.0 * 0.5 * m * v * v / (16.0 * y_eff * std::sqrt(0.5 * kRadius)), 0.4);
  CHECK(log.peak_overlap == doctest::Approx(peak).epsilon(1e-4));
}

TEST_CASE("epsd rolling: kr = 2.25 kn mu_r² R*², a dashpot below the cap, none at it") {
  using L = Law<NormalModel::hooke_stiffness, TangentialModel::off, RollingModel::epsd>;
  ModelSettings s = settings_for(NormalModel::hooke_stiffness);
  s.rolling = RollingModel::epsd;
  CHECK(s.history_size() == 3);
  PairCoeffs p = stiffness(2000.0, 0.0, 0.0, 0.0);
  p.mu_roll = 0.3;
  p.roll_stiffness = 2.25;
  p.roll_visc = 0.4;
  ContactGeometry g = resting_pair(1e-5);
  g.omega_i = {0, 2, 7};  // the part along n (z) is torsion: dropped
  g.omega_j = {0, 1, 0};
  const double kr = 2.25 * 2000.0 * 0.3 * 0.3 * g.r_eff * g.r_eff;
  const double red = g.mi * kRadius * kRadius;
  const double inertia = 1.4 * red * red / (2 * red);
  const double c_r = 0.4 * 2.0 * std::sqrt(inertia * kr);
  const double dt = 1e-7;
  double hist[3] = {};
  ContactResult out;
  L::evaluate(s, p, g, dt, hist, true, out);
  CHECK(hist[1] == doctest::Approx(kr * dt).epsilon(1e-14));  // only the spring is stored
  CHECK(out.torque_i.y == doctest::Approx(-(kr * dt + c_r)).epsilon(1e-13));
  CHECK(out.torque_j.y == doctest::Approx(kr * dt + c_r).epsilon(1e-13));
  CHECK(out.torque_i.z == 0.0);
  // torsionTorque on: the spin along n loads the spring too.
  s.torsion_torque = true;
  hist[1] = 0.0;
  L::evaluate(s, p, g, dt, hist, true, out);
  CHECK(hist[2] == doctest::Approx(kr * dt * 7.0).epsilon(1e-14));
  CHECK(out.torque_i.z == doctest::Approx(-(kr * dt + c_r) * 7.0).epsilon(1e-13));
  // A loaded spring is capped at |Fn| R* mu_r, stored capped, without the dashpot.
  s.torsion_torque = false;
  hist[0] = hist[2] = 0.0;
  hist[1] = 1.0;
  L::evaluate(s, p, g, dt, hist, true, out);
  const double cap = out.fn * g.r_eff * 0.3;
  CHECK(out.torque_i.y == doctest::Approx(-cap).epsilon(1e-14));
  CHECK(hist[1] == doctest::Approx(cap).epsilon(1e-14));
  // Walls: the spin is ω_i scaled by the lever arm over the distance, I = 1.4 m R².
  using W = Law<NormalModel::hooke_stiffness, TangentialModel::off, RollingModel::epsd,
                CohesionModel::off, true>;
  ContactGeometry w =
      wall_geometry({0, 0, 1}, 1e-5, kRadius - 1e-5, kRadius, g.mi, Vec3{}, Vec3{0, 3, 0});
  const double kr_w = 2.25 * 2000.0 * 0.3 * 0.3 * kRadius * kRadius;
  const double wr = 3.0 * w.ci / w.dist;
  const double c_w = 0.4 * 2.0 * std::sqrt(1.4 * g.mi * kRadius * kRadius * kr_w);
  hist[0] = hist[1] = hist[2] = 0.0;
  W::evaluate(s, p, w, dt, hist, true, out);
  CHECK(out.torque_i.y == doctest::Approx(-(kr_w * dt + c_w) * wr).epsilon(1e-13));
}

TEST_CASE("epsd3 is epsd with the script's rollingStiffness as kr's prefactor") {
  ModelSettings s = settings_for(NormalModel::hertz);
  s.rolling = RollingModel::epsd3;
  CHECK(s.history_size() == 3);
  CHECK(rolling_kernel(s.rolling) == RollingModel::epsd);
  PairCoeffs p = make_pair_coeffs(5e7, 0.3, 5e7, 0.3, 0.6, 0.0, 0.2, 0.0, 0.0);
  p.roll_visc = 0.0;
  ContactGeometry g = resting_pair(1e-5);
  g.omega_i = {1, 0, 0};
  const double dt = 1e-7;
  double torque[2];
  for (double c : {2.25, 0.7}) {
    p.roll_stiffness = c;
    double hist[3] = {};
    ContactResult out;
    Law<NormalModel::hertz, TangentialModel::off, RollingModel::epsd3>::evaluate(s, p, g, dt, hist,
                                                                                 true, out);
    const double kr = c * out.kn * 0.2 * 0.2 * g.r_eff * g.r_eff;
    CHECK(out.torque_i.x == doctest::Approx(-kr * dt).epsilon(1e-14));
    torque[c == 2.25 ? 0 : 1] = out.torque_i.x;
  }
  CHECK(torque[1] / torque[0] == doctest::Approx(0.7 / 2.25).epsilon(1e-14));
}

TEST_CASE("sjkr2 cohesion: k_coh times 2 pi (2R*) dn for pairs, 2 pi R (R - dist) on walls") {
  const double k_coh = 3e5;
  PairCoeffs p = stiffness(2000.0, 0.0, 0.0, 1e3, 0.5);  // a stiff dashpot: sliding
  p.k_coh = k_coh;
  ModelSettings s = settings_for(NormalModel::hooke_stiffness, TangentialModel::no_history);
  s.cohesion = CohesionModel::sjkr2;
  using Pair = Law<NormalModel::hooke_stiffness, TangentialModel::no_history, RollingModel::off,
                   CohesionModel::sjkr2>;
  using Sjkr = Law<NormalModel::hooke_stiffness, TangentialModel::no_history, RollingModel::off,
                   CohesionModel::sjkr>;
  using Wall = Law<NormalModel::hooke_stiffness, TangentialModel::no_history, RollingModel::off,
                   CohesionModel::sjkr2, true>;
  const double overlap = 1e-6;
  const ContactGeometry g = resting_pair(overlap);
  ContactResult wet, sjkr;
  Pair::evaluate(s, p, g, 1e-7, nullptr, true, wet);
  const double area = 2 * std::numbers::pi * kRadius * overlap;  // 2π·(2R*)·δn, 2R* = R
  CHECK(wet.force_i.z - wet.fn == doctest::Approx(-k_coh * area).epsilon(1e-9));
  // At a small overlap the lens area of sjkr is about half of it.
  Sjkr::evaluate(s, p, g, 1e-7, nullptr, true, sjkr);
  CHECK((sjkr.force_i.z - sjkr.fn) / (wet.force_i.z - wet.fn) ==
        doctest::Approx(0.5).epsilon(1e-3));

  const ContactGeometry w =
      wall_geometry({0, 0, 1}, overlap, kRadius - overlap, kRadius, g.mi, Vec3{}, Vec3{});
  Wall::evaluate(s, p, w, 1e-7, nullptr, true, wet);
  CHECK(wet.force_i.z - wet.fn ==
        doctest::Approx(-k_coh * 2 * std::numbers::pi * kRadius * overlap).epsilon(1e-9));

  // tangential_reduce: friction sees Fn + F_coh in gross sliding.
  ContactGeometry sliding = g;
  sliding.v_rel = {50.0, 0, 0};
  Pair::evaluate(s, p, sliding, 1e-7, nullptr, true, wet);
  CHECK(wet.force_i.x == doctest::Approx(-0.5 * wet.fn).epsilon(1e-14));
  s.tangential_reduce = true;
  Pair::evaluate(s, p, sliding, 1e-7, nullptr, true, wet);
  CHECK(wet.force_i.x == doctest::Approx(-0.5 * std::fabs(wet.force_i.z)).epsilon(1e-12));
}
