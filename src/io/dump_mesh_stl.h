#pragma once
// `dump ID group mesh/stl N FILE [mesh-fix-IDs…]`: the current triangles of the meshes (all
// mesh fixes when none are named) as an ASCII STL in the LIGGGHTS export layout.

#include <functional>
#include <string>
#include <vector>

#include "io/dump_args.h"
#include "io/dump_base.h"
#include "mesh/tri_mesh.h"

namespace servodem::io {

struct MeshVtkFields;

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

/// Reads the mesh fix IDs after the file name (none: every mesh fix at run start); mesh/vtk
/// also takes its field keywords into `fields` (nullptr for mesh/stl).
MeshResolver read_mesh_dump_words(DumpArgs& a, MeshVtkFields* fields);

std::unique_ptr<Dump> make_dump_mesh_stl(DumpArgs& a);

}  // namespace servodem::io
