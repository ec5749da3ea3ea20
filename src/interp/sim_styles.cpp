// The fix style table: one row per `fix … STYLE`, each pointing at the file named after it.

#include <map>
#include <string>

#include "fix/fix_args.h"
#include "fix/gravity.h"
#include "fix/mesh_surface.h"
#include "fix/mesh_surface_stress_servo.h"
#include "fix/nve_sphere.h"
#include "fix/property_global.h"
#include "fix/wall_gran.h"

namespace servodem::interp {

std::map<std::string, fix::FixFactory> make_fix_styles() {
  return {
      {"property/global", fix::make_property_global},
      {"nve/sphere", fix::make_nve_sphere},
      {"gravity", fix::make_gravity},
      {"wall/gran", fix::make_wall_gran},
      {"mesh/surface", fix::make_mesh_surface},
      {"mesh/surface/planar", fix::make_mesh_surface},
      {"mesh/surface/stress", fix::make_mesh_surface},
      {"mesh/surface/stress/servo", fix::make_mesh_surface_stress_servo},
  };
}

}  // namespace servodem::interp
