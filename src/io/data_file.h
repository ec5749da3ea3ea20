#pragma once
// LAMMPS data files for atom style granular/sphere (`read_data`, `write_data`), so a packing
// travels between servodem and LIGGGHTS: Atoms lines `id type diameter density x y z [ix iy iz]`,
// Velocities lines `id vx vy vz omegax omegay omegaz`.

#include <string>

#include "core/simulation.h"

namespace servodem::io {

/// Reads `path` into an empty simulation: box (with the boundary styles already set), types,
/// atoms, velocities. Throws io errors naming the file and line.
void read_data(core::Simulation& sim, const std::string& path);

/// Writes the current state; written to a temporary file and renamed, so a failure leaves no
/// half-written file under `path`.
void write_data(const core::Simulation& sim, const std::string& path,
                const std::string& program_version);

}  // namespace servodem::io
