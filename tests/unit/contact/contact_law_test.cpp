#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "contact/contact_law.h"
#include "two_body.h"

using namespace servodem;
using namespace servodem::contact;
using servodem::contact::test::ImpactLog;
using servodem::contact::test::make_sphere;
using servodem::contact::test::run_impact;
using servodem::contact::test::Sphere;

namespace {

constexpr double kGlassY = 48e9;    // [Pa]
constexpr double kGlassNu = 0.2;    // [-]
constexpr double kGlassRho = 2800;  // [kg/m^3]
constexpr double kRadius = 0.01;    // [m]

PairCoeffs glass(double e, double mu = 0.0, double mu_roll = 0.0, double k_coh = 0.0,
                 double char_vel = 1.0) {
  return make_pair_coeffs(kGlassY, kGlassNu, kGlassY, kGlassNu, e, mu, mu_roll, k_coh, char_vel);
}

double rayleigh_glass() { return rayleigh_time(kRadius, kGlassRho, kGlassY, kGlassNu); }

// Normal restitution of a head-on impact at relative speed v_rel [m/s] with time step dt [s].
template <class Law>
double measure_restitution(const ModelSettings& s, const PairCoeffs& p, double dt, double v_rel) {
  Sphere a, b;
  if constexpr (Law::is_wall) {
    a = make_sphere(kRadius, kGlassRho, {0, 0, kRadius}, {0, 0, -v_rel});
  } else {
    a = make_sphere(kRadius, kGlassRho, {kRadius, 0, 0}, {-0.5 * v_rel, 0, 0});
    b = make_sphere(kRadius, kGlassRho, {-kRadius, 0, 0}, {0.5 * v_rel, 0, 0});
  }
  const ImpactLog log = run_impact<Law>(s, p, a, b, dt, 10'000'000);
  REQUIRE(log.separated);
  const double v_after = Law::is_wall ? a.v.z : a.v.x - b.v.x;
  return v_after / v_rel;
}

ModelSettings settings_for(NormalModel n, TangentialModel t) {
  ModelSettings s;
  s.normal = n;
  s.tangential = t;
  return s;
}

}  // namespace

TEST_CASE("time-step helpers follow LIGGGHTS' check/timestep/gran") {
  // Glass, r = 10 mm: G = 20 GPa, π r sqrt(ρ/G) / (0.1631 ν + 0.8766).
  const double expected = 3.14159265358979 * 0.01 * std::sqrt(2800.0 / 20e9) / 0.90922;
  CHECK(rayleigh_glass() == doctest::Approx(expected).epsilon(1e-12));
  CHECK(rayleigh_glass() == doctest::Approx(1.29282e-5).epsilon(1e-5));
  // Self-collision estimate: full mass, R = r/2, Y* = Y/(2(1-ν²)) = 25 GPa.
  const double m = 4.0 / 3.0 * 3.14159265358979 * 1e-6 * 2800.0;
  const double t_h = 2.87 * std::pow(m * m / (0.005 * 25e9 * 25e9 * 20.0), 0.2);
  CHECK(hertz_time(0.01, 2800.0, 48e9, 0.2, 20.0) == doctest::Approx(t_h).epsilon(1e-12));
  // The theory constant 2·sqrt(π)·Γ(7/5)/Γ(9/10)·(15/16)^(2/5) = 2.868.
  CHECK(hertz_contact_time(1.0, 1.0, 1.0, 1.0) == doctest::Approx(2.8683).epsilon(1e-4));
}

