// `region ID sphere x y z radius`: a ball.

#include "core/region_styles.h"

#include <fmt/format.h>
#include <numbers>

namespace servodem::core {

bool SphereRegion::interior(const Vec3& p) const { return norm2(p - centre_) <= radius_ * radius_; }
bool SphereRegion::fits_inside(const Vec3& c, double r) const {
  const double inner = radius_ - r;
  return inner >= 0 && norm2(c - centre_) <= inner * inner;
}

bool SphereRegion::fits_outside(const Vec3& c, double r) const {
  const double outer = radius_ + r;
  return !interior(c) && norm2(c - centre_) >= outer * outer;
}

bool SphereRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  lo = centre_ - Vec3{radius_, radius_, radius_};
  hi = centre_ + Vec3{radius_, radius_, radius_};
  return true;
}

double SphereRegion::volume() const {
  return 4.0 / 3.0 * std::numbers::pi * radius_ * radius_ * radius_;
}

std::unique_ptr<Region> make_region_sphere(RegionArgs& a) {
  const Vec3 centre = a.args.vec3("a sphere centre coordinate");
  const double r = a.args.number("the sphere radius");
  if (!(r > 0)) a.args.fail(a.args.previous(), "illegal region sphere: radius must be > 0");
  return std::make_unique<SphereRegion>(centre, r);
}

}  // namespace servodem::core
