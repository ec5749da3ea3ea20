#include "compute/wall_gran_local.h"

#include "compute/pair_gran_local.h"

namespace servodem::compute {

std::unique_ptr<core::Compute> make_wall_gran_local(ComputeArgs& a) {
  return std::make_unique<ComputeGranLocal>(a.id, a.groupbit, parse_gran_local(a, true));
}

}  // namespace servodem::compute
