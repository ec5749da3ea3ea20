#include "core/neighbor.h"

#include <algorithm>
#include <cmath>

namespace servodem::core {

namespace {

// Cell edge [m] at least `min_cell` wide with at most a few cells per particle (and a floor
// for tiny systems): an empty box with a tiny cutoff must not allocate billions of cells.
double bounded_cell(const Box& box, double min_cell, std::size_t n) {
  const double max_cells = 8.0 * static_cast<double>(n) + 1000.0;
  double cell = std::max(min_cell, 1e-300);
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d)
      total *= std::max(1.0, std::floor(std::max(box.length(d), 1e-300) / cell));
    if (total <= max_cells) break;
    cell *= std::cbrt(total / max_cells) * 1.0001;
  }
  return cell;
}

// Appends to row[m...] the members j of [begin, end) above `self`, not larger than
// `small_limit` [m], within (ri+rj)·cdf + skin [m] of particle self; returns the new count.
// Every candidate above self is stored and the count advances by the distance test's outcome
// (0 or 1): that test is near a coin toss in a bed, too costly as a branch.
template <bool Periodic>
std::size_t scan_run(const std::uint32_t* begin, const std::uint32_t* end, std::uint32_t self,
                     const Vec3* __restrict x, const double* __restrict radius, double cdf,
                     double skin, double small_limit, const Box& box, std::uint32_t* __restrict row,
                     std::size_t m, std::int64_t& tests) {
  const Vec3 xi = x[self];
  const double ri = radius[self];
  std::int64_t above = 0;
  for (const std::uint32_t* it = begin; it != end; ++it) {
    const std::uint32_t j = *it;
    // Predictable (members ascend within a cell, and in cell order after a sort): a branch.
    if (j <= self) continue;
    ++above;
    Vec3 d = xi - x[j];
    if constexpr (Periodic) minimum_image(d, box);
    const double rj = radius[j];
    const double reach = (ri + rj) * cdf + skin;
    row[m] = j;
    m += static_cast<std::size_t>((rj <= small_limit) & (norm2(d) < reach * reach));
  }
  tests += above;
  return m;
}

}  // namespace

void CellGrid::bin(const Particles& p, const Box& box, double min_cell) {
  lo_ = box.lo;
  const double cell = bounded_cell(box, min_cell, p.size());
  for (int d = 0; d < 3; ++d) {
    const double len = std::max(box.length(d), 1e-300);
    periodic_[d] = box.periodic(d);
    n_[d] = static_cast<int>(std::max(1.0, std::floor(len / cell)));
    width_[d] = len / n_[d];
    inv_width_[d] = 1.0 / width_[d];
  }
  finish_bin(p, nullptr, p.size());
}

void CellGrid::bin_subset(const Particles& p, const std::vector<std::uint32_t>& subset,
                          const Box& box, double min_cell) {
  lo_ = box.lo;
  const double cell = bounded_cell(box, min_cell, subset.size());
  for (int d = 0; d < 3; ++d) {
    const double len = std::max(box.length(d), 1e-300);
    periodic_[d] = box.periodic(d);
    n_[d] = static_cast<int>(std::max(1.0, std::floor(len / cell)));
    width_[d] = len / n_[d];
    inv_width_[d] = 1.0 / width_[d];
  }
  finish_bin(p, subset.data(), subset.size());
}

void CellGrid::finish_bin(const Particles& p, const std::uint32_t* subset, std::size_t n) {
  const std::size_t ncell = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cell_.resize(n);
  start_.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = subset ? subset[k] : k;
    cell_[k] = static_cast<std::uint32_t>(cell_of(p.x[i]));
    ++start_[cell_[k] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    sorted_[fill[cell_[k]]++] = subset ? subset[k] : static_cast<std::uint32_t>(k);
}

int CellGrid::cell_of(const Vec3& x) const {
  // Particles outside the grid (in flight past a wall, before removal) go to the edge cells.
  // Written per component: Vec3's operator[] kept the loop from unrolling (110 instructions
  // a call, twice per particle in a build).
  const auto coord = [](double t, int n) {
    return t <= 0.0 ? 0 : (t >= n ? n - 1 : static_cast<int>(t));
  };
  return index(coord((x.x - lo_.x) * inv_width_[0], n_[0]),
               coord((x.y - lo_.y) * inv_width_[1], n_[1]),
               coord((x.z - lo_.z) * inv_width_[2], n_[2]));
}

void CellGrid::cell_range(const Vec3& lo, const Vec3& hi, int range_lo[3], int range_hi[3]) const {
  for (int d = 0; d < 3; ++d) {
    const double a = (lo[d] - lo_[d]) * inv_width_[d];
    const double b = (hi[d] - lo_[d]) * inv_width_[d];
    range_lo[d] = a <= 0.0 ? 0 : (a >= n_[d] ? n_[d] - 1 : static_cast<int>(a));
    range_hi[d] = b <= 0.0 ? 0 : (b >= n_[d] ? n_[d] - 1 : static_cast<int>(b));
  }
}

std::size_t CellGrid::memory_bytes() const {
  return (start_.capacity() + sorted_.capacity() + cell_.capacity()) * 4;
}

void NeighborSearch::bin(const Particles& p, const Box& box, double max_radius) {
  const std::size_t n = p.size();
  double rmin = max_radius;
  for (std::size_t i = 0; i < n; ++i) rmin = std::min(rmin, p.radius[i]);
  split_radius = max_radius;
  large.clear();
  if (n > 0 && max_radius > size_ratio_two_level * rmin) {
    const double limit = size_ratio_split * rmin;
    split_radius = rmin;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = p.radius[i];
      if (r > limit)
        large.push_back(static_cast<std::uint32_t>(i));
      else
        split_radius = std::max(split_radius, r);
    }
  }
  grid.bin(p, box, cutoff(split_radius));
}

