// `region ID union N id1 … idN` and `region ID intersect N id1 … idN`: regions built from
// regions defined before, each with its own `side`.

#include <fmt/format.h>
#include <algorithm>
#include <limits>

#include "core/region_styles.h"

namespace servodem::core {

bool CompoundRegion::interior(const Vec3& p) const {
  for (const Region* r : parts_)
    if (r->inside(p) == union_) return union_;
  return !union_;
}

bool CompoundRegion::fits_inside(const Vec3& c, double r) const {
  for (const Region* part : parts_)
    if (part->contains_sphere(c, r) == union_) return union_;
  return !union_;
}

bool CompoundRegion::fits_outside(const Vec3& c, double r) const {
  // Clear of a union: clear of every part; clear of an intersection: of one part at least.
  for (const Region* part : parts_)
    if (part->avoids_sphere(c, r) != union_) return !union_;
  return union_;
}

bool CompoundRegion::shape_box(Vec3& lo, Vec3& hi) const {
  // As LIGGGHTS: a union is bounded if every part is (the hull of their boxes), an
  // intersection if any part is (the overlap of the bounded parts' boxes).
  bool any = false;
  for (const Region* part : parts_) {
    Vec3 l, h;
    if (!part->bounding_box(l, h)) {
      if (union_) return false;
      continue;
    }
    if (!any) {
      lo = l;
      hi = h;
      any = true;
      continue;
    }
    for (int d = 0; d < 3; ++d) {
      lo[d] = union_ ? std::min(lo[d], l[d]) : std::max(lo[d], l[d]);
      hi[d] = union_ ? std::max(hi[d], h[d]) : std::min(hi[d], h[d]);
    }
  }
  return any;
}

bool CompoundRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  return !side_out && shape_box(lo, hi);
}

double CompoundRegion::volume() const {
  if (volume_) return *volume_;
  Vec3 lo, hi;
  if (!shape_box(lo, hi)) return *(volume_ = std::numeric_limits<double>::infinity());
  constexpr int n = 100;
  const Vec3 step = (hi - lo) / n;
  if (!(step.x > 0 && step.y > 0 && step.z > 0)) return *(volume_ = 0.0);
  std::int64_t in = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        in += interior(lo + Vec3{(i + 0.5) * step.x, (j + 0.5) * step.y, (k + 0.5) * step.z});
  return *(volume_ = static_cast<double>(in) * step.x * step.y * step.z);
}

namespace {

std::unique_ptr<Region> make_compound(RegionArgs& a, bool is_union) {
  script::ArgReader& args = a.args;
  const char* style = is_union ? "union" : "intersect";
  const long long n = args.integer("the number of sub-regions");
  if (n < 2)
    args.fail(args.previous(), fmt::format("region {} needs at least 2 sub-regions", style));
  std::vector<const Region*> parts;
  for (long long k = 0; k < n; ++k) {
    const script::Word& w = args.next("a sub-region ID");
    const Region* found = nullptr;
    if (a.regions) {
      auto it = a.regions->find(w.text);
      if (it != a.regions->end()) found = it->second.get();
    }
    if (!found) args.fail(w, fmt::format("region {}: region '{}' does not exist", style, w.text));
    parts.push_back(found);
  }
  return std::make_unique<CompoundRegion>(is_union, std::move(parts));
}

}  // namespace

std::unique_ptr<Region> make_region_union(RegionArgs& a) { return make_compound(a, true); }
std::unique_ptr<Region> make_region_intersect(RegionArgs& a) { return make_compound(a, false); }

}  // namespace servodem::core
