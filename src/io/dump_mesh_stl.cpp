#include "io/dump_mesh_stl.h"

#include <fmt/format.h>

#include "io/dump_mesh_vtk.h"
#include "mesh/mesh_export.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::io {

void DumpMeshStl::write_snapshot(core::Simulation&, const std::string& path) {
  std::vector<const mesh::TriMesh*> list;
  for (const MeshSource& m : meshes_) list.push_back(m.mesh);
  mesh::write_stl_file(path, list);
}

MeshResolver read_mesh_dump_words(DumpArgs& a, MeshVtkFields* fields) {
  // mesh/vtk's field keywords; a mesh fix may not be named like one.
  static const std::pair<const char*, bool MeshVtkFields::*> keywords[] = {
      {"stress", &MeshVtkFields::stress},
      {"stresscomponents", &MeshVtkFields::stresscomponents},
      {"vel", &MeshVtkFields::vel},
      {"id", &MeshVtkFields::id},
      {"area", &MeshVtkFields::area}};
  script::ArgReader& args = a.args;
  const std::string dump_id = a.settings.id, style = a.settings.style;
  std::vector<std::string> mesh_ids;
  while (!args.done()) {
    const script::Word& w = args.next("a mesh fix ID or keyword");
    bool keyword = false;
    if (fields && w.text == "output") {
      fields->interpolate =
          args.choice("face or interpolate", {"face", "interpolate"}) == "interpolate";
      continue;
    }
    if (fields)
      for (const auto& [name, member] : keywords)
        if (w.text == name) {
          fields->*member = true;
          keyword = true;
        }
    if (keyword) continue;
    if (!a.meshes.find(a.sim, w.text)) {
      std::vector<std::string> names = a.meshes.ids(a.sim);
      if (fields)
        for (const auto& [name, member] : keywords) names.emplace_back(name);
      if (fields) names.emplace_back("output");
      args.fail(w,
                fmt::format("dump {}: '{}' is not a mesh fix{}{}", style, w.text,
                            fields ? " or a mesh/vtk keyword" : "", did_you_mean(w.text, names)));
    }
    mesh_ids.push_back(w.text);
  }
  return [mesh_ids, dump_id, style, meshes = a.meshes](core::Simulation& sim) {
    std::vector<MeshSource> out;
    if (mesh_ids.empty()) {
      for (const auto& id : meshes.ids(sim)) out.push_back(*meshes.find(sim, id));
      if (out.empty())
        sim.console.warning(fmt::format("dump {} {} finds no mesh fix to write", dump_id, style));
    }
    for (const auto& mid : mesh_ids) {
      auto m = meshes.find(sim, mid);
      if (!m)
        setup_error(fmt::format("dump {} {}: mesh fix '{}' no longer exists", dump_id, style, mid));
      out.push_back(*m);
    }
    return out;
  };
}

std::unique_ptr<Dump> make_dump_mesh_stl(DumpArgs& a) {
  MeshResolver resolver = read_mesh_dump_words(a, nullptr);
  return std::make_unique<DumpMeshStl>(a.settings, std::move(resolver));
}

}  // namespace servodem::io
