#pragma once
// Restart files written by LIGGGHTS-PUBLIC 3.8 (`write_restart` of Debian's liggghts, serial or
// `mpirun -np N`, one file or the `%` form of one base file plus one file per processor), read
// into an empty simulation. The layout is LAMMPS' 3.x one: native byte order, no magic and no
// checksum; a header of (int flag, value) pairs ending in -1, the group names, per-type
// arrays, the force fields, the fixes' global states and per-atom directory, then one chunk per
// processor of self-sized atom records (doubles; integers stored bit for bit). servodem takes
// the box, units, step, groups and every atom; contact history and fix states stay behind.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/particles.h"
#include "core/simulation.h"
#include "util/vec3.h"

namespace servodem::io {

/// Whether `data` begins like a LAMMPS/LIGGGHTS 3.x restart file: the flag 0 (version), a
/// string length, then "Version " or "LIGGGHTS". Needs at least 16 bytes.
bool looks_like_liggghts_restart(const std::uint8_t* data, std::size_t size);

/// Whether `data` begins with the magic string of a modern LAMMPS restart file (2014 and later),
/// a layout LIGGGHTS 3.8 does not write.
bool looks_like_modern_lammps_restart(const std::uint8_t* data, std::size_t size);

/// Whether the file at `path` is a LIGGGHTS 3.8 restart file (a name with '%' is LIGGGHTS'
/// one-file-per-processor form) rather than one of servodem's. A modern LAMMPS restart file is
/// an io error saying so; anything else is left to servodem's reader, which says what is wrong.
bool is_liggghts_restart_path(const std::string& path);

/// One atom record of atom style granular (or sphere: the same record in LIGGGHTS 3.8).
struct LiggghtsAtom {
  core::ParticleId id = 0;
  int type = 0;
  std::uint32_t mask = 0;      ///< group bits, bit 0 is "all"
  std::array<int, 3> image{};  ///< periodic image counts
  Vec3 x, v, omega;            ///< position [m], velocity [m/s], angular velocity [rad/s]
  double radius = 0, rmass = 0, density = 0;  ///< [m], [kg], [kg/m^3]
};

/// What servodem takes from a LIGGGHTS restart file, checked.
struct LiggghtsRestart {
  std::string path;
  std::string version;    ///< "Version LIGGGHTS-PUBLIC 3.8.0, compiled …"
  std::string units;      ///< "si", "cgs", …
  std::int64_t step = 0;  ///< the step it was written at
  int nprocs = 1;         ///< processors (atom chunks, or files in the `%` form)
  std::array<std::array<core::BoundaryStyle, 2>, 3> boundary{};
  int ntypes = 0;
  std::int64_t natoms = 0;
  Vec3 lo, hi;                      ///< box bounds [m]
  std::vector<std::string> groups;  ///< by bit; "" for a free bit
  std::string pair_style;           ///< "" when the file has none
  /// "ID (style)" of every fix whose global or per-atom state the file holds (not taken).
  std::vector<std::string> fix_states;
  std::vector<LiggghtsAtom> atoms;  ///< in file order
};

/// One per-processor file of the `%` form: its name and bytes.
struct ChunkFile {
  std::string path;
  std::vector<std::uint8_t> bytes;
};
/// Loads the per-processor file of processor k (the `%` form).
using ChunkLoader = std::function<ChunkFile(int k)>;

/// Parses the bytes of a file read from `path`. Without `chunks` the atom chunks follow in the
/// same file; with it (the `%` form) the file ends after the fixes and processor k's atoms are
/// in chunks(k). Throws an io error naming the file, the byte offset and what is wrong.
LiggghtsRestart parse_liggghts_restart(const std::vector<std::uint8_t>& bytes,
                                       const std::string& path, const ChunkLoader& chunks = {});

/// Reads `path`: a single file, or with '%' in the name the base file (the '%' replaced by
/// "base") and then one file per processor (the '%' replaced by 0, 1, …).
LiggghtsRestart read_liggghts_restart(const std::string& path);

/// A text description of the file for `servodem restart-info`.
std::string describe_liggghts_restart(const LiggghtsRestart& file);

/// Sets up an empty simulation from the file: units (as LIGGGHTS, the time step returns to the
/// unit style's default only when the units change), box and boundary, types, step (the time
/// is 0 there, as LIGGGHTS starts it), groups and the atoms (forces are not stored: the next
/// run computes them).
void restore_liggghts_restart(core::Simulation& sim, const LiggghtsRestart& file);

}  // namespace servodem::io
