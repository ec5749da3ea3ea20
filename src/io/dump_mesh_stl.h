#pragma once
// `dump ID group mesh/stl N FILE [mesh-fix-IDs…]`: the current triangles of the meshes (all
// mesh fixes when none are named) as an ASCII STL in the LIGGGHTS export layout.

#include <functional>
#include <string>
#include <vector>

#include "io/dump_base.h"
#include "mesh/tri_mesh.h"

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

class DumpMeshStl : public Dump {
 public:
  DumpMeshStl(DumpSettings settings, MeshResolver resolver)
      : Dump(std::move(settings)), resolver_(std::move(resolver)) {}
  void init(core::Simulation& sim) override { meshes_ = resolver_(sim); }

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

 private:
  MeshResolver resolver_;
  std::vector<MeshSource> meshes_;
};

}  // namespace servodem::io
