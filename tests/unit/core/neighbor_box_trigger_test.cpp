// The half-skin rebuild trigger in a changing box (fix deform): the allowed move shrinks by
// the distance the box's lo and hi corners moved since the last build, as LAMMPS' boxcheck
// does, so periodic images that close in with the box are not missed.
#include <doctest/doctest.h>

#include "core/neighbor.h"

using servodem::Vec3;
using servodem::core::Box;
using servodem::core::NeighborSearch;
using servodem::core::Particles;

TEST_CASE("neighbour trigger: a box that shrank since the build shortens the half skin") {
  Particles p;
  p.add(1, 1, Vec3{0, 0, 0}, 0.001, 2500);
  Box box;
  box.defined = true;
  box.lo = {-0.02, -0.02, 0};
  box.hi = {0.02, 0.02, 0.05};
  NeighborSearch nb;
  nb.settings.skin = 0.001;
  nb.record_build(p, box, 0);
  p.x[0].x = 0.0004;  // 0.4 mm: inside half the skin (0.5 mm)
  CHECK_FALSE(nb.moved_beyond_half_skin(p, box));
  // Each x side moved in by 0.1 mm: the trigger is (1 - 0.2)/2 = 0.4 mm, so 0.39 mm is not
  // beyond it and 0.41 mm is.
  box.lo.x += 0.0001;
  box.hi.x -= 0.0001;
  p.x[0].x = 0.00039;
  CHECK_FALSE(nb.moved_beyond_half_skin(p, box));
  p.x[0].x = 0.00041;
  CHECK(nb.moved_beyond_half_skin(p, box));
  // A new build takes the box as it is: the full half skin again.
  nb.record_build(p, box, 10);
  p.x[0].x += 0.00049;
  CHECK_FALSE(nb.moved_beyond_half_skin(p, box));
}
