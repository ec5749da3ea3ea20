#include "core/lost_particle.h"

#include <fmt/format.h>

#include "core/simulation.h"

namespace servodem::core {

namespace {

std::string triple(const Vec3& v) { return fmt::format("({:.8g}, {:.8g}, {:.8g})", v.x, v.y, v.z); }

}  // namespace

std::string describe_lost_particle(const Simulation& sim, std::size_t i) {
  const Vec3& x = sim.particles.x[i];
  const Box& box = sim.box;
  // The face crossed farthest (a corner exit names the side it went through most).
  int dim = 0;
  bool high = false;
  double farthest = -1.0;
  for (int d = 0; d < 3; ++d) {
    if (box.boundary[d][0] == BoundaryStyle::fixed && box.lo[d] - x[d] > farthest) {
      farthest = box.lo[d] - x[d];
      dim = d;
      high = false;
    }
    if (box.boundary[d][1] == BoundaryStyle::fixed && x[d] - box.hi[d] > farthest) {
      farthest = x[d] - box.hi[d];
      dim = d;
      high = true;
    }
  }
  const char axis = static_cast<char>('x' + dim);
  const double face = high ? box.hi[dim] : box.lo[dim];
  std::string text = fmt::format(
      "lost particle {} at step {}: it left the box through the {}{} face ({} = {:.6g} m) at {} "
      "m, moving at {} m/s. Likely cause: ",
      sim.particles.id[i], sim.step, axis, high ? "hi" : "lo", axis, face, triple(x),
      triple(sim.particles.v[i]));
  const Fix* wall = nullptr;
  const Fix* unchecked = nullptr;
  for (const auto& f : sim.fixes) {
    if (!wall && f->walls_face(dim, high, x, 0.5 * (box.lo[dim] + box.hi[dim]))) wall = f.get();
    if (!unchecked && f->inserts_unchecked()) unchecked = f.get();
  }
  if (unchecked)
    text += fmt::format(
        "fix {} inserts with 'overlapcheck no', and particles inserted overlapping fly apart; ",
        unchecked->id);
  if (wall)
    text += fmt::format(
        "fix {}'s wall stands across {} there, so the particle went through it: particles "
        "created overlapping (create_atoms, read_data, 'overlapcheck no') fly apart fast enough, "
        "a time step too large for the contact stiffness lets them pass, or a moving wall "
        "pushed it through",
        wall->id, axis);
  else
    text += fmt::format(
        "no wall stands across {} there: a wall missing (e.g. 'fix ID all wall/gran ... "
        "primitive type 1 {}plane {:.6g}')? Or particles created overlapping (create_atoms, "
        "read_data, 'overlapcheck no') flew apart",
        axis, axis, face);
  return text;
}

}  // namespace servodem::core
