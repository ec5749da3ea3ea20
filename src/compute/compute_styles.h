#pragma once
// The compute style table: one row per `compute ID group STYLE`, each pointing at the factory
// in the file named after the style (`erotate/sphere` → erotate_sphere.cpp).

#include <string>
#include <vector>

#include "compute/compute_args.h"
#include "script/style_table.h"

namespace servodem::compute {

using ComputeStyles = script::StyleTable<ComputeFactory>;

/// A new table of the compute styles servodem has.
ComputeStyles compute_styles();

/// Compute styles of LIGGGHTS 3.8 that servodem does not have yet.
const std::vector<std::string>& liggghts_only_compute_styles();

}  // namespace servodem::compute
