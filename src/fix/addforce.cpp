#include "fix/addforce.h"

#include <fmt/format.h>

#include "fix/adapt.h"
#include "util/error.h"

namespace servodem::fix {

AddforceParams parse_addforce(FixArgs& a) {
  AddforceParams p;
  const char* names[3] = {"the force fx", "the force fy", "the force fz"};
  for (int d = 0; d < 3; ++d) p.force[d] = parse_force_component(a.args, names[d], false);
  while (!a.args.done()) {
    const std::string kw = a.args.choice("an addforce keyword", {"region", "energy"});
    if (kw == "region") {
      p.region = parse_force_region(a, "addforce", p.region_span);
    } else {
      const script::Word& w = a.args.next("v_name of an atom-style variable");
      if (w.text.size() <= 2 || w.text.compare(0, 2, "v_") != 0)
        a.args.fail(w, fmt::format("expected v_name of an atom-style variable after 'energy', "
                                   "got '{}'",
                                   w.text));
      p.energy = w.text.substr(2);
      p.energy_span = w.span;
    }
  }
  return p;
}

void Addforce::init(core::Simulation& sim) {
  resolve_force_components(sim, "addforce", params_.force, 3);
  region_ = find_force_region(sim, "addforce", params_.region, params_.region_span);
  variable_force_ = false;
  for (const ForceComponent& c : params_.force)
    variable_force_ = variable_force_ || c.is_variable();
  if (!params_.energy.empty()) {
    auto* atoms = dynamic_cast<AtomVariableAccess*>(sim.variables);
    if (!atoms || !atoms->is_atom_style(params_.energy))
      setup_error(fmt::format("Variable for fix addforce is invalid style: '{}' does not exist "
                              "or is not atom-style",
                              params_.energy),
                  params_.energy_span);
    if (!variable_force_)
      setup_error("Cannot use variable energy with constant force in fix addforce",
                  params_.energy_span);
  }
}

void Addforce::post_force(core::Simulation& sim) {
  core::Particles& p = sim.particles;
  const ForceComponent* c = params_.force;
  original_ = Vec3{};
  energy_ = 0;
  if (!variable_force_) {
    const Vec3 add{c[0].value, c[1].value, c[2].value};
    const Vec3 length = sim.box.hi - sim.box.lo;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!(p.mask[i] & groupbit)) continue;
      if (region_ && !region_->inside(p.x[i])) continue;
      Vec3 u;
      for (int d = 0; d < 3; ++d) u[d] = p.x[i][d] + p.image[i][d] * length[d];
      energy_ -= add.x * u.x + add.y * u.y + add.z * u.z;
      original_ += p.f[i];
      p.f[i] += add;
    }
    return;
  }
  evaluate_force_components(sim, params_.force, 3);
  auto* atoms = dynamic_cast<AtomVariableAccess*>(sim.variables);
  if (!params_.energy.empty()) atoms->evaluate_atom(params_.energy, energy_values_);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    if (region_ && !region_->inside(p.x[i])) continue;
    if (!params_.energy.empty()) energy_ += energy_values_[i];
    original_ += p.f[i];
    for (int d = 0; d < 3; ++d) p.f[i][d] += c[d].at(i);
  }
}

std::unique_ptr<core::Fix> make_addforce(FixArgs& a) {
  return std::make_unique<Addforce>(a.id, a.groupbit, parse_addforce(a));
}

}  // namespace servodem::fix
