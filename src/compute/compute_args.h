#pragma once
// What every compute style's factory receives: the simulation, the compute's id and group, the
// words after the style name, and the script's atom-style variables.

#include <functional>
#include <memory>
#include <string>

#include "compute/peratom_input.h"
#include "core/simulation.h"
#include "script/args.h"

namespace servodem::compute {

struct ComputeArgs {
  core::Simulation& sim;
  std::string id;
  std::uint32_t groupbit;
  const script::Word& style;  ///< the style word (for errors)
  script::ArgReader& args;    ///< positioned after the style word
  AtomVariables& variables;   ///< for `v_name` inputs
};

using ComputeFactory = std::function<std::unique_ptr<core::Compute>(ComputeArgs&)>;

}  // namespace servodem::compute