TEST_CASE("hertz impact of two glass spheres matches Hertz theory at dt = t_c/100") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                         CohesionModel::off, false>;
  const ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::no_history);
  const PairCoeffs p = glass(1.0);
  CHECK(p.y_eff == doctest::Approx(25e9).epsilon(1e-14));
  CHECK(p.beta == 0.0);

  Sphere a = make_sphere(kRadius, kGlassRho, {kRadius, 0, 0}, {-10, 0, 0});
  Sphere b = make_sphere(kRadius, kGlassRho, {-kRadius, 0, 0}, {10, 0, 0});
  const double v = 20.0, m_eff = 0.5 * a.m, r_eff = 0.5 * kRadius, y_eff = 25e9;
  const double overlap_max =
      std::pow(15.0 * m_eff * v * v / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
  const double force_max = 4.0 / 3.0 * y_eff * std::sqrt(r_eff) * std::pow(overlap_max, 1.5);
  const double t_c = hertz_contact_time(m_eff, r_eff, y_eff, v);

  const ImpactLog log = run_impact<Law>(s, p, a, b, t_c / 100.0, 100'000);
  REQUIRE(log.separated);
  const double duration = log.t_end - log.t_start;
  MESSAGE("Hertz impact: peak force error "
          << (log.peak_fn / force_max - 1) * 100 << " %, peak overlap error "
          << (log.peak_overlap / overlap_max - 1) * 100 << " %, contact time error "
          << (duration / t_c - 1) * 100 << " %");
  CHECK(log.peak_fn == doctest::Approx(force_max).epsilon(0.01));
  CHECK(log.peak_overlap == doctest::Approx(overlap_max).epsilon(0.01));
  CHECK(duration == doctest::Approx(t_c).epsilon(0.01));
  // e = 1: elastic, the spheres leave with their approach speeds.
  CHECK(a.v.x == doctest::Approx(10.0).epsilon(1e-3));
  CHECK(b.v.x == doctest::Approx(-10.0).epsilon(1e-3));
}

TEST_CASE_TEMPLATE_DEFINE("restitution matches the input within 1 % at dt = 0.5 % of t_R", Law,
                          restitution_test) {
  ModelSettings s = settings_for(Law::normal, Law::tangential);
  const double dt = 0.005 * rayleigh_glass();
  for (double e : {0.1, 0.5, 0.9}) {
    const double e_eff = measure_restitution<Law>(s, glass(e), dt, 2.0);
    MESSAGE((Law::normal == NormalModel::hertz ? "hertz" : "hooke")
            << (Law::is_wall ? " wall" : " pair") << " e = " << e << ": measured " << e_eff
            << ", error " << (e_eff / e - 1) * 100 << " %");
    CHECK(e_eff == doctest::Approx(e).epsilon(0.01));
  }
}
TEST_CASE_TEMPLATE_INVOKE(restitution_test,
                          ContactLaw<NormalModel::hertz, TangentialModel::no_history,
                                     RollingModel::off, CohesionModel::off, false>,
                          ContactLaw<NormalModel::hertz, TangentialModel::no_history,
                                     RollingModel::off, CohesionModel::off, true>,
                          ContactLaw<NormalModel::hooke, TangentialModel::no_history,
                                     RollingModel::off, CohesionModel::off, false>,
                          ContactLaw<NormalModel::hooke, TangentialModel::no_history,
                                     RollingModel::off, CohesionModel::off, true>);

TEST_CASE("restitution error grows with the time step (reported, not asserted)") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                         CohesionModel::off, false>;
  const ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::no_history);
  for (double fraction : {0.01, 0.2, 0.4}) {
    const double e_eff = measure_restitution<Law>(s, glass(0.5), fraction * rayleigh_glass(), 20.0);
    MESSAGE("hertz pair e = 0.5, v_rel 20 m/s, dt = " << fraction * 100 << " % of t_R: error "
                                                      << (e_eff / 0.5 - 1) * 100 << " %");
    CHECK(e_eff > 0.0);
  }
  // The glass setup (±10 m/s) at dt = 0.5 % of t_R, for comparison with LIGGGHTS.
  for (double e : {0.1, 0.5, 0.9}) {
    const double e_eff = measure_restitution<Law>(s, glass(e), 0.005 * rayleigh_glass(), 20.0);
    MESSAGE("hertz pair e = " << e << ", v_rel 20 m/s, dt = 0.5 % of t_R: error "
                              << (e_eff / e - 1) * 100 << " %");
    CHECK(e_eff == doctest::Approx(e).epsilon(0.01));
  }
}

