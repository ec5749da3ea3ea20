#pragma once
// The fixes that move particles (nve, nve/sphere, nve/limit, move). As LIGGGHTS does at each
// run's set-up, a particle in the groups of two of them gets a warning (both still act, in
// the order they were defined).

#include "core/simulation.h"

namespace servodem::fix {

bool is_particle_integrator(const core::Fix& f);

/// Called by each integrator's init; the first of them in the fix list checks and warns.
void warn_if_integrated_twice(core::Simulation& sim, const core::Fix& self);

}  // namespace servodem::fix