void NeighborSearch::build(const Particles& p, const Box& box, double max_radius,
                           ContactTable& pairs, bool want_pairs) {
  bin(p, box, max_radius);
  const std::size_t n = p.size();
  pairs.dense = true;
  pairs.owners.clear();
  pairs.offsets.assign(n + 1, 0);
  pairs.partners.clear();
  std::int64_t tests = 0;
  if (want_pairs) {
    const double cdf = settings.reach_factor();
    const double skin = settings.skin;
    const bool periodic = box.any_periodic();
    const double* radius = p.radius.data();
    const Vec3* x = p.x.data();
    auto within = [&](std::uint32_t i, std::uint32_t j) {
      Vec3 d = x[i] - x[j];
      if (periodic) minimum_image(d, box);
      const double reach = (radius[i] + radius[j]) * cdf + skin;
      return norm2(d) < reach * reach;
    };
    // Pairs with a large particle, (lower index, higher index), found by the large one.
    std::vector<std::uint64_t> extra;
    const bool two_level = !large.empty();
    if (two_level) {
      coarse.bin_subset(p, large, box, cutoff(max_radius));
      const double split = split_radius;
      for (const std::uint32_t i : large) {
        grid.for_each_cell_run_near(x[i], (radius[i] + split) * cdf + skin, [&](int c0, int c1) {
          auto [begin, end] = grid.members(c0, c1);
          for (const std::uint32_t* it = begin; it != end; ++it) {
            const std::uint32_t j = *it;
            if (radius[j] > split) continue;
            ++tests;
            if (within(i, j))
              extra.push_back(i < j ? (std::uint64_t{i} << 32) | j : (std::uint64_t{j} << 32) | i);
          }
        });
        coarse.for_each_neighbor_cell(coarse.cell_of(x[i]), [&](int c) {
          auto [begin, end] = coarse.members(c);
          for (const std::uint32_t* it = std::upper_bound(begin, end, i); it != end; ++it) {
            ++tests;
            if (within(i, *it)) extra.push_back((std::uint64_t{i} << 32) | *it);
          }
        });
      }
      std::sort(extra.begin(), extra.end());
    }
    // Row by row: the 27 cells around i come as 9 runs of consecutive cells, scanned by
    // scan_run into a scratch row (see there). Candidates larger than split_radius are left
    // to the large particles' own search above.
    const double small_limit = two_level ? split_radius : HUGE_VAL;
    std::vector<std::uint32_t>& out = pairs.partners;
    std::vector<std::uint32_t> scratch(64);
    std::size_t next_extra = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t self = static_cast<std::uint32_t>(i);
      std::size_t m = 0;
      if (!two_level || radius[i] <= split_radius) {
        // At most 3 × 3 rows of 2 runs each (a periodic x splits a row where it wraps).
        const std::uint32_t* run_begin[18];
        const std::uint32_t* run_end[18];
        int runs = 0;
        std::size_t candidates = 0;
        grid.for_each_neighbor_run(static_cast<int>(grid.binned_cell(i)), [&](int c0, int c1) {
          auto [begin, end] = grid.members(c0, c1);
          if (begin == end) return;
          run_begin[runs] = begin;
          run_end[runs] = end;
          candidates += static_cast<std::size_t>(end - begin);
          ++runs;
        });
        if (scratch.size() < candidates) scratch.resize(2 * candidates);
        std::uint32_t* row = scratch.data();
        for (int r = 0; r < runs; ++r)
          m = periodic ? scan_run<true>(run_begin[r], run_end[r], self, x, radius, cdf, skin,
                                        small_limit, box, row, m, tests)
                       : scan_run<false>(run_begin[r], run_end[r], self, x, radius, cdf, skin,
                                         small_limit, box, row, m, tests);
      }
      const std::size_t row_begin = out.size();
      out.insert(out.end(), scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(m));
      for (; next_extra < extra.size() && (extra[next_extra] >> 32) == i; ++next_extra)
        out.push_back(static_cast<std::uint32_t>(extra[next_extra] & 0xffffffffu));
      // Runs come in cell order: after a spatial sort the row is already ascending.
      const auto first = out.begin() + static_cast<std::ptrdiff_t>(row_begin);
      if (!std::is_sorted(first, out.end())) std::sort(first, out.end());
      pairs.offsets[i + 1] = static_cast<std::uint32_t>(out.size());
    }
  }
  last_build_tests = tests;
  pairs.history.assign(pairs.partners.size() * static_cast<std::size_t>(pairs.history_size), 0.0);
  ++builds;
}

bool NeighborSearch::moved_beyond_half_skin(const Particles& p, const Box& box) const {
  if (x_at_build.size() != p.size()) return true;
  double limit = 0.25 * settings.skin * settings.skin;
  if (box.lo != box_lo_at_build || box.hi != box_hi_at_build) {
    // LAMMPS 2013 (LIGGGHTS 3.8) squares the half of the reduced skin without clamping it at
    // zero; the same here, so rebuilds fall on the same steps.
    const double moved = norm(box.lo - box_lo_at_build) + norm(box.hi - box_hi_at_build);
    const double half = 0.5 * (settings.skin - moved);
    limit = half * half;
  }
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (norm2(p.x[i] - x_at_build[i]) > limit) return true;
  return false;
}

void NeighborSearch::record_build(const Particles& p, const Box& box, std::int64_t step) {
  x_at_build = p.x;
  box_lo_at_build = box.lo;
  box_hi_at_build = box.hi;
  ids_at_build = p.id;
  last_build_step = step;
}

}  // namespace servodem::core
