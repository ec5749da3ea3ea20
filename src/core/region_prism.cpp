// `region ID prism xlo xhi ylo yhi zlo zhi xy xz yz`: a parallelepiped, the box sheared by
// three tilt factors as a triclinic LAMMPS box.

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/region_styles.h"

namespace servodem::core {

namespace {

// Squared distance [m^2] from p to the segment a–b.
double segment_distance2(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 u = b - a;
  const double t = std::clamp(dot(p - a, u) / norm2(u), 0.0, 1.0);
  return norm2(p - (a + t * u));
}

// Squared distance [m^2] from p to the parallelogram o + s u + t v, s, t in [0, 1].
double parallelogram_distance2(const Vec3& p, const Vec3& o, const Vec3& u, const Vec3& v) {
  const Vec3 d = p - o;
  const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v);
  const double du = dot(d, u), dv = dot(d, v);
  const double det = uu * vv - uv * uv;
  const double s = (du * vv - dv * uv) / det, t = (dv * uu - du * uv) / det;
  if (s >= 0 && s <= 1 && t >= 0 && t <= 1) return norm2(d - s * u - t * v);
  return std::min({segment_distance2(p, o, o + u), segment_distance2(p, o, o + v),
                   segment_distance2(p, o + u, o + u + v), segment_distance2(p, o + v, o + u + v)});
}

}  // namespace

PrismRegion::PrismRegion(const Vec3& lo, const Vec3& hi, double xy, double xz, double yz)
    : lo_(lo), a_{hi.x - lo.x, 0, 0}, b_{xy, hi.y - lo.y, 0}, c_{xz, yz, hi.z - lo.z} {
  // The inverse of the upper-triangular edge matrix h = [a b c], as LAMMPS forms it.
  const double h00 = a_.x, h01 = xy, h02 = xz, h11 = b_.y, h12 = yz, h22 = c_.z;
  hinv_[0][0] = 1.0 / h00;
  hinv_[0][1] = -h01 / (h00 * h11);
  hinv_[0][2] = (h01 * h12 - h02 * h11) / (h00 * h11 * h22);
  hinv_[1][1] = 1.0 / h11;
  hinv_[1][2] = -h12 / (h11 * h22);
  hinv_[2][2] = 1.0 / h22;
  // Scaled by the largest component first, so an INF edge (2e20 m) squares without overflow.
  const auto unit = [](Vec3 v) {
    v = v / std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return v / norm(v);
  };
  const Vec3 ua = unit(a_), ub = unit(b_), uc = unit(c_);
  face_[0] = unit(cross(ua, ub));
  face_[1] = -face_[0];
  face_[2] = unit(cross(uc, ua));
  face_[3] = -face_[2];
  face_[4] = unit(cross(ub, uc));
  face_[5] = -face_[4];
}

bool PrismRegion::interior(const Vec3& p) const {
  const Vec3 d = p - lo_;
  const double ta = hinv_[0][0] * d.x + hinv_[0][1] * d.y + hinv_[0][2] * d.z;
  const double tb = hinv_[1][1] * d.y + hinv_[1][2] * d.z;
  const double tc = hinv_[2][2] * d.z;
  return ta >= 0.0 && ta <= 1.0 && tb >= 0.0 && tb <= 1.0 && tc >= 0.0 && tc <= 1.0;
}

bool PrismRegion::fits_inside(const Vec3& c, double r) const {
  if (!interior(c)) return false;
  const Vec3 far = lo_ + a_ + b_ + c_;
  // Even faces pass through the low corner, odd ones through the opposite corner.
  for (int i = 0; i < 6; ++i)
    if (dot(c - (i % 2 ? far : lo_), face_[i]) < r) return false;
  return true;
}

bool PrismRegion::fits_outside(const Vec3& c, double r) const {
  if (interior(c)) return false;
  const double d2 = std::min(
      {parallelogram_distance2(c, lo_, a_, b_), parallelogram_distance2(c, lo_ + c_, a_, b_),
       parallelogram_distance2(c, lo_, a_, c_), parallelogram_distance2(c, lo_ + b_, a_, c_),
       parallelogram_distance2(c, lo_, b_, c_), parallelogram_distance2(c, lo_ + a_, b_, c_)});
  return d2 >= r * r;
}

bool PrismRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  const double xlo = std::min(lo_.x, lo_.x + b_.x),
               xhi = std::max(lo_.x + a_.x, lo_.x + a_.x + b_.x);
  lo = {std::min(xlo, xlo + c_.x), std::min(lo_.y, lo_.y + c_.y), lo_.z};
  hi = {std::max(xhi, xhi + c_.x), std::max(lo_.y + b_.y, lo_.y + b_.y + c_.y), lo_.z + c_.z};
  return true;
}

double PrismRegion::volume() const { return a_.x * b_.y * c_.z; }

std::unique_ptr<Region> make_region_prism(RegionArgs& a) {
  script::ArgReader& args = a.args;
  Vec3 lo, hi;
  // INF is LIGGGHTS' 1e20 m here (its prism's BIG), so edge products stay finite.
  constexpr double big = 1e20;
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(region_bound(a, d, 0), -big);
    hi[d] = std::min(region_bound(a, d, 1), big);
    if (lo[d] >= hi[d])
      args.fail(args.previous(),
                fmt::format("illegal region prism: {}lo >= {}hi", char('x' + d), char('x' + d)));
  }
  double tilt[3];
  const char* names[3] = {"xy", "xz", "yz"};
  const int dims[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 3; ++k) {
    tilt[k] = args.number(fmt::format("the {} tilt", names[k]));
    // A shear along a dimension infinite at both ends has no defined edge (LIGGGHTS' rule).
    for (int d : dims[k])
      if (tilt[k] != 0.0 && lo[d] == -big && hi[d] == big)
        args.fail(args.previous(),
                  fmt::format("illegal region prism: a non-zero {} tilt needs {} bounded at one "
                              "end at least",
                              names[k], char('x' + d)));
  }
  return std::make_unique<PrismRegion>(lo, hi, tilt[0], tilt[1], tilt[2]);
}

}  // namespace servodem::core
