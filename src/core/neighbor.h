#pragma once
// Neighbour search: a cell grid over the box, the half pair list built from it, and the
// displacement check that decides when to rebuild (`neighbor SKIN bin`, `neigh_modify`).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/box.h"
#include "core/contact_table.h"
#include "core/particles.h"

namespace servodem::core {

struct NeighborSettings {
  double skin = 0.001;  ///< [m] (si default; cgs 0.1 cm)
  int delay = 0;        ///< steps since the last build before a rebuild may happen
  int every = 1;        ///< check every this many steps
  bool check = true;    ///< rebuild only when something moved more than half the skin
  /// `neigh_modify contact_distance_factor` [-]. Above 1, a pair that separates loses its
  /// history at once (LIGGGHTS calls surfacesClose within this reach); at 1, a separated
  /// pair keeps its history until the next neighbour rebuild.
  double contact_distance_factor = 1.0;
  double pair_reach_factor = 1.0;  ///< the pair style's own reach (cohesion) [-]
  /// Pairs and meshes interact up to this factor·(ri+rj) [-].
  double reach_factor() const {
    return contact_distance_factor > pair_reach_factor ? contact_distance_factor
                                                       : pair_reach_factor;
  }
  /// Whether a separated pair keeps its history until the next rebuild (LIGGGHTS 3.8's rule
  /// with contact_distance_factor 1).
  bool history_until_rebuild() const { return contact_distance_factor <= 1.0; }
  int sort_every = 1000;  ///< spatial sort period in steps (0: never) — `atom_modify sort`
  bool settings_given = false;
};

class CellGrid {
 public:
  /// Bins all particles into cells at least `min_cell` [m] wide spanning the box.
  void bin(const Particles& p, const Box& box, double min_cell);
  /// Bins only the particles `subset` (local indices, ascending) of `p`.
  void bin_subset(const Particles& p, const std::vector<std::uint32_t>& subset, const Box& box,
                  double min_cell);
  int cell_of(const Vec3& x) const;
  /// Calls f(neighbour cell) for the cells around (and including) `cell`, each once even
  /// for small periodic grids. Computed on the fly: a stored stencil would cost ~130 bytes
  /// per cell.
  template <class F>
  void for_each_neighbor_cell(int cell, F&& f) const {
    const int ix = cell % n_[0], iy = (cell / n_[0]) % n_[1], iz = cell / (n_[0] * n_[1]);
    int ox[3], oy[3], oz[3];
    const int nx = offsets(0, ix, ox), ny = offsets(1, iy, oy), nz = offsets(2, iz, oz);
    for (int c = 0; c < nz; ++c)
      for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a) f(index(ox[a], oy[b], oz[c]));
  }
  /// Calls f(first cell, last cell) for runs of consecutive cells along x that together are
  /// the cells around (and including) `cell`, each once: the same cells as
  /// for_each_neighbor_cell in 9 runs instead of 27 cells (up to 18 where a periodic x
  /// dimension wraps).
  template <class F>
  void for_each_neighbor_run(int cell, F&& f) const {
    const int ix = cell % n_[0], iy = (cell / n_[0]) % n_[1], iz = cell / (n_[0] * n_[1]);
    int ox[3], oy[3], oz[3];
    const int nx = offsets(0, ix, ox), ny = offsets(1, iy, oy), nz = offsets(2, iz, oz);
    // Split the x offsets into runs of consecutive cells (a periodic wrap starts a new one).
    int run_lo[3], run_hi[3], runs = 0;
    for (int a = 0; a < nx; ++a) {
      if (runs > 0 && ox[a] == run_hi[runs - 1] + 1) {
        run_hi[runs - 1] = ox[a];
      } else {
        run_lo[runs] = run_hi[runs] = ox[a];
        ++runs;
      }
    }
    for (int c = 0; c < nz; ++c)
      for (int b = 0; b < ny; ++b)
        for (int r = 0; r < runs; ++r)
          f(index(run_lo[r], oy[b], oz[c]), index(run_hi[r], oy[b], oz[c]));
  }
  /// The cell of the k-th binned particle (k the local index after bin(), the position in
  /// the subset after bin_subset()), as computed by the last binning.
  std::uint32_t binned_cell(std::size_t k) const { return cell_[k]; }
  /// Particles of a cell, ascending local index.
  std::pair<const std::uint32_t*, const std::uint32_t*> members(int cell) const {
    return {sorted_.data() + start_[static_cast<std::size_t>(cell)],
            sorted_.data() + start_[static_cast<std::size_t>(cell) + 1]};
  }
  /// Particles of the consecutive cells first..last (one row along x), cell by cell.
  std::pair<const std::uint32_t*, const std::uint32_t*> members(int first, int last) const {
    return {sorted_.data() + start_[static_cast<std::size_t>(first)],
            sorted_.data() + start_[static_cast<std::size_t>(last) + 1]};
  }
  /// Calls f(first cell, last cell) for runs of consecutive cells along x that together hold
  /// every cell with a point within `reach` [m] of `centre` [m] (each cell once; periodic
  /// images wrap). Rows of the grid that miss the ball are skipped, so a particle much larger
  /// than the cells visits about its ball's volume in cells, in few runs.
  template <class F>
  void for_each_cell_run_near(const Vec3& centre, double reach, F&& f) const;
  /// All particles ordered by cell (the spatial order used by the locality sort).
  const std::vector<std::uint32_t>& spatial_order() const { return sorted_; }
  /// Cell index range covering an axis-aligned box, clamped to the grid.
  void cell_range(const Vec3& lo, const Vec3& hi, int range_lo[3], int range_hi[3]) const;
  int index(int ix, int iy, int iz) const { return (iz * n_[1] + iy) * n_[0] + ix; }
  const int* dims() const { return n_; }
  double cell_width(int d) const { return width_[d]; }
  std::size_t memory_bytes() const;

