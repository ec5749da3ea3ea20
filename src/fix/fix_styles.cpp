#include "fix/fix_styles.h"

#include "fix/adapt.h"
#include "fix/addforce.h"
#include "fix/ave_time.h"
#include "fix/check_timestep_gran.h"
#include "fix/deform.h"
#include "fix/freeze.h"
#include "fix/gravity.h"
#include "fix/insert_pack.h"
#include "fix/insert_rate_region.h"
#include "fix/insert_stream.h"
#include "fix/massflow_mesh.h"
#include "fix/mesh_surface.h"
#include "fix/mesh_surface_stress_servo.h"
#include "fix/move.h"
#include "fix/move_mesh.h"
#include "fix/nve.h"
#include "fix/nve_limit.h"
#include "fix/nve_sphere.h"
#include "fix/particledistribution_discrete.h"
#include "fix/particletemplate_sphere.h"
#include "fix/print.h"
#include "fix/property_atom.h"
#include "fix/property_global.h"
#include "fix/setforce.h"
#include "fix/viscous.h"
#include "fix/wall_gran.h"

namespace servodem::fix {

FixStyles fix_styles() {
  return {
      {"property/global", make_property_global},
      {"property/atom", make_property_atom},
      {"nve/sphere", make_nve_sphere},
      {"gravity", make_gravity},
      {"particletemplate/sphere", make_particletemplate_sphere},
      {"particledistribution/discrete", make_particledistribution_discrete},
      {"particledistribution/discrete/numberbased", make_particledistribution_discrete_numberbased},
      {"insert/pack", make_insert_pack},
      {"insert/stream", make_insert_stream},
      {"insert/rate/region", make_insert_rate_region},
      {"check/timestep/gran", make_check_timestep_gran},
      {"adapt", make_adapt},
      {"deform", make_deform},
      {"wall/gran", make_wall_gran},
      {"mesh/surface", make_mesh_surface},
      {"mesh/surface/planar", make_mesh_surface},
      {"mesh/surface/stress", make_mesh_surface},
      {"mesh/surface/stress/servo", make_mesh_surface_stress_servo},
      {"move/mesh", make_move_mesh},
      {"print", make_print},
      {"freeze", make_freeze},
      {"setforce", make_setforce},
      {"addforce", make_addforce},
      {"viscous", make_viscous},
      {"nve", make_nve},
      {"nve/limit", make_nve_limit},
      {"move", make_move},
      {"ave/time", make_ave_time},
      {"massflow/mesh", make_massflow_mesh},
  };
}

const std::vector<std::string>& liggghts_only_fix_styles() {
  static const std::vector<std::string> names = {
      "ave/atom",    "ave/correlate", "ave/histo",
      "ave/spatial", "aveforce",      "efield",
      "enforce2d",   "heat/gran",     "heat/gran/conduction",
      "lineforce",   "momentum",      "multisphere",
      "planeforce",  "rigid",         "spring",
      "store/state", "wall/reflect",  "wall/region"};
  return names;
}

}  // namespace servodem::fix
