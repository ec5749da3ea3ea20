#include "io/dump_mesh_stl.h"

#include "mesh/mesh_export.h"

namespace servodem::io {

void DumpMeshStl::write_snapshot(core::Simulation&, const std::string& path) {
  std::vector<const mesh::TriMesh*> list;
  for (const MeshSource& m : meshes_) list.push_back(m.mesh);
  mesh::write_stl_file(path, list);
}

}  // namespace servodem::io
