// Normal damping and the time step (issue 9). The kernels damp with the relative velocity the
// integrator has when forces are computed, v(n+1/2), as LIGGGHTS does. These tests pin what
// that costs in restitution, and why the "full-step" alternatives are not the default:
// - the restitution error, averaged over where in a step the contact begins, is -1.6 % at
//   dt = 20 % of the Rayleigh time (e 0.5); single impacts scatter by ±3 % around that, because
//   the force switches on at a finite overlap (the e 0.9 impact shows the same scatter);
// - a centred (implicit, per contact) damping velocity removes the mean error but softens
//   every loaded contact by 1/(1 + dt·γ/(2m*)), so a bed at rest compresses more at a larger
//   dt; the half-step law keeps Hertz statics exact at any dt.
#include <doctest/doctest.h>

#include <cmath>

#include "contact/contact_law.h"
#include "two_body.h"

using namespace servodem;
using namespace servodem::contact;

namespace {

using WallLaw = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                           CohesionModel::off, true>;
using PairLaw = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                           CohesionModel::off, false>;

// The reference scene's material: r 2 mm, ρ 2500 kg/m³, E 5 MPa, ν 0.45.
constexpr double kR = 0.002, kRho = 2500, kY = 5e6, kNu = 0.45;

PairCoeffs coeffs(double e) { return make_pair_coeffs(kY, kNu, kY, kNu, e, 0, 0, 0, 0); }

/// Mean and largest |error| of the restitution of a head-on impact of two equal spheres at
/// 1 m/s over `phases` contact-onset phases; dt = fraction of the Rayleigh time.
struct Scatter {
  double mean = 0;   ///< mean (e_eff - e)/e [-]
  double worst = 0;  ///< largest |e_eff - e|/e [-]
};

Scatter restitution_error(double e, double fraction, int phases = 32) {
  const double dt = fraction * rayleigh_time(kR, kRho, kY, kNu);
  const ModelSettings s;
  const PairCoeffs p = coeffs(e);
  Scatter out;
  for (int k = 0; k < phases; ++k) {
    const double gap = (2.0 + (k + 0.5) / phases) * 1.0 * dt;  // approach 1 m/s
    test::Sphere a = test::make_sphere(kR, kRho, {kR + 0.5 * gap, 0, 0}, {-0.5, 0, 0});
    test::Sphere b = test::make_sphere(kR, kRho, {-kR - 0.5 * gap, 0, 0}, {0.5, 0, 0});
    const test::ImpactLog log = test::run_impact<PairLaw>(s, p, a, b, dt, 1'000'000);
    REQUIRE(log.separated);
    const double err = ((a.v.x - b.v.x) - e) / e;
    out.mean += err / phases;
    out.worst = std::max(out.worst, std::abs(err));
  }
  return out;
}

/// Overlap [m] of a sphere resting on the plane z = 0 under gravity g [m/s²] after a long
/// settle. `centred` replaces the damping velocity by the per-contact implicit full-step
/// estimate (v + dt/2·F_el/m*)/(1 + dt/2·γ/m*), the candidate that fixes the impact error.
double resting_overlap(double fraction, double g, bool centred) {
  const double dt = fraction * rayleigh_time(kR, kRho, kY, kNu), h = 0.5 * dt;
  const double m = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * kRho;
  const PairCoeffs p = coeffs(0.5);
  const ModelSettings s;
  double z = kR, v = 0, f = 0;
  auto force = [&] {
    f = -m * g;
    const double overlap = kR - z;
    if (overlap <= 0) return;
    ContactGeometry c;
    c.n = Vec3{0, 0, 1};
    c.delta_n = overlap;
    c.r_eff = kR;
    c.m_eff = m;
    c.ci = kR - 0.5 * overlap;
    c.ri = kR;
    c.dist = z;
    double vd = v;
    if (centred) {
      const double a = std::sqrt(kR * overlap);
      const double kn = 4.0 / 3.0 * p.y_eff * a,
                   gamma = p.hertz_damp * std::sqrt(2 * p.y_eff * a * m);
      vd = (v + h * kn * overlap / m) / (1 + h * gamma / m);
    }
    c.v_rel = Vec3{0, 0, vd};
    ContactResult r;
    WallLaw::evaluate(s, p, c, dt, nullptr, true, r);
    f += r.force_i.z;
  };
  force();
  for (int k = 0; k < 200000; ++k) {
    v += h * f / m;
    z += dt * v;
    force();
    v += h * f / m;
  }
  return kR - z;
}

}  // namespace

TEST_CASE("half-step damping: restitution error against dt, averaged over the impact phase") {
  // e 0.5 (measured with this harness; the README table has the binary's numbers).
  const Scatter fine = restitution_error(0.5, 0.01);
  CHECK(std::abs(fine.mean) < 0.002);
  CHECK(fine.worst < 0.003);
  const Scatter s20 = restitution_error(0.5, 0.2);
  CHECK(s20.mean == doctest::Approx(-0.0165).epsilon(0.1));
  CHECK(s20.worst < 0.05);
  const Scatter s40 = restitution_error(0.5, 0.4);
  CHECK(s40.mean < -0.02);
  CHECK(s40.worst < 0.10);
  // A low restitution suffers most: e 0.1 loses almost a quarter at 20 %.
  CHECK(restitution_error(0.1, 0.2).mean == doctest::Approx(-0.231).epsilon(0.05));
  // Nearly elastic impacts show only the onset scatter, with no bias.
  const Scatter elastic = restitution_error(0.9, 0.2);
  CHECK(std::abs(elastic.mean) < 0.001);
  CHECK(elastic.worst > 0.003);  // the scatter is not damping: it is there at e 0.9 too
}

TEST_CASE("half-step damping keeps Hertz statics exact at any dt; centred damping does not") {
  for (double g : {9.81, 1000.0}) {
    const double exact = resting_overlap(0.01, g, false);
    // Hertz: (4/3)·Y*·sqrt(R)·δ^(3/2) = m·g.
    const double m = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * kRho;
    const double y_eff = coeffs(0.5).y_eff;
    const double hertz = std::pow(m * g / (4.0 / 3.0 * y_eff * std::sqrt(kR)), 2.0 / 3.0);
    CHECK(exact == doctest::Approx(hertz).epsilon(1e-9));
    CHECK(resting_overlap(0.2, g, false) == doctest::Approx(hertz).epsilon(1e-9));
    // The centred velocity sees dt/2·F_el/m* in a contact at rest: +1.5 % (1 g) and +3.3 %
    // (1000 g) overlap at dt = 20 % of the Rayleigh time.
    const double centred = resting_overlap(0.2, g, true);
    CHECK(centred / hertz - 1.0 > (g < 100 ? 0.014 : 0.030));
  }
}
