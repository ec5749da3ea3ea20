#include "fix/adapt.h"

#include <fmt/format.h>
#include <algorithm>

#include <cmath>

#include "util/error.h"

namespace servodem::fix {

AdaptParams parse_adapt(FixArgs& a) {
  AdaptParams p;
  script::ArgReader& args = a.args;
  const long long n = args.integer("an adapt interval N (steps)");
  if (n < 1) args.fail(args.previous(), fmt::format("the adapt interval must be >= 1, got {}", n));
  p.every = n;
  args.choice("an adapt attribute", {"atom"});
  args.choice("an atom attribute", {"diameter"});
  const script::Word& w = args.next("an atom-style variable v_name");
  if (w.text.rfind("v_", 0) != 0 || w.text.size() < 3)
    args.fail(w, fmt::format("expected an atom-style variable v_name, got '{}'", w.text));
  p.variable = w.text.substr(2);
  p.variable_span = w.span;
  while (!args.done()) {
    args.choice("an adapt keyword", {"reset"});
    if (args.yes_no())
      args.fail(args.previous(),
                "fix adapt: 'reset yes' is not supported; the grown diameters stay after the run");
  }
  return p;
}

Adapt::Adapt(std::string fix_id, std::uint32_t group_bit, AdaptParams p)
    : core::Fix(std::move(fix_id), "adapt", group_bit), params_(std::move(p)) {}

void Adapt::init(core::Simulation& sim) {
  access_ = dynamic_cast<AtomVariableAccess*>(sim.variables);
  if (!access_)
    setup_error(
        fmt::format("fix {} adapt: atom-style variables are not available to fixes in this build",
                    id),
        params_.variable_span);
  if (!access_->is_atom_style(params_.variable))
    setup_error(fmt::format("fix {} adapt: variable '{}' does not exist or is not atom-style", id,
                            params_.variable),
                params_.variable_span);
  // LIGGGHTS applies the diameters at every run's set-up too (setup_pre_force), before the
  // set-up forces: the forces then need computing with the new radii. The set-up belongs to
  // the run (ramp() is defined: run() has set its range), so it counts as running meanwhile.
  struct Running {
    core::Simulation& sim;
    bool was;
    ~Running() { sim.running = was; }
  } running{sim, sim.running};
  sim.running = true;
  if (apply(sim)) sim.forces_current = false;
}

bool Adapt::pre_exchange(core::Simulation& sim) {
  if (sim.step % params_.every != 0) return false;
  if (!apply(sim)) return false;
  const core::Particles& p = sim.particles;
  if (radius_at_build_.size() != p.size()) return true;
  double growth = 0;  // [m]
  for (std::size_t i = 0; i < p.size(); ++i)
    growth = std::max(growth, p.radius[i] - radius_at_build_[i]);
  return growth > 0.25 * sim.neighbor.settings.skin;
}

void Adapt::after_rebuild(core::Simulation& sim, const core::IndexRemap&) {
  radius_at_build_ = sim.particles.radius;
}

bool Adapt::apply(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  access_->evaluate_atom(params_.variable, values_);
  bool changed = false;
  const std::size_t n = std::min(p.size(), values_.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double d = values_[i];
    if (!(d > 0.0) || !std::isfinite(d))
      runtime_error(
          fmt::format("fix {} adapt: variable '{}' gives diameter {} for particle {} at step {} "
                      "(diameters must be finite and > 0)",
                      id, params_.variable, d, p.id[i], sim.step));
    const double r = 0.5 * d;
    if (r == p.radius[i]) continue;
    p.radius[i] = r;
    p.update_mass(i);
    changed = true;
  }
  return changed;
}

std::unique_ptr<core::Fix> make_adapt(FixArgs& a) {
  return std::make_unique<Adapt>(a.id, a.groupbit, parse_adapt(a));
}

}  // namespace servodem::fix
