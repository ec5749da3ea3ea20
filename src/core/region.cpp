#include "core/region.h"

#include <cmath>
#include <numbers>

namespace servodem::core {

bool BlockRegion::interior(const Vec3& p) const {
  return p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y && p.z >= lo_.z &&
         p.z <= hi_.z;
}
bool BlockRegion::contains_sphere(const Vec3& c, double r) const {
  if (side_out) return !interior(c);  // approximate for the rare outside case
  return c.x - r >= lo_.x && c.x + r <= hi_.x && c.y - r >= lo_.y && c.y + r <= hi_.y &&
         c.z - r >= lo_.z && c.z + r <= hi_.z;
}
bool BlockRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  lo = lo_;
  hi = hi_;
  return true;
}
double BlockRegion::volume() const { return (hi_.x - lo_.x) * (hi_.y - lo_.y) * (hi_.z - lo_.z); }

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
bool CylinderRegion::contains_sphere(const Vec3& c, double r) const {
  if (side_out) return !interior(c);
  double a, b, axial;
  split(dim_, c, a, b, axial);
  const double da = a - c1_, db = b - c2_;
  const double inner = radius_ - r;
  return inner >= 0 && da * da + db * db <= inner * inner && axial - r >= lo_ && axial + r <= hi_;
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

bool SphereRegion::interior(const Vec3& p) const { return norm2(p - centre_) <= radius_ * radius_; }
bool SphereRegion::contains_sphere(const Vec3& c, double r) const {
  if (side_out) return !interior(c);
  const double inner = radius_ - r;
  return inner >= 0 && norm2(c - centre_) <= inner * inner;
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

}  // namespace servodem::core
