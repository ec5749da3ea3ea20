// `region ID cone x|y|z c1 c2 radlo radhi lo hi`: a cone frustum along an axis.

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/region_styles.h"
#include "util/strings.h"

namespace servodem::core {

namespace {

// Squared distance [m^2] from (px, py) to the segment (ax, ay)–(bx, by) in a plane.
double segment_distance2(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay;
  const double len2 = ux * ux + uy * uy;
  double t = len2 > 0 ? ((px - ax) * ux + (py - ay) * uy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = px - (ax + t * ux), dy = py - (ay + t * uy);
  return dx * dx + dy * dy;
}

}  // namespace

// The distance from the axis and the axial coordinate; the centre (c1, c2) is in (y, z) for
// x, (x, z) for y and (x, y) for z, as the cylinder.
void ConeRegion::split(const Vec3& p, double& radial, double& axial) const {
  const int d1 = dim_ == 0 ? 1 : 0, d2 = dim_ == 2 ? 1 : 2;
  radial = std::hypot(p[d1] - c1_, p[d2] - c2_);
  axial = p[dim_];
}

bool ConeRegion::interior(const Vec3& p) const {
  double radial, axial;
  split(p, radial, axial);
  // LIGGGHTS' test: the radius interpolated linearly along the axis, surface included.
  const double current = rlo_ + (axial - lo_) * (rhi_ - rlo_) / (hi_ - lo_);
  return radial <= current && axial >= lo_ && axial <= hi_;
}

bool ConeRegion::fits_inside(const Vec3& c, double r) const {
  if (!interior(c)) return false;
  double radial, axial;
  split(c, radial, axial);
  if (axial - lo_ < r || hi_ - axial < r) return false;
  // The slanted side, in the half plane (radial, axial) through the centre.
  return segment_distance2(radial, axial, rlo_, lo_, rhi_, hi_) >= r * r;
}

bool ConeRegion::fits_outside(const Vec3& c, double r) const {
  if (interior(c)) return false;
  if (hi_ < lo_) return true;  // an empty cone
  double radial, axial;
  split(c, radial, axial);
  // Nearest of the bottom disc, the slanted side and the top disc.
  const double d2 = std::min({segment_distance2(radial, axial, 0, lo_, rlo_, lo_),
                              segment_distance2(radial, axial, rlo_, lo_, rhi_, hi_),
                              segment_distance2(radial, axial, 0, hi_, rhi_, hi_)});
  return d2 >= r * r;
}

bool ConeRegion::bounding_box(Vec3& lo, Vec3& hi) const {
  if (side_out) return false;
  const double rmax = std::max(rlo_, rhi_);
  const int d1 = dim_ == 0 ? 1 : 0, d2 = dim_ == 2 ? 1 : 2;
  lo[dim_] = lo_;
  hi[dim_] = hi_;
  lo[d1] = c1_ - rmax;
  hi[d1] = c1_ + rmax;
  lo[d2] = c2_ - rmax;
  hi[d2] = c2_ + rmax;
  return true;
}

double ConeRegion::volume() const {
  const double h = std::max(hi_ - lo_, 0.0);
  return std::numbers::pi * h * (rlo_ * rlo_ + rlo_ * rhi_ + rhi_ * rhi_) / 3.0;
}

std::unique_ptr<Region> make_region_cone(RegionArgs& a) {
  script::ArgReader& args = a.args;
  const std::string dim = args.choice("the cone axis", {"x", "y", "z"});
  const double c1 = args.number("the first axis coordinate");
  const double c2 = args.number("the second axis coordinate");
  const double rlo = args.number("the radius at the low end");
  if (rlo < 0) args.fail(args.previous(), "illegal radius in region cone: must be >= 0");
  const double rhi = args.number("the radius at the high end");
  if (rhi < 0) args.fail(args.previous(), "illegal radius in region cone: must be >= 0");
  if (rlo == 0 && rhi == 0)
    args.fail(args.previous(), "illegal radius in region cone: both radii are 0");
  const int axis = dim[0] - 'x';
  const bool lo_edge = !args.done() && args.peek().text == "EDGE";
  const double lo = region_bound(a, axis, 0);
  // LIGGGHTS 3.8's cone reads its high end with two slips, kept so scripts give the same
  // region: a low end of EDGE makes the high end the box face whatever is written, and on
  // the y axis an INF high end is the box face too.
  const script::Word& hw = args.next("the high end of the cone");
  double hi;
  if (hw.text == "INF" || lo_edge) {
    if (!a.box.defined)
      args.fail(hw, fmt::format("'{}' can only be used once the box exists", hw.text));
    hi = hw.text == "INF" && axis != 1 ? 1e300 : a.box.hi[axis];
  } else {
    auto v = parse_double(hw.text);
    if (!v)
      args.fail(hw,
                fmt::format("expected a number for the high end of the cone, got '{}'{}", hw.text,
                            hw.text == "EDGE" ? " (LIGGGHTS 3.8 takes EDGE here only when "
                                                "the low end is EDGE too)"
                                              : ""));
    hi = *v;
  }
  if (lo == hi) args.fail(args.previous(), "illegal cone length in region cone: lo = hi");
  return std::make_unique<ConeRegion>(axis, c1, c2, rlo, rhi, lo, hi);
}

}  // namespace servodem::core
