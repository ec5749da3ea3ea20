// The style tables: every kind has one, and the LIGGGHTS 3.8 names beside each are styles the
// table does not have (a name in both would never reach the "does not yet" message).
#include <doctest/doctest.h>

#include <algorithm>

#include "compute/compute_styles.h"
#include "core/region_styles.h"
#include "fix/fix_styles.h"
#include "io/dump_styles.h"
#include "pair/pair_styles.h"

namespace servodem {
namespace {

template <class Factory>
void check_disjoint(const script::StyleTable<Factory>& table,
                    const std::vector<std::string>& liggghts_only) {
  CHECK(!table.empty());
  for (const auto& name : liggghts_only) {
    CAPTURE(name);
    CHECK(table.count(name) == 0);
  }
  for (const auto& [name, factory] : table) {
    CAPTURE(name);
    CHECK(static_cast<bool>(factory));
  }
}

TEST_CASE("each style kind has a table, disjoint from its LIGGGHTS 3.8 list") {
  check_disjoint(pair::pair_styles(), pair::liggghts_only_pair_styles());
  check_disjoint(fix::fix_styles(), fix::liggghts_only_fix_styles());
  check_disjoint(compute::compute_styles(), compute::liggghts_only_compute_styles());
  check_disjoint(core::region_styles(), core::liggghts_only_region_styles());
  check_disjoint(io::dump_styles(), io::liggghts_only_dump_styles());
}

}  // namespace
}  // namespace servodem
