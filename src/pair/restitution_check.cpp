#include "pair/restitution_check.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/contact_law.h"

namespace servodem::pair {

namespace {

struct OneImpact {
  double e_eff = 0;
  int contact_steps = 0;
  bool passed_through = false;
  bool separated = false;
};

/// Body a starts to the right of b (+x), the two approaching at v_rel, the gap (1 + phase)
/// steps of approach, so the contact begins `phase` into the second step. Each step is the run
/// loop's: half kick, drift, forces with the half-step velocity, half kick.
template <class Law>
OneImpact one_impact(const contact::ModelSettings& settings, const contact::PairCoeffs& coeffs,
                     ImpactBody a, ImpactBody b, double v_rel, double dt, double phase,
                     int max_steps) {
  const double total = a.mass + b.mass;
  double va = -v_rel * b.mass / total, vb = v_rel * a.mass / total;
  const double radsum = a.radius + b.radius;
  double xa = radsum + (1.0 + phase) * v_rel * dt, xb = 0.0;
  double fa = 0.0;
  double history[6] = {0, 0, 0, 0, 0, 0};
  contact::ContactGeometry g;
  g.r_eff = a.radius * b.radius / radsum;
  g.m_eff = a.mass * b.mass / total;
  g.mi = a.mass;
  g.mj = b.mass;
  g.ri = a.radius;
  g.rj = b.radius;
  g.n = Vec3{1, 0, 0};
  contact::ContactResult r;
  OneImpact out;
  bool touched = false;
  for (int s = 0; s < max_steps; ++s) {
    va += 0.5 * dt * fa / a.mass;
    vb -= 0.5 * dt * fa / b.mass;
    xa += dt * va;
    xb += dt * vb;
    const double dist = xa - xb;
    fa = 0.0;
    if (dist < radsum) {
      touched = true;
      ++out.contact_steps;
      g.delta_n = radsum - dist;
      g.dist = dist;
      g.ci = a.radius - 0.5 * g.delta_n;
      g.cj = b.radius - 0.5 * g.delta_n;
      g.v_rel = Vec3{va - vb, 0, 0};
      Law::evaluate(settings, coeffs, g, dt, Law::history_size > 0 ? history : nullptr, true, r);
      fa = r.force_i.x;
      if (g.delta_n > std::min(a.radius, b.radius)) {
        out.passed_through = true;
        return out;
      }
    } else if (touched) {
      out.separated = true;
      break;
    }
    va += 0.5 * dt * fa / a.mass;
    vb -= 0.5 * dt * fa / b.mass;
  }
  out.e_eff = (va - vb) / v_rel;
  return out;
}

template <class Law>
ImpactOutcome impact_of(const contact::ModelSettings& settings, const contact::PairCoeffs& coeffs,
                        ImpactBody a, ImpactBody b, double v_rel, double dt, int phases) {
  // A budget of 100 elastic Hertz contact times (1000 to 1e5 steps, so the set-up stays within
  // milliseconds whatever the state): a damped contact ends
  // sooner, one that does not is reported as not separated.
  const double m_eff = a.mass * b.mass / (a.mass + b.mass);
  const double r_eff = a.radius * b.radius / (a.radius + b.radius);
  double tc =
      coeffs.y_eff > 0 ? contact::hertz_contact_time(m_eff, r_eff, coeffs.y_eff, v_rel) : 0.0;
  ImpactOutcome out;
  // A state that is not finite (a damaged restart file, a NaN velocity the guard will stop)
  // predicts nothing.
  if (!std::isfinite(v_rel) || !std::isfinite(m_eff) || !std::isfinite(r_eff) || !(dt > 0.0)) {
    out.e_eff = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const double steps = 100.0 * tc / dt;
  const double budget = std::isfinite(steps) ? std::clamp(steps, 1000.0, 1e5) : 1000.0;
  out.e_eff = 0.0;
  for (int k = 0; k < phases; ++k) {
    const OneImpact one = one_impact<Law>(settings, coeffs, a, b, v_rel, dt, (k + 0.5) / phases,
                                          static_cast<int>(budget));
    out.e_eff += one.e_eff / phases;
    out.steps_per_contact += static_cast<double>(one.contact_steps) / phases;
    out.passed_through = out.passed_through || one.passed_through;
    out.separated = out.separated && (one.separated || one.passed_through);
  }
  return out;
}

}  // namespace

ImpactOutcome predict_impact(const contact::ModelSettings& settings,
                             const contact::PairCoeffs& coeffs, ImpactBody a, ImpactBody b,
                             double v_rel, double dt, int phases) {
  return contact::with_contact_law<false>(settings, [&]<class Law>() {
    return impact_of<Law>(settings, coeffs, a, b, v_rel, dt, phases);
  });
}

double timestep_for_restitution(const contact::ModelSettings& settings,
                                const contact::PairCoeffs& coeffs, ImpactBody a, ImpactBody b,
                                double v_rel, double dt, double tolerance) {
  const double e = coeffs.restitution;
  const auto within = [&](double step) {
    const ImpactOutcome o = predict_impact(settings, coeffs, a, b, v_rel, step, 8);
    return !o.passed_through && o.separated && std::abs(o.e_eff - e) <= tolerance * e;
  };
  // Down in steps of 0.8 to the first dt within the tolerance whose next two smaller steps are
  // too: at a few steps per contact the error is not monotonic in dt, and a lucky dt between
  // two bad ones is no advice.
  double step = dt, first = dt;
  int run = 0;
  for (int k = 0; k < 80 && run < 3; ++k, step *= 0.8) {
    if (!within(step)) {
      run = 0;
      continue;
    }
    if (run++ == 0) first = step;
  }
  return run >= 3 ? first : step;
}

void report_restitution(core::Simulation& sim, const contact::ModelSettings& settings,
                        const contact::MaterialTable& materials) {
  if (contact::is_stiffness_model(settings.normal) ||
      settings.cohesion != contact::CohesionModel::off)
    return;
  const core::Particles& p = sim.particles;
  const int ntypes = materials.ntypes();
  if (p.empty() || ntypes < 1) return;
  // The smallest particle of each type present (its contacts are the shortest), and the
  // fastest particle: two of them head-on give the characteristic relative speed.
  std::vector<ImpactBody> smallest(static_cast<std::size_t>(ntypes) + 1);
  double vmax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int t = p.type[i];
    if (t < 1 || t > ntypes) continue;
    ImpactBody& s = smallest[static_cast<std::size_t>(t)];
    if (s.radius == 0.0 || p.radius[i] < s.radius) s = ImpactBody{p.radius[i], p.mass[i]};
    vmax = std::max(vmax, norm(p.v[i]));
  }
  const bool moving = vmax > 0.0 && std::isfinite(vmax);
  const double v_rel = moving ? 2.0 * vmax : 1.0;
  std::string line;
  std::vector<std::string> warnings;
  for (int ta = 1; ta <= ntypes; ++ta) {
    for (int tb = ta; tb <= ntypes; ++tb) {
      const ImpactBody a = smallest[static_cast<std::size_t>(ta)];
      const ImpactBody b = smallest[static_cast<std::size_t>(tb)];
      if (!(a.radius > 0.0 && b.radius > 0.0 && a.mass > 0.0 && b.mass > 0.0)) continue;
      const contact::PairCoeffs& c = materials.data()[(ta - 1) * ntypes + (tb - 1)];
      const double e = c.restitution;
      if (!(e > 0.0)) continue;
      const ImpactOutcome o = predict_impact(settings, c, a, b, v_rel, sim.dt);
      if (!std::isfinite(o.e_eff)) continue;  // nothing to say of a state that is not finite
      const double err = (o.e_eff - e) / e;
      line += fmt::format("{}type {}-{} e {:g} gives {:.4g} ({:+.2f} %, {:.1f} steps in contact)",
                          line.empty() ? "" : "; ", ta, tb, e, o.e_eff, 100.0 * err,
                          o.steps_per_contact);
      if (o.passed_through) line += " passing through";
      if (std::abs(err) <= 0.02 && !o.passed_through && o.separated) continue;
      const double dt_1 = timestep_for_restitution(settings, c, a, b, v_rel, sim.dt, 0.01);
      std::string what;
      if (o.passed_through)
        what = "the spheres pass through each other";
      else if (!o.separated)
        what = "the spheres do not separate";
      else
        what = fmt::format(
            "it rebounds with e_eff = {:.4g} for coefficientRestitution {:g} "
            "({:+.3g} %)",
            o.e_eff, e, 100.0 * err);
      if (o.separated && o.e_eff > 1.0)
        what += ": faster than it came, the integration creates energy in the contact";
      warnings.push_back(fmt::format(
          "pair_style gran: at the time step {:.4g} s, a head-on impact of type {} on type {} "
          "(radius {:.4g} m, {:.4g} m/s{}, {:.1f} steps in contact) is resolved too coarsely: "
          "{}. A time step of {:.2g} s keeps it within 1 %",
          sim.dt, ta, tb, std::min(a.radius, b.radius), v_rel,
          moving ? ", twice the fastest particle's speed" : ", no particle moves yet",
          o.steps_per_contact, what, dt_1));
    }
  }
  if (!line.empty())
    sim.console.to_both(
        fmt::format("Restitution at this time step (head-on, {:.4g} m/s): {}\n", v_rel, line));
  for (std::string& w : warnings) sim.warn(std::move(w));
}

}  // namespace servodem::pair
