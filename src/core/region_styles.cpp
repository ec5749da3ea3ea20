#include "core/region_styles.h"

#include <fmt/format.h>

#include "util/strings.h"

namespace servodem::core {

RegionStyles region_styles() {
  return {
      {"block", make_region_block},       {"cone", make_region_cone},
      {"cylinder", make_region_cylinder}, {"intersect", make_region_intersect},
      {"plane", make_region_plane},       {"prism", make_region_prism},
      {"sphere", make_region_sphere},     {"union", make_region_union},
  };
}

const std::vector<std::string>& liggghts_only_region_styles() {
  static const std::vector<std::string> names = {"mesh/tet", "wedge"};
  return names;
}

double region_bound(RegionArgs& a, int dim, int side) {
  script::ArgReader& args = a.args;
  const script::Word& w = args.next("a region bound");
  if (w.text == "INF" || w.text == "EDGE") {
    if (!a.box.defined)
      args.fail(w, fmt::format("'{}' can only be used once the box exists", w.text));
    if (w.text == "INF") return side == 0 ? -1e300 : 1e300;
    return side == 0 ? a.box.lo[dim] : a.box.hi[dim];
  }
  auto v = parse_double(w.text);
  if (!v)
    args.fail(w, fmt::format("expected a region bound after '{}', got '{}'",
                             args.words()[args.position() - 2].text, w.text));
  return *v;
}

void read_region_keywords(Region& region, script::ArgReader& args) {
  while (!args.done()) {
    const std::string kw = args.choice("a region keyword", {"side", "units"});
    if (kw == "side")
      region.side_out = args.choice("'in' or 'out'", {"in", "out"}) == "out";
    else if (args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
      args.fail(
          args.previous(),
          "units lattice needs a lattice, which granular scripts do not define; use units box");
  }
}

}  // namespace servodem::core
