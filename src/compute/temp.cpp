#include "compute/temp.h"

namespace servodem::compute {

namespace {
/// Boltzmann's constant in the script's units (LAMMPS' force->boltz) [J/K in si].
double boltzmann(const std::string& units) {
  if (units == "si") return 1.3806504e-23;
  if (units == "cgs") return 1.3806504e-16;
  return 1.0;  // lj
}
}  // namespace

void ComputeTemp::init(core::Simulation& sim) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if (sim.particles.mask[i] & groupbit) ++n;
  dof_ = 3.0 * static_cast<double>(n) - 3.0;
  counted_ = true;
}

double ComputeTemp::scalar(core::Simulation& sim) {
  if (!counted_) init(sim);
  if (dof_ <= 0) return 0.0;
  const core::Particles& p = sim.particles;
  double mv2 = 0;  // Σ m v² [J]
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) mv2 += p.mass[i] * norm2(p.v[i]);
  return mv2 / (dof_ * boltzmann(sim.units));
}

double ComputeTemp::vector(core::Simulation& sim, int c) {
  static constexpr int first[6] = {0, 1, 2, 0, 0, 1};
  static constexpr int second[6] = {0, 1, 2, 1, 2, 2};
  const core::Particles& p = sim.particles;
  double t = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) t += p.mass[i] * p.v[i][first[c]] * p.v[i][second[c]];
  return t;
}

std::unique_ptr<core::Compute> make_temp(ComputeArgs& a) {
  a.args.expect_end();
  return std::make_unique<ComputeTemp>(a.id, "temp", a.groupbit);
}

}  // namespace servodem::compute
