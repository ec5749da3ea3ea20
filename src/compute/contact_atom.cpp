#include "compute/contact_atom.h"

#include <fmt/format.h>
#include <algorithm>

#include "core/neighbor.h"
#include "util/error.h"

namespace servodem::compute {

void ComputeContactAtom::peratom(core::Simulation& sim, int, std::vector<double>& out) {
  const core::Particles& p = sim.particles;
  const core::ContactTable& table = sim.pair_contacts;
  out.assign(p.size(), 0.0);
  // The pair list holds every pair within the neighbour skin of touching since its build, so
  // it holds every touching pair now (for S beyond the skin, only the pairs it lists).
  const std::size_t rows = std::min(p.size(), table.rows());
  const bool periodic = sim.box.any_periodic();
  for (std::size_t i = 0; i < rows; ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    for (std::uint32_t k = table.offsets[i]; k < table.offsets[i + 1]; ++k) {
      const std::uint32_t j = table.partners[k];
      Vec3 d = p.x[i] - p.x[j];
      if (periodic) core::minimum_image(d, sim.box);
      const double reach = p.radius[i] + p.radius[j] + skin_;
      if (norm2(d) <= reach * reach) {
        out[i] += 1.0;
        out[j] += 1.0;
      }
    }
  }
}

void ComputeContactAtom::init(core::Simulation& sim) {
  if (!sim.pair) setup_error("compute contact/atom requires a pair style be defined", defined_at);
}

std::unique_ptr<core::Compute> make_contact_atom(ComputeArgs& a) {
  double skin = 0.0;
  if (!a.args.done()) {
    const script::Word& w = a.args.next("'skin'");
    if (w.text != "skin")
      a.args.fail(w,
                  fmt::format("compute contact/atom: expected keyword 'skin', got '{}'", w.text));
    skin = a.args.number("a skin distance");
  }
  a.args.expect_end();
  return std::make_unique<ComputeContactAtom>(a.id, a.groupbit, skin);
}

}  // namespace servodem::compute
