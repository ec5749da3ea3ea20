#pragma once
// Neighbour search: a cell grid over the box, the half pair list built from it, and the
// displacement check that decides when to rebuild (`neighbor SKIN bin`, `neigh_modify`).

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
  double contact_distance_factor = 1.0;  ///< pairs interact up to factor·(ri+rj) [-]
  int sort_every = 1000;  ///< spatial sort period in steps (0: never) — `atom_modify sort`
  bool settings_given = false;
};

class CellGrid {
 public:
  /// Bins all particles into cells at least `min_cell` [m] wide spanning the box.
  void bin(const Particles& p, const Box& box, double min_cell);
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
  /// Particles of a cell, ascending local index.
  std::pair<const std::uint32_t*, const std::uint32_t*> members(int cell) const {
    return {sorted_.data() + start_[static_cast<std::size_t>(cell)],
            sorted_.data() + start_[static_cast<std::size_t>(cell) + 1]};
  }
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
  std::vector<std::uint32_t> start_, sorted_, cell_;
  bool periodic_[3] = {false, false, false};
};

class NeighborSearch {
 public:
  NeighborSettings settings;
  CellGrid grid;
  /// Positions at the last build [m], for the half-skin displacement check.
  std::vector<Vec3> x_at_build;
  /// Ids at the last build, so history can follow particles through a reorder.
  std::vector<ParticleId> ids_at_build;
  std::int64_t last_build_step = -1;
  std::int64_t builds = 0;

  /// Largest particle interaction reach: 2·rmax·cdf + skin [m] (the cell size).
  double cutoff(double max_radius) const {
    return 2.0 * max_radius * settings.contact_distance_factor + settings.skin;
  }
  /// Rebuilds the grid and the half pair list `pairs` (entries j > i within
  /// (ri+rj)·cdf + skin), partners ascending. History is sized and zeroed; transfer it after.
  void build(const Particles& p, const Box& box, double max_radius, ContactTable& pairs,
             bool want_pairs);
  /// Whether any particle moved more than half the skin since the last build.
  bool moved_beyond_half_skin(const Particles& p) const;
  /// Remembers positions and ids of this build.
  void record_build(const Particles& p, std::int64_t step);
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
