#include "compute/compute_styles.h"

#include "compute/com.h"
#include "compute/erotate_sphere.h"
#include "compute/ke.h"
#include "compute/pe.h"
#include "compute/property_atom.h"
#include "compute/reduce.h"
#include "compute/stress_atom.h"
#include "compute/temp.h"

namespace servodem::compute {

ComputeStyles compute_styles() {
  return {
      {"com", make_com},
      {"ke", make_ke},
      {"erotate/sphere", make_erotate_sphere},
      {"property/atom", make_property_atom},
      {"reduce", make_reduce},
      {"reduce/region", make_reduce_region},
      {"stress/atom", make_stress_atom},
      {"pe", make_pe},
      {"temp", make_temp},
  };
}

const std::vector<std::string>& liggghts_only_compute_styles() {
  static const std::vector<std::string> names = {"contact/atom",
                                                 "coord/atom",
                                                 "displace/atom",
                                                 "erotate",
                                                 "group/group",
                                                 "ke/atom",
                                                 "msd",
                                                 "nparticles/tracer/region",
                                                 "pair/gran/local",
                                                 "pressure",
                                                 "property/local",
                                                 "rdf",
                                                 "wall/gran/local"};
  return names;
}

}  // namespace servodem::compute
