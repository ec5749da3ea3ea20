#pragma once
// `compute ID group wall/gran/local [keywords…]`: the wall contacts of the last mesh
// wall/gran fix, one row each (the class and its layout are pair_gran_local.h's).

#include <memory>

#include "compute/compute_args.h"

namespace servodem::compute {

std::unique_ptr<core::Compute> make_wall_gran_local(ComputeArgs& a);

}  // namespace servodem::compute
