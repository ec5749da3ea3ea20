// `region ID cylinder x|y|z c1 c2 radius lo hi`: a finite circular cylinder along an axis.

#include "core/region_styles.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace servodem::core {

namespace {
// The two in-plane coordinates and the axial coordinate of p for a cylinder along dim.
inline void split(int dim, const Vec3& p, double& a, double& b, double& axial) {
  const int d1 = (dim + 1) % 3, d2 = (dim + 2) % 3;
  // Keep LAMMPS' convention: for z the centre is (x, y), for x it is (y, z), for y it is (x, z).
  if (dim == 1) {
    a = p.x;
    b = p.z;
  } else {
    a = p[d1];
    b = p[d2];
  }
  axial = p[dim];
}

}  // namespace

bool CylinderRegion::interior(const Vec3& p) const {
  double a, b, axial;
  split(dim_, p, a, b, axial);
  const double da = a - c1_, db = b - c2_;
  return da * da + db * db <= radius_ * radius_ && axial >= lo_ && axial <= hi_;
}

bool CylinderRegion::fits_inside(const Vec3& c, double r) const {
  double a, b, axial;
  split(dim_, c, a, b, axial);
  const double da = a - c1_, db = b - c2_;
  const double inner = radius_ - r;
  return inner >= 0 && da * da + db * db <= inner * inner && axial - r >= lo_ && axial + r <= hi_;
}

bool CylinderRegion::fits_outside(const Vec3& c, double r) const {
  if (interior(c)) return false;
  double a, b, axial;
  split(dim_, c, a, b, axial);
  // Distance to the solid cylinder in the (radial, axial) half plane.
  const double dr = std::max(std::hypot(a - c1_, b - c2_) - radius_, 0.0);
  const double da = std::max({lo_ - axial, 0.0, axial - hi_});
  return dr * dr + da * da >= r * r;
}

bool CylinderRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  Vec3 l, h;
  if (dim_ == 0) {
    l = {lo_, c1_ - radius_, c2_ - radius_};
    h = {hi_, c1_ + radius_, c2_ + radius_};
  } else if (dim_ == 1) {
    l = {c1_ - radius_, lo_, c2_ - radius_};
    h = {c1_ + radius_, hi_, c2_ + radius_};
  } else {
    l = {c1_ - radius_, c2_ - radius_, lo_};
    h = {c1_ + radius_, c2_ + radius_, hi_};
  }
  lo = l;
  hi = h;
  return true;
}

double CylinderRegion::volume() const { return std::numbers::pi * radius_ * radius_ * (hi_ - lo_); }

std::unique_ptr<Region> make_region_cylinder(RegionArgs& a) {
  script::ArgReader& args = a.args;
  const std::string dim = args.choice("the cylinder axis", {"x", "y", "z"});
  const double c1 = args.number("the first axis coordinate");
  const double c2 = args.number("the second axis coordinate");
  const double r = args.number("the cylinder radius");
  if (!(r > 0)) args.fail(args.previous(), "illegal region cylinder: radius must be > 0");
  const int axis = dim[0] - 'x';
  const double lo = region_bound(a, axis, 0), hi = region_bound(a, axis, 1);
  if (lo > hi) args.fail(args.previous(), "illegal region cylinder: lo > hi");
  return std::make_unique<CylinderRegion>(axis, c1, c2, r, lo, hi);
}

}  // namespace servodem::core
