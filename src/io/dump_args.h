#pragma once
// What every dump style's factory receives: the settings read so far (ID, group, style, N,
// file), the words after the file name, the script's atom-style variables and a view of the
// mesh fixes (io sits beside the fixes, so the interpreter hands these in).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compute/peratom_input.h"
#include "core/simulation.h"
#include "io/dump_base.h"
#include "mesh/tri_mesh.h"
#include "script/args.h"

namespace servodem::io {

/// One mesh a mesh dump writes, found at run start.
struct MeshSource {
  std::string fix_id;
  const mesh::TriMesh* mesh = nullptr;
  /// Force on each triangle this step [N] (empty without `stress on`).
  const std::vector<Vec3>* triangle_forces = nullptr;
};

/// Finds the meshes at run start (throws a setup error when a named fix is gone).
using MeshResolver = std::function<std::vector<MeshSource>(core::Simulation&)>;

/// The mesh fixes of a simulation, as the interpreter sees them.
struct MeshFixes {
  /// The IDs of the mesh fixes, in definition order.
  std::function<std::vector<std::string>(core::Simulation&)> ids;
  /// The mesh of fix `id`, or nullopt when there is no such mesh fix.
  std::function<std::optional<MeshSource>(core::Simulation&, const std::string& id)> find;
};

struct DumpArgs {
  core::Simulation& sim;
  DumpSettings settings;              ///< id, group, style, N and file pattern
  const script::Word& file;           ///< the file word (for errors)
  script::ArgReader& args;            ///< positioned after the file word
  compute::AtomVariables& variables;  ///< for `v_name` columns
  const MeshFixes& meshes;            ///< for the mesh dumps
};

using DumpFactory = std::function<std::unique_ptr<Dump>(DumpArgs&)>;

}  // namespace servodem::io