TEST_CASE_TEMPLATE_DEFINE("oblique impact on a wall in gross sliding follows rigid-body theory",
                          Law, oblique_test) {
  // The rigid-body formulas assume a repulsive normal force throughout. Without limitForce the
  // damped hertz force turns attractive at the end of the contact, and friction, which uses
  // |Fn|, keeps acting then: the friction impulse exceeds μ·(1+e)·m·v_n. With history, the
  // damping term on sticking steps adds to the Coulomb force as well (as in LIGGGHTS). Both are
  // reported below; the assertion runs with limitForce on (and, for history, damping off).
  for (bool limit_force : {true, false}) {
    ModelSettings s = settings_for(NormalModel::hertz, Law::tangential);
    s.limit_force = limit_force;
    // no_history friction is the damping itself, so it stays on there.
    s.tangential_damping = !(limit_force && Law::tangential == TangentialModel::history);
    const double e = 0.5, mu = 0.1, vn = 1.0, vt = 2.0;
    Sphere a = make_sphere(kRadius, kGlassRho, {0, 0, kRadius}, {vt, 0, -vn});
    Sphere wall;
    const ImpactLog log =
        run_impact<Law>(s, glass(e, mu), a, wall, 0.005 * rayleigh_glass(), 1'000'000);
    REQUIRE(log.separated);
    const double e_eff = a.v.z / vn;  // the contact's own restitution
    const double vt_expected = vt - mu * (1 + e_eff) * vn;
    const double w_expected = 5 * mu * (1 + e_eff) * vn / (2 * kRadius);
    const std::string name = Law::tangential == TangentialModel::history ? "history" : "no_history";
    MESSAGE("oblique, " << name << ", limitForce " << limit_force << ", tangential_damping "
                        << s.tangential_damping << ": e_eff " << e_eff << ", v_t' error "
                        << (a.v.x / vt_expected - 1) * 100 << " %, omega' error "
                        << (a.w.y / w_expected - 1) * 100 << " %");
    if (limit_force) {
      CHECK(a.v.x == doctest::Approx(vt_expected).epsilon(0.01));
      CHECK(a.w.y == doctest::Approx(w_expected).epsilon(0.01));
      CHECK(e_eff > e);  // no attractive phase: the rebound is stronger
    } else {
      CHECK(a.w.y > w_expected);
    }
    CHECK(a.v.y == 0.0);
    CHECK(a.w.x == 0.0);
    CHECK(a.w.z == 0.0);
  }
}
TEST_CASE_TEMPLATE_INVOKE(oblique_test,
                          ContactLaw<NormalModel::hertz, TangentialModel::history,
                                     RollingModel::off, CohesionModel::off, true>,
                          ContactLaw<NormalModel::hertz, TangentialModel::no_history,
                                     RollingModel::off, CohesionModel::off, true>);

TEST_CASE("swapping i and j negates the force bit for bit, for every pair law") {
  std::mt19937_64 rng(20240611);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  auto random_vec = [&](double scale) {
    return Vec3{uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)};
  };
  PairCoeffs p = make_pair_coeffs(7e7, 0.3, 2e8, 0.25, 0.37, 0.41, 0.13, 3e4, 1.3);
  p.stiff_kn = 2e3;  // hooke/stiffness [N/m], read as [N/m^2] by hertz/stiffness
  p.stiff_kt = 7e2;
  p.stiff_gamma_n = 30.0;
  p.stiff_gamma_t = 11.0;
  p.roll_stiffness = 1.7;
  p.roll_visc = 0.4;
  int compared = 0;
  for (int sample = 0; sample < 40; ++sample) {
    const double ri = uniform(0.002, 0.01), rj = uniform(0.002, 0.01);
    Vec3 dir = random_vec(1.0);
    dir /= norm(dir);
    const Vec3 xj = random_vec(0.05);
    const Vec3 xi = xj + (ri + rj) * uniform(0.9, 0.999) * dir;
    const Vec3 d = xi - xj;
    const double dist = norm(d);
    const double mi = uniform(1e-4, 1e-2), mj = uniform(1e-4, 1e-2);
    ContactGeometry g;
    g.n = d / dist;
    g.delta_n = ri + rj - dist;
    g.r_eff = ri * rj / (ri + rj);
    g.m_eff = mi * mj / (mi + mj);
    g.mi = mi;
    g.mj = mj;
    g.ci = ri - 0.5 * g.delta_n;
    g.cj = rj - 0.5 * g.delta_n;
    g.ri = ri;
    g.rj = rj;
    g.dist = dist;
    g.v_rel = random_vec(2.0) - random_vec(2.0);
    g.omega_i = random_vec(20.0);
    g.omega_j = random_vec(20.0);
    ContactGeometry h = g;  // the same contact seen from j
    h.n = -g.n;
    std::swap(h.ci, h.cj);
    std::swap(h.ri, h.rj);
    std::swap(h.mi, h.mj);
    h.v_rel = -g.v_rel;
    std::swap(h.omega_i, h.omega_j);
    double hist0[6];
    for (double& v : hist0) v = uniform(-1e-5, 1e-5);
    for (NormalModel nm : {NormalModel::hertz, NormalModel::hooke, NormalModel::hooke_stiffness,
                           NormalModel::hertz_stiffness})
      for (TangentialModel tm :
           {TangentialModel::off, TangentialModel::no_history, TangentialModel::history})
        for (RollingModel rm : {RollingModel::off, RollingModel::cdt, RollingModel::epsd2,
                                RollingModel::epsd, RollingModel::epsd3})
          for (CohesionModel cm : {CohesionModel::off, CohesionModel::sjkr, CohesionModel::sjkr2})
            for (bool reduce : {false, true}) {
              ModelSettings s;
              s.normal = nm;
              s.tangential = tm;
              s.rolling = rm;
              s.cohesion = cm;
              s.tangential_reduce = reduce;
              double hist_ij[6], hist_ji[6];
              for (int k = 0; k < 6; ++k) {
                hist_ij[k] = hist0[k];
                hist_ji[k] = -hist0[k];
              }
              ContactResult r_ij, r_ji;
              with_contact_law<false>(s, [&]<class Law>() {
                Law::evaluate(s, p, g, 1e-6, hist_ij, true, r_ij);
                Law::evaluate(s, p, h, 1e-6, hist_ji, true, r_ji);
              });
              INFO("sample " << sample << " normal " << int(nm) << " tangential " << int(tm)
                             << " rolling " << int(rm) << " cohesion " << int(cm) << " reduce "
                             << reduce);
              REQUIRE(r_ji.force_i == -r_ij.force_i);
              REQUIRE(r_ji.torque_i == r_ij.torque_j);
              REQUIRE(r_ji.torque_j == r_ij.torque_i);
              for (int k = 0; k < s.history_size(); ++k) REQUIRE(hist_ji[k] == -hist_ij[k]);
              REQUIRE(norm(r_ij.force_i) > 0.0);
              ++compared;
            }
  }
  CHECK(compared == 40 * 360);
}

