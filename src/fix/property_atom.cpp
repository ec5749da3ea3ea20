#include "fix/property_atom.h"

#include <fmt/format.h>
#include <algorithm>

#include "util/error.h"

namespace servodem::fix {

PropertyAtomParams parse_property_atom(FixArgs& a) {
  PropertyAtomParams p;
  const script::Word& name = a.args.next("a property name");
  p.name = name.text;
  p.vector = a.args.choice("'scalar' or 'vector'", {"scalar", "vector"}) == "vector";
  p.restart = a.args.yes_no("'yes' or 'no' (restart)");
  a.args.yes_no("'yes' or 'no' (communicate ghost)");
  a.args.yes_no("'yes' or 'no' (communicate reverse)");
  if (a.args.done()) a.args.fail_expected("a value of the property");
  while (!a.args.done()) p.defaults.push_back(a.args.number("a value of the property"));
  if (!p.vector && p.defaults.size() != 1)
    a.args.fail(a.args.previous(),
                fmt::format("a scalar property/atom takes one value, got {}", p.defaults.size()));
  if (const core::ParticleProperty* q = a.sim.particles.find_property(p.name);
      q && q->owner != a.id)
    a.args.fail(name,
                fmt::format("property/atom '{}' is already defined by fix {}", p.name, q->owner));
  return p;
}

PropertyAtom::PropertyAtom(FixArgs& a, PropertyAtomParams params)
    : core::Fix(a.id, "property/atom", a.groupbit), sim_(a.sim), params_(std::move(params)) {
  sim_.particles.add_property(params_.name, id, params_.defaults);
}

PropertyAtom::~PropertyAtom() { sim_.particles.remove_property(params_.name, id); }

void PropertyAtom::peratom(core::Simulation& sim, int column, std::vector<double>& out) {
  const core::ParticleProperty* q = sim.particles.find_property(params_.name);
  const std::size_t n = sim.particles.size();
  out.assign(n, 0.0);
  if (!q) return;
  const std::size_t w = q->width();
  for (std::size_t i = 0; i < n; ++i) out[i] = q->values[i * w + static_cast<std::size_t>(column)];
}

void PropertyAtom::write_restart(core::StateWriter& out) const {
  const core::Particles& p = sim_.particles;
  const core::ParticleProperty* q = const_cast<core::Particles&>(p).find_property(params_.name);
  const std::size_t w = params_.defaults.size();
  out.put_u64(w);
  // In id order, so the same state writes the same bytes.
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  out.put_u64(order.size());
  for (std::size_t i : order) {
    out.put_i64(p.id[i]);
    for (std::size_t k = 0; k < w; ++k) out.put_double(q ? q->values[i * w + k] : 0.0);
  }
}

void PropertyAtom::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: {} section version {} is newer than this servodem reads (1)",
                         in.what(), style, version));
  const std::uint64_t w = in.get_u64();
  if (w != params_.defaults.size())
    setup_error(fmt::format("fix {} property/atom: the restart file holds {} value(s) per "
                            "particle for '{}', the fix line {}",
                            id, w, params_.name, params_.defaults.size()),
                defined_at);
  core::ParticleProperty* q = sim_.particles.find_property(params_.name);
  const std::uint64_t n = in.get_u64();
  for (std::uint64_t k = 0; k < n; ++k) {
    const core::ParticleId pid = in.get_i64();
    const std::int64_t i = sim_.particles.index_of(pid);
    for (std::uint64_t c = 0; c < w; ++c) {
      const double v = in.get_double();
      if (q && i >= 0) q->values[static_cast<std::size_t>(i) * w + c] = v;
    }
  }
}

std::unique_ptr<core::Fix> make_property_atom(FixArgs& a) {
  PropertyAtomParams p = parse_property_atom(a);
  return std::make_unique<PropertyAtom>(a, std::move(p));
}

}  // namespace servodem::fix
