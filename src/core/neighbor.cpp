#include "core/neighbor.h"

#include <algorithm>
#include <cmath>

namespace servodem::core {

void CellGrid::bin(const Particles& p, const Box& box, double min_cell) {
  lo_ = box.lo;
  const std::size_t n = p.size();
  // At most a few cells per particle (and a floor for tiny systems): an empty box with a
  // tiny cutoff must not allocate billions of cells.
  const double max_cells = 8.0 * static_cast<double>(n) + 1000.0;
  double cell = std::max(min_cell, 1e-300);
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d)
      total *= std::max(1.0, std::floor(std::max(box.length(d), 1e-300) / cell));
    if (total <= max_cells) break;
    cell *= std::cbrt(total / max_cells) * 1.0001;
  }
  for (int d = 0; d < 3; ++d) {
    const double len = std::max(box.length(d), 1e-300);
    periodic_[d] = box.periodic(d);
    n_[d] = static_cast<int>(std::max(1.0, std::floor(len / cell)));
    width_[d] = len / n_[d];
    inv_width_[d] = 1.0 / width_[d];
  }
  const std::size_t ncell = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cell_.resize(n);
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = static_cast<std::uint32_t>(cell_of(p.x[i]));
    ++start_[cell_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_[i]]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::cell_of(const Vec3& x) const {
  int c[3];
  for (int d = 0; d < 3; ++d) {
    const double t = (x[d] - lo_[d]) * inv_width_[d];
    // Particles outside the grid (in flight past a wall, before removal) go to the edge cells.
    c[d] = t <= 0.0 ? 0 : (t >= n_[d] ? n_[d] - 1 : static_cast<int>(t));
  }
  return index(c[0], c[1], c[2]);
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

void NeighborSearch::build(const Particles& p, const Box& box, double max_radius,
                           ContactTable& pairs, bool want_pairs) {
  grid.bin(p, box, cutoff(max_radius));
  const std::size_t n = p.size();
  pairs.dense = true;
  pairs.owners.clear();
  pairs.offsets.assign(n + 1, 0);
  pairs.partners.clear();
  if (want_pairs) {
    const double cdf = settings.contact_distance_factor;
    const double skin = settings.skin;
    const bool periodic = box.any_periodic();
    std::vector<std::uint32_t> row;
    for (std::size_t i = 0; i < n; ++i) {
      row.clear();
      const Vec3 xi = p.x[i];
      const double ri = p.radius[i];
      const int cell = grid.cell_of(xi);
      grid.for_each_neighbor_cell(cell, [&](int c) {
        auto [begin, end] = grid.members(c);
        // Members are ascending, so skip those not above i in one search.
        const std::uint32_t* it = std::upper_bound(begin, end, static_cast<std::uint32_t>(i));
        for (; it != end; ++it) {
          const std::uint32_t j = *it;
          Vec3 d = xi - p.x[j];
          if (periodic) minimum_image(d, box);
          const double reach = (ri + p.radius[j]) * cdf + skin;
          if (norm2(d) < reach * reach) row.push_back(j);
        }
      });
      std::sort(row.begin(), row.end());
      pairs.partners.insert(pairs.partners.end(), row.begin(), row.end());
      pairs.offsets[i + 1] = static_cast<std::uint32_t>(pairs.partners.size());
    }
  }
  pairs.history.assign(pairs.partners.size() * static_cast<std::size_t>(pairs.history_size), 0.0);
  ++builds;
}

bool NeighborSearch::moved_beyond_half_skin(const Particles& p) const {
  if (x_at_build.size() != p.size()) return true;
  const double limit = 0.25 * settings.skin * settings.skin;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (norm2(p.x[i] - x_at_build[i]) > limit) return true;
  return false;
}

void NeighborSearch::record_build(const Particles& p, std::int64_t step) {
  x_at_build = p.x;
  ids_at_build = p.id;
  last_build_step = step;
}

}  // namespace servodem::core
