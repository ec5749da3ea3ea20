#pragma once
// Contacts evaluated again at output time, for the local computes (pair/gran/local,
// wall/gran/local). LIGGGHTS 3.8 reports each touching contact as its law gives it with the
// end-of-step state (positions and the velocities after the second half kick) and the history
// already updated this step, without updating it again: the forces printed differ from those
// applied during the step by the half kick (~1e-4 relative in a settled bed). Nothing here runs
// on a step that writes no local output.

#include <cstdint>
#include <functional>

#include "util/vec3.h"

namespace servodem::core {

/// One touching particle–particle contact, i the owner of the pair-list entry.
struct PairContactReport {
  std::uint32_t i = 0, j = 0;       ///< local particle indices
  Vec3 force_i;                     ///< force on i [N] (the force on j is its opposite)
  Vec3 torque_i;                    ///< torque on i about its centre [N m]
  const double* history = nullptr;  ///< the contact's history (ξ [m], then M [N m]); may be null
  bool periodic = false;            ///< the pair touches across a periodic boundary
};

/// One touching particle–triangle contact of a mesh wall.
struct WallContactReport {
  int mesh_index = 0;               ///< index of the mesh in the wall's `meshes` list (0-based)
  int tri = 0;                      ///< triangle id within the mesh
  std::uint32_t i = 0;              ///< local particle index
  Vec3 contact_point;               ///< closest point of the triangle [m]
  Vec3 wall_velocity;               ///< velocity of the triangle at the contact point [m/s]
  Vec3 force_i;                     ///< force on the particle [N]
  Vec3 torque_i;                    ///< torque on the particle about its centre [N m]
  const double* history = nullptr;  ///< the contact's history; may be null
  double dist = 0;                  ///< centre to contact point [m]
};

using PairContactVisitor = std::function<void(const PairContactReport&)>;
using WallContactVisitor = std::function<void(const WallContactReport&)>;

}  // namespace servodem::core
