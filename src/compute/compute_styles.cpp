#include "compute/compute_styles.h"

#include "compute/com.h"
#include "compute/contact_atom.h"
#include "compute/erotate_sphere.h"
#include "compute/ke.h"
#include "compute/pair_gran_local.h"
#include "compute/pe.h"
#include "compute/property_atom.h"
#include "compute/reduce.h"
#include "compute/stress_atom.h"
#include "compute/temp.h"
#include "compute/wall_gran_local.h"

namespace servodem::compute {

ComputeStyles compute_styles() {
  return {
      {"com", make_com},
      {"contact/atom", make_contact_atom},
      {"ke", make_ke},
      {"erotate/sphere", make_erotate_sphere},
      {"pair/gran/local", make_pair_gran_local},
      {"property/atom", make_property_atom},
      {"reduce", make_reduce},
      {"wall/gran/local", make_wall_gran_local},
      {"reduce/region", make_reduce_region},
      {"stress/atom", make_stress_atom},
      {"pe", make_pe},
      {"temp", make_temp},
  };
}

const std::vector<std::string>& liggghts_only_compute_styles() {
  static const std::vector<std::string> names = {"coord/atom",
                                                 "displace/atom",
                                                 "erotate",
                                                 "group/group",
                                                 "ke/atom",
                                                 "msd",
                                                 "nparticles/tracer/region",
                                                 "pressure",
                                                 "property/local",
                                                 "rdf"};
  return names;
}

}  // namespace servodem::compute
