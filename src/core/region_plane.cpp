// `region ID plane px py pz nx ny nz`: the half space on the normal's side of a plane.

#include <cmath>
#include <limits>

#include "core/region_styles.h"

namespace servodem::core {

bool PlaneRegion::interior(const Vec3& p) const { return dot(p - p_, n_) >= 0.0; }

bool PlaneRegion::fits_inside(const Vec3& c, double r) const { return dot(c - p_, n_) >= r; }

bool PlaneRegion::fits_outside(const Vec3& c, double r) const {
  const double d = dot(c - p_, n_);
  return d < 0.0 && -d >= r;
}

bool PlaneRegion::bounding_box(Vec3&, Vec3&) const { return false; }

double PlaneRegion::volume() const { return std::numeric_limits<double>::infinity(); }

std::unique_ptr<Region> make_region_plane(RegionArgs& a) {
  const Vec3 point = a.args.vec3("a point of the plane");
  const Vec3 normal = a.args.vec3("a normal component");
  const double len2 = norm2(normal);
  if (len2 == 0.0) a.args.fail(a.args.previous(), "illegal region plane: the normal is zero");
  return std::make_unique<PlaneRegion>(point, normal / std::sqrt(len2));
}

}  // namespace servodem::core
