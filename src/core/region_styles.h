#pragma once
// The region style table: one row per `region ID STYLE …`, each pointing at the factory in
// the file named after the style (`block` → region_block.cpp).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/region.h"
#include "script/args.h"
#include "script/style_table.h"

namespace servodem::core {

/// What every region style's factory receives.
struct RegionArgs {
  const Box& box;           ///< for INF and EDGE bounds
  script::ArgReader& args;  ///< positioned after the style word
  /// The regions defined so far, for union and intersect (null: none).
  const std::map<std::string, std::unique_ptr<Region>>* regions = nullptr;
};

using RegionFactory = std::function<std::unique_ptr<Region>(RegionArgs&)>;
using RegionStyles = script::StyleTable<RegionFactory>;

/// A new table of the region styles servodem has.
RegionStyles region_styles();
/// Region styles of LIGGGHTS 3.8 that servodem does not have yet.
const std::vector<std::string>& liggghts_only_region_styles();

/// Reads a bound along `dim` [m]: a number, `INF` (±1e300) or `EDGE` (the box face on `side`,
/// 0 low, 1 high); INF and EDGE need the box.
double region_bound(RegionArgs& a, int dim, int side);
/// Reads the keywords every style takes: `side in|out`, `units box`.
void read_region_keywords(Region& region, script::ArgReader& args);

std::unique_ptr<Region> make_region_block(RegionArgs& a);
std::unique_ptr<Region> make_region_cylinder(RegionArgs& a);
std::unique_ptr<Region> make_region_sphere(RegionArgs& a);
std::unique_ptr<Region> make_region_cone(RegionArgs& a);
std::unique_ptr<Region> make_region_prism(RegionArgs& a);
std::unique_ptr<Region> make_region_plane(RegionArgs& a);
std::unique_ptr<Region> make_region_union(RegionArgs& a);
std::unique_ptr<Region> make_region_intersect(RegionArgs& a);

}  // namespace servodem::core