namespace {

// A glass pair contact along z with R* = 5 mm, m* = m/2, overlap 1e-5 m, at rest.
ContactGeometry resting_pair(double overlap = 1e-5) {
  const double m = 4.0 / 3.0 * std::numbers::pi * 1e-6 * kGlassRho;
  ContactGeometry g;
  g.n = {0, 0, 1};
  g.delta_n = overlap;
  g.r_eff = 0.5 * kRadius;
  g.m_eff = 0.5 * m;
  g.ci = g.cj = kRadius - 0.5 * overlap;
  g.ri = g.rj = kRadius;
  g.dist = 2 * kRadius - overlap;
  return g;
}

}  // namespace

TEST_CASE("hertz stiffness and damping are LIGGGHTS' formulas") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::off, RollingModel::off,
                         CohesionModel::off, false>;
  const ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::off);
  const PairCoeffs p = glass(0.5);
  ContactGeometry g = resting_pair();
  g.v_rel = {0, 0, -0.5};
  ContactResult out;
  Law::evaluate(s, p, g, 1e-7, nullptr, true, out);
  const double a = std::sqrt(g.r_eff * g.delta_n);
  const double beta = std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI);
  const double kn = 4.0 / 3.0 * 25e9 * a;
  const double gamma_n = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * 25e9 * a * g.m_eff);
  CHECK(out.kn == doctest::Approx(kn).epsilon(1e-14));
  CHECK(out.gamma_n == doctest::Approx(gamma_n).epsilon(1e-14));
  CHECK(out.fn_elastic == doctest::Approx(kn * 1e-5).epsilon(1e-14));
  CHECK(out.force_i.z == doctest::Approx(kn * 1e-5 + gamma_n * 0.5).epsilon(1e-14));
  CHECK(out.force_i.x == 0.0);
  // limitForce: a separating contact with strong damping pulls, unless limited.
  g.v_rel = {0, 0, 50.0};
  Law::evaluate(s, p, g, 1e-7, nullptr, true, out);
  CHECK(out.force_i.z < 0.0);
  ModelSettings limited = s;
  limited.limit_force = true;
  Law::evaluate(limited, p, g, 1e-7, nullptr, true, out);
  CHECK(out.force_i.z == 0.0);
}

