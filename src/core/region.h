#pragma once
// Geometric regions (`region ID block|cylinder|sphere|cone|prism|plane|union|intersect …`):
// inside tests for groups, set, delete_atoms, insertion and create_box.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "util/source.h"
#include "util/vec3.h"

namespace servodem::core {

class Region {
 public:
  virtual ~Region() = default;
  /// Whether a point is in the region (respecting `side out`).
  bool inside(const Vec3& p) const { return interior(p) != side_out; }
  /// Whether a whole sphere (centre [m], radius [m]) fits in the region (insertion's
  /// `all_in yes`): as LIGGGHTS, its centre inside and no surface nearer than the radius.
  bool contains_sphere(const Vec3& centre, double radius) const {
    return side_out ? fits_outside(centre, radius) : fits_inside(centre, radius);
  }
  /// Whether a whole sphere lies outside the region (the complement of contains_sphere's
  /// test; union and intersect build on it).
  bool avoids_sphere(const Vec3& centre, double radius) const {
    return side_out ? fits_inside(centre, radius) : fits_outside(centre, radius);
  }
  /// Axis-aligned bounding box of the interior [m]; false if unbounded or `side out`.
  virtual bool bounding_box(Vec3& lo, Vec3& hi) const = 0;
  /// [m^3] of the shape's interior (side ignored); infinite for an unbounded shape.
  virtual double volume() const = 0;

  /// Whether the sphere lies in the shape (side ignored): centre inside, surfaces >= r away.
  virtual bool fits_inside(const Vec3& c, double r) const = 0;
  /// Whether the sphere lies outside the shape (side ignored): centre outside, shape >= r away.
  virtual bool fits_outside(const Vec3& c, double r) const = 0;

  std::string id;
  std::string style;
  bool side_out = false;
  SourceSpan defined_at;

 protected:
  virtual bool interior(const Vec3& p) const = 0;
};

class BlockRegion : public Region {
 public:
  BlockRegion(const Vec3& lo, const Vec3& hi) : lo_(lo), hi_(hi) {}
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

 protected:
  bool interior(const Vec3& p) const override;

 private:
  Vec3 lo_, hi_;
};

/// A finite cylinder along axis `dim` (0 x, 1 y, 2 z) with centre (c1, c2) in the other two.
class CylinderRegion : public Region {
 public:
  CylinderRegion(int dim, double c1, double c2, double radius, double lo, double hi)
      : dim_(dim), c1_(c1), c2_(c2), radius_(radius), lo_(lo), hi_(hi) {}
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  int dim_;
  double c1_, c2_, radius_, lo_, hi_;
};

class SphereRegion : public Region {
 public:
  SphereRegion(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  Vec3 centre_;
  double radius_;
};

/// A cone frustum along axis `dim` (0 x, 1 y, 2 z), centre (c1, c2) in the other two (as
/// the cylinder), radius `radius_lo` at axial `lo` and `radius_hi` at `hi` [m]. lo > hi
/// is accepted (as LIGGGHTS) and gives an empty region.
class ConeRegion : public Region {
 public:
  ConeRegion(int dim, double c1, double c2, double radius_lo, double radius_hi, double lo,
             double hi)
      : dim_(dim), c1_(c1), c2_(c2), rlo_(radius_lo), rhi_(radius_hi), lo_(lo), hi_(hi) {}
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  void split(const Vec3& p, double& radial, double& axial) const;
  int dim_;
  double c1_, c2_, rlo_, rhi_, lo_, hi_;
};

/// A parallelepiped: the box lo..hi sheared by the tilts xy, xz, yz [m] (edge vectors
/// a = (hi.x-lo.x, 0, 0), b = (xy, hi.y-lo.y, 0), c = (xz, yz, hi.z-lo.z) from lo).
class PrismRegion : public Region {
 public:
  PrismRegion(const Vec3& lo, const Vec3& hi, double xy, double xz, double yz);
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  Vec3 lo_, a_, b_, c_;     // corner and edge vectors [m]
  double hinv_[3][3] = {};  // box → tilt coordinates (upper triangular)
  Vec3 face_[6];            // inward unit normals: lo z, hi z, lo y, hi y, lo x, hi x
};

/// The half space on the normal's side of a plane through `point` (the plane included).
class PlaneRegion : public Region {
 public:
  PlaneRegion(const Vec3& point, const Vec3& unit_normal) : p_(point), n_(unit_normal) {}
  bool fits_inside(const Vec3& c, double r) const override;
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  Vec3 p_, n_;
};

/// `union` (a point in any sub-region) or `intersect` (in all), each sub-region with its own
/// side. The sub-regions stay owned by the simulation's table, which never drops a region.
class CompoundRegion : public Region {
 public:
  CompoundRegion(bool is_union, std::vector<const Region*> parts)
      : union_(is_union), parts_(std::move(parts)) {}
  /// Union: the sphere fits in one sub-region (a sphere across two is not counted).
  /// Intersect: in every sub-region (exact).
  bool fits_inside(const Vec3& c, double r) const override;
  /// Union: clear of every sub-region (exact). Intersect: clear of one (conservative).
  bool fits_outside(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  /// A midpoint-rule estimate on a 100^3 grid over the bounding box, computed once.
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  bool shape_box(Vec3& lo, Vec3& hi) const;  // as bounding_box, side ignored
  bool union_;
  std::vector<const Region*> parts_;
  mutable std::optional<double> volume_;
};

}  // namespace servodem::core