 private:
  Vec3 lo_;
  double width_[3] = {1, 1, 1};
  double inv_width_[3] = {1, 1, 1};
  int n_[3] = {1, 1, 1};
  // Cell coordinates next to i along dimension d (wrapped when periodic, each once).
  int offsets(int d, int i, int out[3]) const {
    int count = 0;
    for (int o = -1; o <= 1; ++o) {
      int j = i + o;
      if (j < 0 || j >= n_[d]) {
        if (!periodic_[d]) continue;
        j = (j + n_[d]) % n_[d];
      }
      bool seen = false;
      for (int k = 0; k < count; ++k) seen = seen || out[k] == j;
      if (!seen) out[count++] = j;
    }
    return count;
  }
  // Cell-coordinate window [first, first+count) of [c − reach, c + reach] along d (count ≤ n),
  // and whether it covers the whole (periodic) dimension.
  void window(int d, double c, double reach, int& first, int& count, bool& whole) const;
  void finish_bin(const Particles& p, const std::uint32_t* subset, std::size_t count);
  std::vector<std::uint32_t> start_, sorted_, cell_;
  bool periodic_[3] = {false, false, false};
};

inline void CellGrid::window(int d, double c, double reach, int& first, int& count,
                             bool& whole) const {
  const double a = std::floor((c - reach - lo_[d]) * inv_width_[d]);
  const double b = std::floor((c + reach - lo_[d]) * inv_width_[d]);
  whole = false;
  if (periodic_[d]) {
    // Also NaN or a centre far outside the box (a corrupt input, no int for its cell): scan
    // the whole dimension.
    if (!(b - a + 1.0 < n_[d]) || !(std::fabs(a) < 1e9)) {
      first = 0;
      count = n_[d];
      whole = true;
      return;
    }
    first = static_cast<int>(a);
    count = static_cast<int>(b - a) + 1;
    return;
  }
  // Written so that NaN maps to cell 0: a corrupt input must not reach an undefined cast.
  const int lo = !(a > 0.0) ? 0 : (a >= n_[d] ? n_[d] - 1 : static_cast<int>(a));
  const int hi = !(b > 0.0) ? 0 : (b >= n_[d] ? n_[d] - 1 : static_cast<int>(b));
  first = lo;
  count = hi - lo + 1;
}

