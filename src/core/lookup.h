#pragma once
// Looking up what a script names by ID: the object, or a script error at the word that named
// it with a "did you mean" among the IDs of that kind.

#include <string>
#include <string_view>
#include <vector>

#include "core/simulation.h"
#include "util/error.h"
#include "util/source.h"
#include "util/strings.h"

namespace servodem::core {

/// The region `id`, or a script error at `at`: `message` and a did-you-mean among the regions.
const Region& region_or_error(const Simulation& sim, std::string_view id, const SourceSpan& at,
                              const std::string& message);

/// The IDs of the fixes that are a T, in definition order.
template <class T = Fix>
std::vector<std::string> fix_ids(const Simulation& sim) {
  std::vector<std::string> ids;
  for (const auto& f : sim.fixes)
    if (dynamic_cast<const T*>(f.get())) ids.push_back(f->id);
  return ids;
}

/// The fix `id` if it is a T, or a script error at `at`: `message` and a did-you-mean among the
/// fixes that are a T.
template <class T = Fix>
T& fix_or_error(const Simulation& sim, std::string_view id, const SourceSpan& at,
                const std::string& message) {
  if (auto* f = dynamic_cast<T*>(sim.find_fix(std::string(id)))) return *f;
  script_error(at, message + did_you_mean(id, fix_ids<T>(sim)));
}

}  // namespace servodem::core
