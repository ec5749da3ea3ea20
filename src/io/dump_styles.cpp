#include "io/dump_styles.h"

#include "io/dump_custom.h"
#include "io/dump_custom_vtk.h"
#include "io/dump_local.h"
#include "io/dump_local_gran_vtk.h"
#include "io/dump_mesh_stl.h"
#include "io/dump_mesh_vtk.h"
#include "io/dump_xyz.h"

namespace servodem::io {

DumpStyles dump_styles() {
  return {
      {"custom", make_dump_custom},     {"custom/vtk", make_dump_custom_vtk},
      {"local", make_dump_local},       {"local/gran/vtk", make_dump_local_gran_vtk},
      {"mesh/stl", make_dump_mesh_stl}, {"mesh/vtk", make_dump_mesh_vtk},
      {"stl", make_dump_mesh_stl},  // LIGGGHTS 3.8's other name of mesh/stl
      {"xyz", make_dump_xyz},
  };
}

const std::vector<std::string>& liggghts_only_dump_styles() {
  static const std::vector<std::string> names = {
      "atom", "cfg", "dcd", "decomposition/vtk", "image", "mesh/gran/VTK", "movie"};
  return names;
}

}  // namespace servodem::io
