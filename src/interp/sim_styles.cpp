// The fix style table: one row per `fix … STYLE`, each pointing at the file named after it.

#include <map>
#include <string>

#include "fix/adapt.h"
#include "fix/check_timestep_gran.h"
#include "fix/fix_args.h"
#include "fix/gravity.h"
#include "fix/insert_pack.h"
#include "fix/insert_stream.h"
#include "fix/mesh_surface.h"
#include "fix/mesh_surface_stress_servo.h"
#include "fix/move_mesh.h"
#include "fix/nve_sphere.h"
#include "fix/particledistribution_discrete.h"
#include "fix/particletemplate_sphere.h"
#include "fix/print.h"
#include "fix/property_global.h"
#include "fix/wall_gran.h"

namespace servodem::interp {

std::map<std::string, fix::FixFactory> make_fix_styles() {
  return {
      {"property/global", fix::make_property_global},
      {"nve/sphere", fix::make_nve_sphere},
      {"gravity", fix::make_gravity},
      {"particletemplate/sphere", fix::make_particletemplate_sphere},
      {"particledistribution/discrete", fix::make_particledistribution_discrete},
      {"particledistribution/discrete/numberbased",
       fix::make_particledistribution_discrete_numberbased},
      {"insert/pack", fix::make_insert_pack},
      {"insert/stream", fix::make_insert_stream},
      {"check/timestep/gran", fix::make_check_timestep_gran},
      {"adapt", fix::make_adapt},
      {"wall/gran", fix::make_wall_gran},
      {"mesh/surface", fix::make_mesh_surface},
      {"mesh/surface/planar", fix::make_mesh_surface},
      {"mesh/surface/stress", fix::make_mesh_surface},
      {"mesh/surface/stress/servo", fix::make_mesh_surface_stress_servo},
      {"move/mesh", fix::make_move_mesh},
      {"print", fix::make_print},
  };
}

}  // namespace servodem::interp