TEST_CASE("tangential history is projected onto the tangent plane and capped at Coulomb") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::history, RollingModel::off,
                         CohesionModel::off, false>;
  const ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::history);
  const PairCoeffs p = glass(0.5, 1.0);
  const ContactGeometry g = resting_pair();
  const double a = std::sqrt(g.r_eff * g.delta_n);
  const double kt = 8.0 * p.g_eff * a;
  ContactResult out;

  SUBCASE("projection drops the normal part without restoring the length") {
    double hist[3] = {1e-7, 0.0, 5e-8};
    Law::evaluate(s, p, g, 1e-7, hist, true, out);
    CHECK(hist[0] == 1e-7);
    CHECK(hist[1] == 0.0);
    CHECK(hist[2] == 0.0);
    CHECK(out.force_i.x == doctest::Approx(-kt * 1e-7).epsilon(1e-14));
    CHECK(out.torque_i.y == doctest::Approx(g.ci * kt * 1e-7).epsilon(1e-14));
    CHECK(out.torque_j.y == doctest::Approx(g.cj * kt * 1e-7).epsilon(1e-14));
  }
  SUBCASE("no update during setup") {
    double hist[3] = {1e-7, 0.0, 5e-8};
    Law::evaluate(s, p, g, 1e-7, hist, false, out);
    CHECK(hist[2] == 5e-8);
  }
  SUBCASE("sticking: spring plus damping") {
    ContactGeometry moving = g;
    moving.v_rel = {0.01, 0, 0};
    double hist[3] = {1e-8, 0.0, 0.0};
    Law::evaluate(s, p, moving, 1e-7, hist, true, out);
    CHECK(hist[0] == doctest::Approx(1e-8 + 0.01 * 1e-7).epsilon(1e-14));
    const double gamma_t = out.gamma_n * std::sqrt(4.0 * p.g_eff / p.y_eff);
    CHECK(out.force_i.x == doctest::Approx(-kt * hist[0] - gamma_t * 0.01).epsilon(1e-12));
  }
  SUBCASE("sliding: capped at mu|Fn|, history rescaled, no damping") {
    const PairCoeffs slippery = glass(0.5, 0.1);
    ContactGeometry moving = g;
    moving.v_rel = {0.3, 0, 0};
    double hist[3] = {1e-4, 0.0, 0.0};
    Law::evaluate(s, slippery, moving, 1e-7, hist, true, out);
    const double fn = out.force_i.z;
    CHECK(fn == doctest::Approx(out.fn_elastic).epsilon(1e-14));
    CHECK(out.force_i.x == doctest::Approx(-0.1 * fn).epsilon(1e-14));
    CHECK(out.force_i.y == 0.0);
    CHECK(hist[0] == doctest::Approx(0.1 * fn / kt).epsilon(1e-14));
  }
}

TEST_CASE("no_history friction is viscous, capped at mu|Fn|") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                         CohesionModel::off, false>;
  const ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::no_history);
  ContactGeometry g = resting_pair();
  g.v_rel = {1e-6, 0, 0};
  ContactResult out;
  Law::evaluate(s, glass(0.5, 0.5), g, 1e-7, nullptr, true, out);
  const double gamma_t = out.gamma_n * std::sqrt(4.0 * glass(0.5).g_eff / 25e9);
  CHECK(out.force_i.x == doctest::Approx(-gamma_t * 1e-6).epsilon(1e-12));
  g.v_rel = {3.0, 0, 0};
  Law::evaluate(s, glass(0.5, 0.5), g, 1e-7, nullptr, true, out);
  CHECK(out.force_i.x == doctest::Approx(-0.5 * out.force_i.z).epsilon(1e-14));
  // Spin enters through n × (ci ωi + cj ωj): ωi = (0, 2, 0) gives +2 ci along x.
  g.v_rel = {};
  g.omega_i = {0, 1e-4, 0};
  Law::evaluate(s, glass(0.5, 0.5), g, 1e-7, nullptr, true, out);
  CHECK(out.force_i.x == doctest::Approx(gamma_t * g.ci * 1e-4).epsilon(1e-12));
}

