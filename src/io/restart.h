#pragma once
// Restart files (`write_restart`, `restart N`, `read_restart`): the whole state a later step
// reads, mapped to and from the sections of a restart file (io/restart_file.h: the container,
// its layout, checksums and atomic write).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/simulation.h"
#include "io/restart_file.h"

namespace servodem::io {

/// The sections for the current state of `sim`: meta, particles, pair history and one per
/// fix with restart state. They point into `sim`: write them before it changes.
std::vector<OutSection> collect_restart_state(const core::Simulation& sim,
                                              const std::string& program_version);

/// What the meta section records besides the simulation fields it restores.
struct RestartMeta {
  std::string program_version;
  std::int64_t particles = 0;  ///< particle count the particles section must hold
  /// (id, style) of every fix at the time of writing, in definition order.
  std::vector<std::pair<std::string, std::string>> fixes;
  std::string pair_style;  ///< "" if there was none
};

/// Restores the meta section into `sim` (before any box exists): units, box, boundary,
/// types, step, time, dt, groups, forces_current and the settings LIGGGHTS stores.
RestartMeta restore_meta(core::Simulation& sim, const RestartFile& file);
/// Restores the particles in their stored local order (so forces sum in the same order) and
/// primes the neighbour search so stored history follows them. Call after restore_meta.
void restore_particles(core::Simulation& sim, const RestartFile& file, const RestartMeta& meta);
/// Installs the stored particle–particle history into sim.pair_contacts (so the first neighbour
/// build transfers it). Returns the number of contacts installed.
std::size_t restore_pair_history(core::Simulation& sim, const RestartFile& file);

/// A text description of the file for `servodem restart-info`.
std::string describe_restart(const RestartFile& file);

}  // namespace servodem::io
