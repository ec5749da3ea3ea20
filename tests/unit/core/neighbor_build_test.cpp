// The pair-list build: the runs of cells it scans are the 27 neighbour cells, each once, on
// small and periodic grids; and the list equals a brute-force search with ascending rows
// whatever the particles' order (shuffled, or sorted by cell).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/box.h"
#include "core/contact_table.h"
#include "core/neighbor.h"
#include "core/particles.h"

using servodem::Vec3;
using servodem::core::BoundaryStyle;
using servodem::core::Box;
using servodem::core::CellGrid;
using servodem::core::ContactTable;
using servodem::core::NeighborSearch;
using servodem::core::Particles;

namespace {

// A box of `cells` × 3 × 4 cells of width 1 m (x periodic or not, y periodic, z fixed).
Box grid_box(int cells_x, bool periodic_x) {
  Box box;
  box.defined = true;
  box.lo = {0, 0, 0};
  box.hi = {static_cast<double>(cells_x), 3, 4};
  for (int d = 0; d < 3; ++d) {
    const bool per = d == 1 || (d == 0 && periodic_x);
    const BoundaryStyle s = per ? BoundaryStyle::periodic : BoundaryStyle::fixed;
    box.boundary[d] = {s, s};
    box.initial_lo[d] = box.lo[d];
    box.initial_hi[d] = box.hi[d];
  }
  return box;
}

// Spheres of radius 0.1–0.3 m at random places in `box`, in random order.
Particles random_particles(const Box& box, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (int k = 0; k < count; ++k) {
    const Vec3 at{box.lo.x + u(gen) * box.length(0), box.lo.y + u(gen) * box.length(1),
                  box.lo.z + u(gen) * box.length(2)};
    p.add(k + 1, 1, at, 0.1 + 0.2 * u(gen), 2500.0);
  }
  return p;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Particles& p, const Box& box,
                                                                 double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.x[i] - p.x[j];
      servodem::core::minimum_image(d, box);
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (norm2(d) < reach * reach)
        out.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  return out;
}

}  // namespace

TEST_CASE("cell grid: the runs along x cover the 27 neighbour cells, each once") {
  for (const int cells_x : {1, 2, 3, 5}) {
    for (const bool periodic_x : {false, true}) {
      CAPTURE(cells_x);
      CAPTURE(periodic_x);
      const Box box = grid_box(cells_x, periodic_x);
      Particles none;
      CellGrid grid;
      grid.bin(none, box, 1.0);
      REQUIRE(grid.dims()[0] == cells_x);
      const int ncell = grid.dims()[0] * grid.dims()[1] * grid.dims()[2];
      for (int cell = 0; cell < ncell; ++cell) {
        std::vector<int> want, got;
        grid.for_each_neighbor_cell(cell, [&want](int c) { want.push_back(c); });
        grid.for_each_neighbor_run(cell, [&got](int c0, int c1) {
          CHECK(c0 <= c1);
          for (int c = c0; c <= c1; ++c) got.push_back(c);
        });
        std::sort(want.begin(), want.end());
        std::sort(got.begin(), got.end());
        CHECK(got == want);
      }
    }
  }
}

TEST_CASE("pair list build: brute-force pairs and ascending rows, shuffled or sorted by cell") {
  for (const bool periodic_x : {false, true}) {
    CAPTURE(periodic_x);
    const Box box = grid_box(5, periodic_x);
    Particles p = random_particles(box, 300, periodic_x ? 7u : 3u);
    for (const bool sorted : {false, true}) {
      CAPTURE(sorted);
      NeighborSearch ns;
      ns.settings.skin = 0.05;
      if (sorted) {
        ns.bin(p, box, 0.3);
        p.permute(ns.grid.spatial_order());
      }
      ContactTable pairs;
      ns.build(p, box, 0.3, pairs, true);
      std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
      for (std::size_t r = 0; r < pairs.rows(); ++r) {
        CHECK(std::is_sorted(pairs.partners.begin() + pairs.offsets[r],
                             pairs.partners.begin() + pairs.offsets[r + 1]));
        for (std::size_t k = pairs.offsets[r]; k < pairs.offsets[r + 1]; ++k)
          got.emplace_back(static_cast<std::uint32_t>(r), pairs.partners[k]);
      }
      std::sort(got.begin(), got.end());
      CHECK(got == brute_force(p, box, 0.05));
      CHECK(!got.empty());
    }
  }
}