TEST_CASE("cdt rolling torque: mu_r kn dn R* along the relative rotation, torsion removed") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::off, RollingModel::cdt,
                         CohesionModel::off, false>;
  ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::off);
  s.rolling = RollingModel::cdt;
  const PairCoeffs p = glass(0.5, 0.0, 0.2);
  ContactGeometry g = resting_pair();
  g.omega_i = {0, 5, 1};
  g.omega_j = {0, 1, 0};
  ContactResult out;
  Law::evaluate(s, p, g, 1e-7, nullptr, true, out);
  const double tau = 0.2 * out.fn_elastic * g.r_eff;
  const double wmag = std::sqrt(16.0 + 1.0);
  CHECK(out.torque_i.y == doctest::Approx(-tau * 4 / wmag).epsilon(1e-14));
  CHECK(out.torque_i.z == 0.0);
  CHECK(out.torque_j.y == doctest::Approx(tau * 4 / wmag).epsilon(1e-14));
  s.torsion_torque = true;
  Law::evaluate(s, p, g, 1e-7, nullptr, true, out);
  CHECK(out.torque_i.z == doctest::Approx(-tau / wmag).epsilon(1e-14));
  CHECK(norm(out.torque_i) == doctest::Approx(tau).epsilon(1e-14));
  // Walls: lever arm c_i instead of R*, direction of ω_i.
  using WallLaw = ContactLaw<NormalModel::hertz, TangentialModel::off, RollingModel::cdt,
                             CohesionModel::off, true>;
  s.torsion_torque = false;
  ContactGeometry w = resting_pair();
  w.r_eff = kRadius;
  w.dist = kRadius - w.delta_n;
  w.cj = 0.0;
  w.omega_i = {0, 3, 0};
  w.omega_j = {};
  WallLaw::evaluate(s, p, w, 1e-7, nullptr, true, out);
  CHECK(out.torque_i.y == doctest::Approx(-0.2 * out.fn_elastic * w.ci).epsilon(1e-14));
  CHECK(out.torque_j == Vec3{});
}

TEST_CASE("epsd2 rolling spring: kr = kt R*², capped at |Fn| R* mu_r, stored back") {
  using Law = ContactLaw<NormalModel::hertz, TangentialModel::history, RollingModel::epsd2,
                         CohesionModel::off, false>;
  ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::history);
  s.rolling = RollingModel::epsd2;
  CHECK(s.history_size() == 6);
  const PairCoeffs p = glass(0.5, 0.0, 0.2);  // μ = 0: no tangential torque
  ContactGeometry g = resting_pair();
  g.omega_i = {0, 2, 7};  // the part along n (z) does not load the spring
  g.omega_j = {0, 1, 0};
  const double a = std::sqrt(g.r_eff * g.delta_n);
  const double kr = 8.0 * p.g_eff * a * g.r_eff * g.r_eff;
  const double dt = 1e-7;
  double hist[6] = {};
  ContactResult out;
  Law::evaluate(s, p, g, dt, hist, true, out);
  CHECK(out.torque_i.y == doctest::Approx(-kr * dt * 1.0).epsilon(1e-14));
  CHECK(out.torque_j.y == doctest::Approx(kr * dt * 1.0).epsilon(1e-14));
  CHECK(out.torque_i.z == 0.0);
  CHECK(hist[4] == doctest::Approx(kr * dt).epsilon(1e-14));
  // A loaded spring is capped at |Fn| R* mu_r and the cap is stored.
  hist[3] = 0.0;
  hist[4] = 1.0;
  hist[5] = 0.0;
  Law::evaluate(s, p, g, dt, hist, true, out);
  const double cap = out.force_i.z * g.r_eff * 0.2;
  CHECK(out.torque_i.y == doctest::Approx(-cap).epsilon(1e-14));
  CHECK(hist[4] == doctest::Approx(cap).epsilon(1e-14));
}

