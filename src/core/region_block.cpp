// `region ID block xlo xhi ylo yhi zlo zhi`: an axis-aligned box.

#include "core/region_styles.h"

#include <fmt/format.h>
#include <algorithm>

namespace servodem::core {

bool BlockRegion::interior(const Vec3& p) const {
  return p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y && p.z >= lo_.z &&
         p.z <= hi_.z;
}

bool BlockRegion::fits_inside(const Vec3& c, double r) const {
  return c.x - r >= lo_.x && c.x + r <= hi_.x && c.y - r >= lo_.y && c.y + r <= hi_.y &&
         c.z - r >= lo_.z && c.z + r <= hi_.z;
}

bool BlockRegion::fits_outside(const Vec3& c, double r) const {
  if (interior(c)) return false;
  Vec3 gap;  // from the nearest point of the block [m]
  for (int d = 0; d < 3; ++d) gap[d] = std::max({lo_[d] - c[d], 0.0, c[d] - hi_[d]});
  return norm2(gap) >= r * r;
}

bool BlockRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  lo = lo_;
  hi = hi_;
  return true;
}

double BlockRegion::volume() const { return (hi_.x - lo_.x) * (hi_.y - lo_.y) * (hi_.z - lo_.z); }

std::unique_ptr<Region> make_region_block(RegionArgs& a) {
  Vec3 lo, hi;
  for (int d = 0; d < 3; ++d) {
    lo[d] = region_bound(a, d, 0);
    hi[d] = region_bound(a, d, 1);
    if (lo[d] > hi[d])
      a.args.fail(a.args.previous(),
                  fmt::format("illegal region block: {}lo > {}hi", char('x' + d), char('x' + d)));
  }
  return std::make_unique<BlockRegion>(lo, hi);
}

}  // namespace servodem::core
