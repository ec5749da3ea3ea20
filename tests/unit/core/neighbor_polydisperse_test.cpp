// The neighbour search with particles 100× apart in size: the pair list equals a brute-force
// search, and the number of distance tests per particle stays bounded (issue 9: "neighbour
// search still O(N)"); counted, not timed.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/box.h"
#include "core/contact_table.h"
#include "core/neighbor.h"
#include "core/particles.h"

using servodem::Vec3;
using servodem::core::BoundaryStyle;
using servodem::core::Box;
using servodem::core::ContactTable;
using servodem::core::NeighborSearch;
using servodem::core::Particles;

namespace {

constexpr double small_r = 0.0005;  // [m]
constexpr double large_r = 0.05;    // [m], 100× the small radius
constexpr double skin = 0.0002;     // [m]

// One layer of small spheres on a jittered square lattice over a side × side floor, with
// `n_large` large spheres resting on it in a row along x (touching the layer and, when
// close, each other), and a few small ones on the large ones' sides.
void make_bed(Particles& p, Box& box, double side, int n_large, bool periodic) {
  box.defined = true;
  box.lo = {0, 0, 0};
  box.hi = {side, side, 0.2};
  for (int d = 0; d < 3; ++d) {
    const BoundaryStyle s = periodic && d < 2 ? BoundaryStyle::periodic : BoundaryStyle::fixed;
    box.boundary[d] = {s, s};
    box.initial_lo[d] = box.lo[d];
    box.initial_hi[d] = box.hi[d];
  }
  const double spacing = 2.1 * small_r;
  const int m = static_cast<int>(side / spacing);
  unsigned state = 12345u;
  auto jitter = [&state] {
    state = state * 1103515245u + 12345u;
    return 0.00005 * (((state >> 8) % 1000) / 1000.0 - 0.5);
  };
  std::int64_t id = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
      p.add(++id, 1, {spacing * (i + 0.5) + jitter(), spacing * (j + 0.5) + jitter(), small_r},
            small_r, 2500.0);
  for (int k = 0; k < n_large; ++k) {
    // Periodic beds put the first large sphere across the x boundary.
    const double cx =
        periodic ? std::fmod(side * (k + 0.02) / n_large + side, side) : side * (k + 0.5) / n_large;
    const Vec3 c{cx, 0.5 * side, 2 * small_r + large_r};
    p.add(++id, 1, c, large_r, 2500.0);
    for (int s = 0; s < 8; ++s) {
      const double a = 0.785398 * s;
      const double reach = large_r + small_r + 0.5 * skin;
      Vec3 x{c.x + reach * std::cos(a), c.y + reach * std::sin(a), c.z};
      if (periodic) x.x = std::fmod(x.x + side, side);
      p.add(++id, 1, x, small_r, 2500.0);
    }
  }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> list_of(const ContactTable& t) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t r = 0; r < t.rows(); ++r)
    for (std::size_t k = t.offsets[r]; k < t.offsets[r + 1]; ++k)
      out.emplace_back(static_cast<std::uint32_t>(r), t.partners[k]);
  return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Particles& p, const Box& box,
                                                                 double cdf, double skin_m) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.x[i] - p.x[j];
      servodem::core::minimum_image(d, box);
      const double reach = (p.radius[i] + p.radius[j]) * cdf + skin_m;
      if (norm2(d) < reach * reach)
        out.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  return out;
}

// Distance tests of a single grid with cells sized on the largest particle (the search before
// the two-level one): every particle tests the higher-indexed ones in its 27 cells.
std::int64_t single_grid_tests(const Particles& p, const Box& box, const NeighborSearch& ns,
                               double rmax) {
  servodem::core::CellGrid grid;
  grid.bin(p, box, ns.cutoff(rmax));
  std::int64_t tests = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    grid.for_each_neighbor_cell(grid.cell_of(p.x[i]), [&](int c) {
      auto [begin, end] = grid.members(c);
      tests += end - std::upper_bound(begin, end, static_cast<std::uint32_t>(i));
    });
  return tests;
}

double max_radius(const Particles& p) {
  double r = 0;
  for (double x : p.radius) r = std::max(r, x);
  return r;
}

}  // namespace

TEST_CASE("neighbour search, particles 100x apart: same pairs as a brute-force search") {
  for (const bool periodic : {false, true}) {
    CAPTURE(periodic);
    Particles p;
    Box box;
    make_bed(p, box, 0.11, 1 + (periodic ? 1 : 0), periodic);
    NeighborSearch ns;
    ns.settings.skin = skin;
    ContactTable pairs;
    ns.build(p, box, max_radius(p), pairs, true);
    CHECK(ns.large.size() == (periodic ? 2u : 1u));
    CHECK(ns.split_radius == small_r);
    const auto got = list_of(pairs);
    const auto want = brute_force(p, box, 1.0, skin);
    CHECK(got.size() == want.size());
    CHECK(got == want);
  }
}

TEST_CASE("neighbour search, particles 100x apart: distance tests per particle stay bounded") {
  // The same bed at 1× and 4× the floor area, with 1 and 4 large spheres: the tests per
  // particle stay about the same (a single grid sized on the large spheres tests thousands
  // per particle, growing with the bed: see the message).
  double per_particle[2];
  for (int k = 0; k < 2; ++k) {
    Particles p;
    Box box;
    make_bed(p, box, k == 0 ? 0.11 : 0.22, k == 0 ? 1 : 4, false);
    NeighborSearch ns;
    ns.settings.skin = skin;
    ContactTable pairs;
    ns.build(p, box, max_radius(p), pairs, true);
    per_particle[k] = static_cast<double>(ns.last_build_tests) / static_cast<double>(p.size());
    const double n = static_cast<double>(p.size());
    MESSAGE("N = " << p.size() << ": " << per_particle[k] << " distance tests per particle ("
                   << static_cast<double>(single_grid_tests(p, box, ns, max_radius(p))) / n
                   << " with one grid sized on the large spheres), "
                   << static_cast<double>(pairs.entries()) / n << " pairs per particle");
    CHECK(per_particle[k] < 40.0);
  }
  CHECK(per_particle[1] < 1.3 * per_particle[0]);
}

TEST_CASE("neighbour search: monodisperse beds keep one grid") {
  Particles p;
  Box box;
  make_bed(p, box, 0.02, 0, false);
  NeighborSearch ns;
  ns.settings.skin = skin;
  ContactTable pairs;
  ns.build(p, box, max_radius(p), pairs, true);
  CHECK(ns.large.empty());
  CHECK(ns.split_radius == small_r);
  CHECK(list_of(pairs) == brute_force(p, box, 1.0, skin));
}
