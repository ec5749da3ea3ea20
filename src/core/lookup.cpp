#include "core/lookup.h"

namespace servodem::core {

const Region& region_or_error(const Simulation& sim, std::string_view id, const SourceSpan& at,
                              const std::string& message) {
  const auto it = sim.regions.find(std::string(id));
  if (it != sim.regions.end()) return *it->second;
  std::vector<std::string> ids;
  for (const auto& [name, region] : sim.regions) ids.push_back(name);
  script_error(at, message + did_you_mean(id, ids));
}

}  // namespace servodem::core
