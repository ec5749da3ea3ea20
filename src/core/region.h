#pragma once
// Geometric regions (`region ID block|cylinder|sphere …`): inside tests for groups, set,
// insertion and create_box.

#include <memory>
#include <string>

#include "util/source.h"
#include "util/vec3.h"

namespace servodem::core {

class Region {
 public:
  virtual ~Region() = default;
  /// Whether a point is in the region (respecting `side out`).
  bool inside(const Vec3& p) const { return interior(p) != side_out; }
  /// Whether a whole sphere fits in the region (insertion's `all_in yes`).
  virtual bool contains_sphere(const Vec3& centre, double radius) const = 0;
  /// Axis-aligned bounding box of the interior [m]; false if unbounded or `side out`.
  virtual bool bounding_box(Vec3& lo, Vec3& hi) const = 0;
  virtual double volume() const = 0;  ///< [m^3] of the interior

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
  bool contains_sphere(const Vec3& c, double r) const override;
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
  bool contains_sphere(const Vec3& c, double r) const override;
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
  bool contains_sphere(const Vec3& c, double r) const override;
  bool bounding_box(Vec3& lo, Vec3& hi) const override;
  double volume() const override;

 protected:
  bool interior(const Vec3& p) const override;

 private:
  Vec3 centre_;
  double radius_;
};

}  // namespace servodem::core
