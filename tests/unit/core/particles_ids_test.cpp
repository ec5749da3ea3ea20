// Stable ids map to local indices through a dense array while the ids are about as many as
// the particles, and through a hash map when a data file numbers them sparsely (1, 10^12):
// memory stays bounded by the particle count either way.
#include <doctest/doctest.h>

#include <vector>

#include "core/particles.h"

using servodem::Vec3;
using servodem::core::ParticleId;
using servodem::core::Particles;

TEST_CASE("particle ids: dense, then sparse, then dense again") {
  Particles p;
  for (ParticleId id = 1; id <= 100; ++id) p.add(id, 1, Vec3{}, 0.001, 2500);
  CHECK_FALSE(p.sparse_ids());
  CHECK(p.index_of(37) == 36);
  CHECK(p.index_of(101) == -1);
  CHECK(p.index_of(0) == -1);

  const ParticleId huge = ParticleId{1} << 40;
  p.add(huge, 1, Vec3{}, 0.001, 2500);
  CHECK(p.sparse_ids());
  CHECK(p.index_of(huge) == 100);
  CHECK(p.index_of(37) == 36);
  CHECK(p.index_of(huge + 1) == -1);
  CHECK(p.max_id() == huge);
  CHECK(p.memory_bytes() < 1'000'000);  // no array up to 2^40 (8 TB)

  // Reordering keeps every id attached, in either map.
  std::vector<std::uint32_t> reversed(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    reversed[k] = static_cast<std::uint32_t>(p.size() - 1 - k);
  p.permute(reversed);
  CHECK(p.index_of(huge) == 0);
  CHECK(p.index_of(1) == 100);
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.index_of(p.id[i]) == static_cast<long>(i));

  // Without the far id the dense array serves again.
  std::vector<char> flag(p.size(), 0);
  flag[0] = 1;
  p.remove_if_flagged(flag);
  CHECK_FALSE(p.sparse_ids());
  CHECK(p.index_of(huge) == -1);
  CHECK(p.index_of(100) == 0);
  CHECK(p.index_of(1) == 99);
}
