#include "compute/property_atom.h"

#include "compute/particle_fields.h"

namespace servodem::compute {

void ComputePropertyAtom::peratom(core::Simulation& sim, int column, std::vector<double>& out) {
  auto get = particle_field_accessor(fields_[static_cast<std::size_t>(column)]);
  out.resize(sim.particles.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = (sim.particles.mask[i] & groupbit) ? get(sim, i) : 0.0;
}

std::unique_ptr<core::Compute> make_property_atom(ComputeArgs& a) {
  std::vector<std::string> fields;
  while (!a.args.done())
    fields.push_back(a.args.choice("a per-particle field", particle_field_names()));
  if (fields.empty()) a.args.fail_expected("a per-particle field");
  return std::make_unique<ComputePropertyAtom>(a.id, a.groupbit, std::move(fields));
}

}  // namespace servodem::compute
