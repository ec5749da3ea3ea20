// Damping-velocity variants for a head-on hertz impact of two equal spheres (issue 9), with the
// program's own contact kernel and the velocity-Verlet steps of fix nve/sphere. Prints the
// restitution error, mean and worst over 32 contact-onset phases, for each variant:
//   half      v(n+1/2), as the program and LIGGGHTS damp (the default);
//   predict   v(n+1/2) + dt/2·(F_i(n)/m_i - F_j(n)/m_j), the previous step's total force;
//   centred   (v(n+1/2) + dt/2·F_el/m*) / (1 + dt/2·γ/m*), implicit in this contact alone;
//   pred+imp  (v(n+1/2) + dt/2·(F_i(n)/m_i - F_j(n)/m_j)) / (1 + dt/2·γ/m*).
// Build and run from the repository root (one line; see README.md):
//   g++ -std=c++20 -O2 -Isrc examples/accuracy/damping_variants.cpp src/contact/materials.cpp
//   src/util/error.cpp src/util/strings.cpp src/util/source.cpp -lfmt -o damping_variants
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "contact/contact_law.h"
#include "contact/materials.h"

namespace {

using namespace servodem;
using namespace servodem::contact;
using Law = ContactLaw<NormalModel::hertz, TangentialModel::no_history, RollingModel::off,
                       CohesionModel::off, false>;

// The reference scene's material; approach speed 1 m/s (±0.5 m/s each).
constexpr double kR = 0.002, kRho = 2500, kY = 5e6, kNu = 0.45, kV = 1.0;

enum class Variant { half, predict, centred, predict_implicit };

/// Restitution of one impact; the gap is (2 + phase) steps of approach.
double impact(double e, double dt, Variant variant, double phase) {
  const PairCoeffs p = make_pair_coeffs(kY, kNu, kY, kNu, e, 0, 0, 0, 0);
  const ModelSettings s;
  const double m = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * kRho, m_eff = 0.5 * m;
  const double gap = (2.0 + phase) * kV * dt, h = 0.5 * dt;
  double xa = kR + 0.5 * gap, xb = -xa, va = -0.5 * kV, vb = 0.5 * kV;
  double fa = 0, fb = 0, fa_old = 0, fb_old = 0;
  auto force = [&] {
    fa_old = fa;
    fb_old = fb;
    fa = fb = 0;
    const double overlap = 2 * kR - (xa - xb);
    if (overlap <= 0) return overlap;
    ContactGeometry g;
    g.n = Vec3{1, 0, 0};
    g.delta_n = overlap;
    g.r_eff = 0.5 * kR;
    g.m_eff = m_eff;
    g.ci = g.cj = kR - 0.5 * overlap;
    g.ri = g.rj = kR;
    g.dist = 2 * kR - overlap;
    const double a = std::sqrt(g.r_eff * overlap);
    const double kn = 4.0 / 3.0 * p.y_eff * a;
    const double gamma = p.hertz_damp * std::sqrt(2 * p.y_eff * a * m_eff);
    double vd = va - vb;
    const double predicted = vd + h * (fa_old - fb_old) / m;
    switch (variant) {
      case Variant::half:
        break;
      case Variant::predict:
        vd = predicted;
        break;
      case Variant::centred:
        vd = (vd + h * kn * overlap / m_eff) / (1 + h * gamma / m_eff);
        break;
      case Variant::predict_implicit:
        vd = predicted / (1 + h * gamma / m_eff);
        break;
    }
    g.v_rel = Vec3{vd, 0, 0};
    ContactResult r;
    Law::evaluate(s, p, g, dt, nullptr, true, r);
    fa = r.force_i.x;
    fb = -r.force_i.x;
    return overlap;
  };
  force();
  bool touched = false;
  for (long step = 1; step < 100000000; ++step) {
    va += h * fa / m;
    vb += h * fb / m;
    xa += dt * va;
    xb += dt * vb;
    const double overlap = force();
    va += h * fa / m;
    vb += h * fb / m;
    if (overlap > 0)
      touched = true;
    else if (touched)
      break;
  }
  return (va - vb) / kV;
}

}  // namespace

int main() {
  const double t_r = rayleigh_time(kR, kRho, kY, kNu);
  const int phases = 32;
  const Variant variants[] = {Variant::half, Variant::predict, Variant::centred,
                              Variant::predict_implicit};
  std::printf(
      "| e | dt / t_R | half | predict | centred | pred+imp |\n|---|---|---|---|---|---|\n");
  for (double e : {0.1, 0.5, 0.9})
    for (double fraction : {0.01, 0.05, 0.1, 0.2, 0.4}) {
      std::printf("| %g | %g %% |", e, 100 * fraction);
      for (Variant v : variants) {
        double mean = 0, worst = 0;
        for (int k = 0; k < phases; ++k) {
          const double err = (impact(e, fraction * t_r, v, (k + 0.5) / phases) - e) / e;
          mean += err / phases;
          worst = std::max(worst, std::abs(err));
        }
        std::printf(" %+.2f / %.2f %% |", 100 * mean, 100 * worst);
      }
      std::printf("\n");
    }
}
