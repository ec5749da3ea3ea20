#pragma once
// What a user needs to hear when a particle leaves the box through a fixed side: which
// particle, when, through which face and where, and the likely mistake behind it.

#include <cstddef>
#include <string>

namespace servodem::core {

class Simulation;

/// "lost particle ID at step N: it left the box through the zhi face (z = … m) at (…) m,
/// moving at (…) m/s. Likely cause: …", for local particle `i`, which lies outside a fixed
/// side. The cause comes from the fixes: whether a wall stands across that axis at the
/// particle's place (Fix::walls_face) and whether an insertion skips overlap checks.
std::string describe_lost_particle(const Simulation& sim, std::size_t i);

}  // namespace servodem::core
