#include "io/dump_mesh_vtk.h"

#include <fmt/format.h>
#include <cmath>
#include <filesystem>

#include "core/simulation.h"
#include "mesh/mesh_export.h"

namespace servodem::io {

void DumpMeshVtk::init(core::Simulation& sim) {
  meshes_ = resolver_(sim);
  if (!fields_.stress && !fields_.stresscomponents) return;
  // A mesh without `stress on` keeps no wall forces: its stresses would be zeros, silently.
  for (const MeshSource& m : meshes_) {
    if (m.triangle_forces && !m.triangle_forces->empty()) continue;
    const core::Fix* f = sim.find_fix(m.fix_id);
    // The dumps' init runs after the thermo header: sim.warn holds it until the block ends.
    if (!sim.console.first_use(fmt::format("dump {} stress {}", settings_.id, m.fix_id))) continue;
    sim.warn(
        fmt::format("dump {} mesh/vtk: '{}' writes the wall stress, but fix {} ({}) keeps no "
                    "wall forces, so its pressure and shear stress are written as 0; define it as "
                    "mesh/surface/stress (or with 'stress on') to get them",
                    settings_.id, fields_.stress ? "stress" : "stresscomponents", m.fix_id,
                    f ? f->style : std::string("mesh")));
  }
}

void DumpMeshVtk::write_snapshot(core::Simulation& sim, const std::string& path) {
  std::vector<const mesh::TriMesh*> list;
  std::size_t n = 0;
  for (const MeshSource& m : meshes_) {
    list.push_back(m.mesh);
    n += static_cast<std::size_t>(m.mesh->size());
  }
  std::vector<double> pressure, shear, area, meshid;
  std::vector<Vec3> stress, vel;
  if (fields_.stress) pressure.reserve(n), shear.reserve(n);
  for (const MeshSource& m : meshes_) {
    const mesh::TriMesh& t = *m.mesh;
    const bool has_f =
        m.triangle_forces && m.triangle_forces->size() == static_cast<std::size_t>(t.size());
    for (int k = 0; k < t.size(); ++k) {
      const Vec3 f = has_f ? (*m.triangle_forces)[static_cast<std::size_t>(k)] : Vec3{};
      const double a = t.area(k);
      const double inv = a > 0 ? 1.0 / a : 0.0;
      if (fields_.stress) {
        const double fn = dot(f, t.normal(k));
        pressure.push_back(std::abs(fn) * inv);
        shear.push_back(norm(f - fn * t.normal(k)) * inv);
      }
      if (fields_.stresscomponents) stress.push_back(f * inv);
      if (fields_.vel)
        vel.push_back((t.node_velocity(k, 0) + t.node_velocity(k, 1) + t.node_velocity(k, 2)) /
                      3.0);
      // LIGGGHTS 3.8 numbers a mesh's triangles from 0 in file order.
      if (fields_.id) meshid.push_back(static_cast<double>(t.file_index(k) - 1));
      if (fields_.area) area.push_back(a);
    }
  }
  std::vector<mesh::CellScalars> scalars;
  std::vector<mesh::CellVectors> vectors;
  if (fields_.stress) {
    // Named as Debian's LIGGGHTS 3.8 (built with VTK) names them, in .vtk and .vtp alike.
    scalars.push_back({"normal_stress_average", pressure});
    scalars.push_back({"shear_stress_average", shear});
  }
  if (fields_.id) scalars.push_back({"meshid", meshid});
  if (fields_.area) scalars.push_back({"area", area});
  if (fields_.stresscomponents) vectors.push_back({"stress", stress});
  if (fields_.vel) vectors.push_back({"v", vel});
  const mesh::VtkData on = fields_.interpolate ? mesh::VtkData::points : mesh::VtkData::cells;
  if (xml_)
    mesh::write_vtp_file(path, list, scalars, vectors, on);
  else
    mesh::write_vtk_file(path, list, scalars, vectors, "LIGGGHTS mesh/VTK export (servodem)", on);
  index_.add(path, sim.time());
}

std::unique_ptr<Dump> make_dump_mesh_vtk(DumpArgs& a) {
  MeshVtkFields fields;
  const std::string ext = std::filesystem::path(a.file.text).extension().string();
  if (ext != ".vtk" && ext != ".vtp")
    a.args.fail(a.file,
                "dump mesh/vtk writes legacy VTK to '.vtk' and VTK XML PolyData to '.vtp' files; "
                "name the file accordingly");
  MeshResolver resolver = read_mesh_dump_words(a, &fields);
  return std::make_unique<DumpMeshVtk>(a.settings, fields, std::move(resolver));
}

}  // namespace servodem::io