template <class F>
void CellGrid::for_each_cell_run_near(const Vec3& centre, double reach_in, F&& f) const {
  // Widened so that rounding in the cell assignment never drops a particle at the reach.
  const double reach = reach_in * (1.0 + 1e-9);
  int first[3], count[3];
  bool whole[3];
  for (int d = 0; d < 3; ++d) window(d, centre[d], reach, first[d], count[d], whole[d]);
  auto wrap = [this](int d, int u) { return ((u % n_[d]) + n_[d]) % n_[d]; };
  // Distance [m] from the centre to the slab of unwrapped cell u along d (0 inside it). Cells
  // outside a non-periodic grid hold the particles beyond it, so the edge slabs are open.
  auto gap = [&](int d, int u) {
    if (whole[d]) return 0.0;
    const double lo = lo_[d] + u * width_[d], hi = lo + width_[d];
    const bool open_lo = !periodic_[d] && u == 0, open_hi = !periodic_[d] && u == n_[d] - 1;
    if (centre[d] < lo && !open_lo) return lo - centre[d];
    if (centre[d] > hi && !open_hi) return centre[d] - hi;
    return 0.0;
  };
  const double r2 = reach * reach;
  for (int cz = 0; cz < count[2]; ++cz) {
    const int uz = first[2] + cz;
    const double gz = gap(2, uz);
    if (gz * gz > r2) continue;
    for (int cy = 0; cy < count[1]; ++cy) {
      const int uy = first[1] + cy;
      const double gy = gap(1, uy);
      const double left = r2 - gz * gz - gy * gy;
      if (left < 0.0) continue;
      // The x run of this row: the ball's chord, widened to whole cells.
      int fx = first[0], nx = count[0];
      if (!whole[0]) {
        bool all;
        window(0, centre[0], std::sqrt(left), fx, nx, all);
      }
      const int iy = wrap(1, uy), iz = wrap(2, uz);
      // Periodic windows may start below 0: split the run where it wraps.
      const int start = wrap(0, fx);
      const int tail = std::min(nx, n_[0] - start);
      f(index(start, iy, iz), index(start + tail - 1, iy, iz));
      if (tail < nx) f(index(0, iy, iz), index(nx - tail - 1, iy, iz));
    }
  }
}

class NeighborSearch {
 public:
  NeighborSettings settings;
  /// Cells sized on the small particles (radius ≤ split_radius), holding every particle.
  CellGrid grid;
  /// Only when some particles are much larger than the smallest (see split_radius): cells
  /// sized on the largest, holding only the large particles, for the large–large pairs.
  CellGrid coarse;
  /// Particles with radius ≤ split_radius [m] are "small": they find their partners among
  /// the small ones in the 27 cells around them. The others ("large", listed in `large`,
  /// ascending) search a ball as wide as their own reach for the small ones and the coarse
  /// grid for the large ones, so a few particles 100× larger than the rest do not crowd every
  /// cell with small ones. Equal to the largest radius when all are within
  /// `size_ratio_split` of the smallest (one grid, as before).
  double split_radius = 0;
  std::vector<std::uint32_t> large;
  /// Distance tests in the last build (to show the search stays O(N)).
  std::int64_t last_build_tests = 0;
  /// Radius ratio to the smallest particle above which particles count as large [-].
  static constexpr double size_ratio_split = 2.0;
  /// Only split when the largest particle is more than this times the smallest [-].
  static constexpr double size_ratio_two_level = 4.0;
  /// Positions at the last build [m], for the half-skin displacement check.
  std::vector<Vec3> x_at_build;
  /// Ids at the last build, so history can follow particles through a reorder.
  std::vector<ParticleId> ids_at_build;
  /// Box corners at the last build [m], for the half-skin check in a changing box.
  Vec3 box_lo_at_build, box_hi_at_build;
  std::int64_t last_build_step = -1;
  std::int64_t builds = 0;

  /// Largest particle interaction reach: 2·rmax·cdf + skin [m].
  double cutoff(double max_radius) const {
    return 2.0 * max_radius * settings.reach_factor() + settings.skin;
  }
  /// Classifies the particles (split_radius, large) and bins them into `grid` (cells
  /// cutoff(split_radius) wide); the spatial sort uses that order.
  void bin(const Particles& p, const Box& box, double max_radius);
  /// Rebuilds the grid and the half pair list `pairs` (entries j > i within
  /// (ri+rj)·cdf + skin), partners ascending. History is sized and zeroed; transfer it after.
  void build(const Particles& p, const Box& box, double max_radius, ContactTable& pairs,
             bool want_pairs);
  /// Whether any particle moved more than half the skin since the last build. A box that
  /// changed since (fix deform) shortens the allowed move by the distance its lo and hi
  /// corners moved, as LAMMPS does: periodic images come closer without moving.
  bool moved_beyond_half_skin(const Particles& p, const Box& box) const;
  /// Remembers positions, ids and the box of this build.
  void record_build(const Particles& p, const Box& box, std::int64_t step);
};

/// Minimum-image displacement for periodic dimensions (`len` are the box lengths [m]).
inline void minimum_image(Vec3& d, const Box& box) {
  for (int k = 0; k < 3; ++k) {
    if (!box.periodic(k)) continue;
    const double len = box.length(k);
    if (d[k] > 0.5 * len)
      d[k] -= len;
    else if (d[k] < -0.5 * len)
      d[k] += len;
  }
}

}  // namespace servodem::core