TEST_CASE("sjkr cohesion attracts with k_coh times the contact area") {
  using Pair = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                          CohesionModel::sjkr, false>;
  using PairDry = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                             CohesionModel::off, false>;
  using Wall = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                          CohesionModel::sjkr, true>;
  using WallDry = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                             CohesionModel::off, true>;
  ModelSettings s = settings_for(NormalModel::hertz, TangentialModel::no_history);
  s.cohesion = CohesionModel::sjkr;
  const double k_coh = 3e5;
  const PairCoeffs p = glass(0.5, 0.5, 0.0, k_coh);
  const ContactGeometry g = resting_pair(1e-4);
  ContactResult wet, dry;
  Pair::evaluate(s, p, g, 1e-7, nullptr, true, wet);
  PairDry::evaluate(s, p, g, 1e-7, nullptr, true, dry);
  // Equal spheres: the overlap lens has radius² = R² - (dist/2)².
  const double area = M_PI * (kRadius * kRadius - 0.25 * g.dist * g.dist);
  CHECK(wet.force_i.z - dry.force_i.z == doctest::Approx(-k_coh * area).epsilon(1e-9));

  ContactGeometry w = resting_pair(1e-4);
  w.r_eff = kRadius;
  w.dist = kRadius - w.delta_n;
  w.cj = 0.0;
  w.rj = 0.0;
  Wall::evaluate(s, p, w, 1e-7, nullptr, true, wet);
  WallDry::evaluate(s, p, w, 1e-7, nullptr, true, dry);
  const double wall_area = M_PI * (kRadius * kRadius - w.dist * w.dist);
  CHECK(wet.force_i.z - dry.force_i.z == doctest::Approx(-k_coh * wall_area).epsilon(1e-9));

  // tangential_reduce on: friction sees Fn + F_coh (smaller) in gross sliding.
  ContactGeometry sliding = g;
  sliding.v_rel = {50.0, 0, 0};
  Pair::evaluate(s, p, sliding, 1e-7, nullptr, true, wet);
  CHECK(wet.force_i.x == doctest::Approx(-0.5 * wet.fn).epsilon(1e-14));
  s.tangential_reduce = true;
  Pair::evaluate(s, p, sliding, 1e-7, nullptr, true, wet);
  CHECK(wet.force_i.x == doctest::Approx(-0.5 * std::fabs(wet.force_i.z)).epsilon(1e-12));
}

TEST_CASE("with_contact_law picks the instantiation of the settings") {
  ModelSettings s;
  s.normal = NormalModel::hooke;
  s.tangential = TangentialModel::history;
  s.rolling = RollingModel::epsd2;
  s.cohesion = CohesionModel::sjkr;
  const std::string picked = with_contact_law<true>(s, []<class Law>() {
    return std::to_string(int(Law::normal)) + std::to_string(int(Law::tangential)) +
           std::to_string(int(Law::rolling)) + std::to_string(int(Law::cohesion)) +
           std::to_string(Law::is_wall) + std::to_string(Law::history_size);
  });
  CHECK(picked == "122116");
  CHECK(ModelSettings{}.history_size() == 0);
}

TEST_CASE("hooke stiffness and damping are LIGGGHTS' formulas") {
  using Law = ContactLaw<NormalModel::hooke, TangentialModel::history, RollingModel::off,
                         CohesionModel::off, false>;
  ModelSettings s = settings_for(NormalModel::hooke, TangentialModel::history);
  const double v_char = 1.7, e = 0.4;
  const PairCoeffs p = glass(e, 1.0, 0.0, 0.0, v_char);
  ContactGeometry g = resting_pair();
  g.v_rel = {0.2, 0, -0.5};
  const double sqrt_r = std::sqrt(g.r_eff), y = 25e9;
  const double kn = 16.0 / 15.0 * sqrt_r * y *
                    std::pow(15.0 * g.m_eff * v_char * v_char / (16.0 * sqrt_r * y), 0.2);
  const double log_e = std::log(e);
  const double gamma_n =
      std::sqrt(4.0 * g.m_eff * kn * log_e * log_e / (log_e * log_e + M_PI * M_PI));
  double hist[3] = {};
  ContactResult out;
  Law::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.kn == doctest::Approx(kn).epsilon(1e-13));
  CHECK(out.gamma_n == doctest::Approx(gamma_n).epsilon(1e-13));
  // kt = kn (γt = γn) by default.
  CHECK(out.force_i.x == doctest::Approx(-kn * 0.2e-7 - gamma_n * 0.2).epsilon(1e-12));
  s.kt_to_kn_user = true;
  hist[0] = 0.0;
  Law::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.force_i.x == doctest::Approx(-2.0 / 7.0 * kn * 0.2e-7 - gamma_n * 0.2).epsilon(1e-12));
  s.tangential_damping = false;
  hist[0] = 0.0;
  Law::evaluate(s, p, g, 1e-7, hist, true, out);
  CHECK(out.force_i.x == doctest::Approx(-2.0 / 7.0 * kn * 0.2e-7).epsilon(1e-12));
}
