#pragma once
// The simulation box: bounds [m] and the boundary style of each side.

#include <array>
#include <string>

#include "util/vec3.h"

namespace servodem::core {

/// LAMMPS boundary letters: p periodic, f fixed, s shrink-wrapped, m shrink-wrapped with a minimum.
enum class BoundaryStyle : char { periodic = 'p', fixed = 'f', shrink = 's', shrink_min = 'm' };

struct Box {
  bool defined = false;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};                  ///< current bounds [m]
  Vec3 initial_lo{0, 0, 0}, initial_hi{0, 0, 0};  ///< bounds at create_box (limits for 'm') [m]
  std::array<std::array<BoundaryStyle, 2>, 3> boundary{
      {{BoundaryStyle::periodic, BoundaryStyle::periodic},
       {BoundaryStyle::periodic, BoundaryStyle::periodic},
       {BoundaryStyle::periodic, BoundaryStyle::periodic}}};

  bool periodic(int dim) const { return boundary[dim][0] == BoundaryStyle::periodic; }
  bool any_periodic() const { return periodic(0) || periodic(1) || periodic(2); }
  bool shrink_wrapped(int dim, int side) const {
    return boundary[dim][side] == BoundaryStyle::shrink ||
           boundary[dim][side] == BoundaryStyle::shrink_min;
  }
  bool any_shrink_wrapped() const;
  double length(int dim) const { return hi[dim] - lo[dim]; }
  Vec3 lengths() const { return hi - lo; }
  double volume() const { return length(0) * length(1) * length(2); }
  /// "pp ff mm" style text for dump headers.
  std::string boundary_text() const;
};

}  // namespace servodem::core
