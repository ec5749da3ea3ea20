#include "compute/stress_atom.h"

namespace servodem::compute {

StressAtomParams parse_stress_atom(script::ArgReader& args) {
  if (args.done()) return {};
  StressAtomParams p{false, false};
  while (!args.done()) {
    const std::string w = args.choice(
        "a stress/atom term",
        {"ke", "pair", "bond", "angle", "dihedral", "improper", "kspace", "fix", "virial"});
    if (w == "ke") p.ke = true;
    if (w == "pair" || w == "virial") p.pair = true;
  }
  return p;
}

void ComputeStressAtom::peratom(core::Simulation& sim, int column, std::vector<double>& out) {
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  out.assign(n, 0.0);
  // The virial of this step's force pass; none without a pair style (or before any pass).
  const bool tallied = params_.pair && sim.pair_virial.size() == n;
  // Which velocity components make column c of v⊗v.
  static constexpr int first[6] = {0, 1, 2, 0, 0, 1};
  static constexpr int second[6] = {0, 1, 2, 1, 2, 2};
  const int a = first[column], b = second[column];
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    double w = tallied ? sim.pair_virial[i][static_cast<std::size_t>(column)] : 0.0;
    if (params_.ke) w += p.mass[i] * p.v[i][a] * p.v[i][b];
    out[i] = -w;  // stress·volume is minus the virial (si: nktv2p = 1)
  }
}

std::unique_ptr<core::Compute> make_stress_atom(ComputeArgs& a) {
  return std::make_unique<ComputeStressAtom>(a.id, a.groupbit, parse_stress_atom(a.args));
}

}  // namespace servodem::compute
