#include "pair/pair_gran.h"

#include <fmt/format.h>
#include <cmath>

#include "contact/contact_law.h"
#include "pair/model_words.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::pair {

PairGranParams parse_pair_gran(script::ArgReader& args) {
  PairGranParams p;
  p.settings = parse_model_words(args);
  parse_model_settings(args, p.settings);
  if (!args.done()) {
    const auto& w = args.peek();
    std::vector<std::string> known = model_setting_names();
    for (const char* m : {"tangential", "cohesion", "rolling_friction", "surface"})
      known.emplace_back(m);
    args.fail(w, fmt::format("unknown pair_style gran setting or wrong keyword order: '{}'{}",
                             w.text, did_you_mean(w.text, known)));
  }
  return p;
}

void PairGran::init(core::Simulation& sim) {
  try {
    materials_ = build_materials(sim, params_.settings, "pair_style gran");
  } catch (Error& e) {
    // Point at the pair_style line that asked for the materials, if nothing more precise.
    if (!e.where()) throw Error(e.kind(), e.message(), defined_at, e.notes());
    throw;
  }
}

namespace {

template <class Law, bool Periodic>
void compute_pairs(core::Simulation& sim, const contact::ModelSettings& settings,
                   const contact::MaterialTable& materials, bool update_history) {
  core::Particles& p = sim.particles;
  core::ContactTable& table = sim.pair_contacts;
  constexpr int hs = Law::history_size;
  const std::size_t n = p.size();
  // Restrict-qualified: the force and history stores must not make the compiler reload
  // positions, velocities and coefficients for every contact.
  const Vec3* __restrict x = p.x.data();
  const Vec3* __restrict v = p.v.data();
  const Vec3* __restrict omega = p.omega.data();
  Vec3* __restrict f = p.f.data();
  Vec3* __restrict torque = p.torque.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const int* __restrict type = p.type.data();
  const std::uint32_t* __restrict offsets = table.offsets.data();
  const std::uint32_t* __restrict partners = table.partners.data();
  double* __restrict history = hs > 0 ? table.history.data() : nullptr;
  const int ntypes = materials.ntypes();
  const contact::PairCoeffs* __restrict coeffs = materials.data();
  const double dt = sim.dt;
  const core::Box box = sim.box;
  const contact::ModelSettings local_settings = settings;

  contact::ContactGeometry g;
  contact::ContactResult r;
  std::int64_t touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t begin = offsets[i], end = offsets[i + 1];
    if (begin == end) continue;
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const double mi = mass[i];
    const contact::PairCoeffs* row = coeffs + static_cast<std::ptrdiff_t>(type[i] - 1) * ntypes;
    Vec3 fi = f[i];
    Vec3 ti = torque[i];
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t j = partners[k];
      Vec3 d = xi - x[j];
      if constexpr (Periodic) core::minimum_image(d, box);
      const double rsq = norm2(d);
      const double rj = radius[j];
      const double radsum = ri + rj;
      if (rsq >= radsum * radsum) {
        // Apart: a later touch starts with fresh history (LIGGGHTS resets it too).
        if constexpr (hs > 0) {
          // Most entries within the skin are not touching and already clear: read, not write.
          double* h = history + static_cast<std::size_t>(k) * hs;
          if (update_history && contact::history_live(h, hs)) contact::clear_history(h, hs);
        }
        continue;
      }
      ++touching;
      const double mj = mass[j];
      // Independent of the distance: this packed division overlaps the square root.
      contact::divide_pair(ri * rj, radsum, mi * mj, mi + mj, g.r_eff, g.m_eff);
      const double dist = std::sqrt(rsq);
      const double inv = 1.0 / dist;
      g.n = d * inv;
      g.delta_n = radsum - dist;
      g.ci = ri - 0.5 * g.delta_n;
      g.cj = rj - 0.5 * g.delta_n;
      g.ri = ri;
      g.rj = rj;
      g.dist = dist;
      g.v_rel = v[i] - v[j];
      g.omega_i = omega[i];
      g.omega_j = omega[j];
      Law::evaluate(local_settings, row[type[j] - 1], g, dt,
                    hs > 0 ? history + static_cast<std::size_t>(k) * hs : nullptr, update_history,
                    r);
      fi += r.force_i;
      f[j] -= r.force_i;
      ti += r.torque_i;
      torque[j] += r.torque_j;
    }
    f[i] = fi;
    torque[i] = ti;
  }
  sim.touching_pairs = touching;
}

}  // namespace

void PairGran::compute(core::Simulation& sim, bool update_history) {
  const bool periodic = sim.box.any_periodic();
  contact::with_contact_law<false>(params_.settings, [&]<class Law>() {
    if (periodic)
      compute_pairs<Law, true>(sim, params_.settings, materials_, update_history);
    else
      compute_pairs<Law, false>(sim, params_.settings, materials_, update_history);
  });
}

}  // namespace servodem::pair
