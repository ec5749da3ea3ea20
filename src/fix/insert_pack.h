#pragma once
// `fix ID group insert/pack seed S distributiontemplate D [vel constant vx vy vz]
// [omega constant wx wy wz] [insert_every once|N] [start step] [overlapcheck yes|no]
// [all_in yes|no] [maxattempt n] [verbose yes|no] [ntry_mc n] region R
// volumefraction_region φ | particles_in_region N | mass_in_region m`:
// fills a region with the particles of a distribution, larger ones first, at random
// non-overlapping positions, up to a target that counts the particles already there.
// `ntry_mc` (LIGGGHTS' Monte Carlo volume estimate) is accepted; region volumes are exact here.
//
// Also home of what the insertion fixes share: the overlap grid and the particle factory.

#include <cstdint>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "fix/particledistribution_discrete.h"
#include "fix/random_park.h"

namespace servodem::fix {

/// Spheres already placed (existing and new), binned in cells at least as wide as the
/// largest sum of two radii, so a candidate is tested against 27 cells at most. Cells are a
/// head/next linked list: adding a sphere is O(1) and allocates nothing per candidate.
class OverlapGrid {
 public:
  /// Grid over [lo, hi] [m] with cells at least `min_cell` [m] wide; dimensions periodic in
  /// `box` span the box and wrap. `expected` bounds the cell count (about 8 per sphere).
  void reset(const core::Box& box, Vec3 lo, Vec3 hi, double min_cell, std::size_t expected);
  void add(const Vec3& x, double r);
  /// Whether a sphere at x with radius r [m] would overlap one already added.
  bool overlaps(const Vec3& x, double r) const;
  std::size_t size() const { return r_.size(); }

 private:
  int cell_coord(int d, double x) const;
  Vec3 lo_, len_;
  double inv_[3] = {1, 1, 1};
  int n_[3] = {1, 1, 1};
  bool wrap_[3] = {false, false, false};
  std::vector<std::int32_t> head_, next_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
};

/// Appends an inserted particle: the next id, the template's type, radius and density, the
/// fix group plus `all`, and the given velocities. Returns its local index.
std::size_t add_inserted_particle(core::Simulation& sim, const DistributionEntry& e, const Vec3& x,
                                  std::uint32_t groupbit, const Vec3& v, const Vec3& omega);

/// Wraps a position into the box along its periodic dimensions [m].
Vec3 wrap_into_box(const core::Box& box, Vec3 x);

enum class PackTarget { count, volume_fraction, mass };

struct InsertPackParams {
  std::int64_t seed = 0;
  std::string distribution_id;
  SourceSpan distribution_span;
  std::string region_id;
  SourceSpan region_span;
  PackTarget target = PackTarget::count;
  double target_value = 0;  ///< particles [-], volume fraction [-] or mass [kg]
  bool has_target = false;
  std::int64_t every = 0;   ///< insertion period in steps; 0 = once
  std::int64_t start = -1;  ///< first insertion step; -1 = the next step
  bool overlapcheck = true;
  bool all_in = false;
  int maxattempt = 50;  ///< random positions tried per particle
  Vec3 velocity;        ///< [m/s]
  Vec3 omega;           ///< [rad/s]
  bool verbose = false;
};

InsertPackParams parse_insert_pack(FixArgs& a);

/// What every insertion fix carries from one insertion to the next, and into restart files.
struct InsertionProgress {
  std::int64_t next_step = 0;              ///< step of the next insertion
  bool finished = false;                   ///< `insert_every once` done, or the target reached
  std::int64_t inserted = 0;               ///< particles inserted so far
  double mass_inserted = 0;                ///< their mass [kg]
  std::vector<std::int64_t> per_template;  ///< running counts, for the distribution split
  void write(core::StateWriter& out) const;
  void read(core::StateReader& in);
};

class InsertPack : public core::Fix {
 public:
  InsertPack(std::string fix_id, std::uint32_t group_bit, InsertPackParams p,
             std::int64_t step_now);
  unsigned stages() const override { return core::stage_pre_exchange; }
  void init(core::Simulation& sim) override;
  bool pre_exchange(core::Simulation& sim) override;

  /// [0] particles inserted so far, [1] their mass [kg].
  int vector_size() const override { return 2; }
  double vector(core::Simulation&, int i) override {
    return i == 0 ? static_cast<double>(progress_.inserted) : progress_.mass_inserted;
  }

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  /// Inserts now (the pre_exchange body); returns the number of particles added.
  std::int64_t insert(core::Simulation& sim);
  std::int64_t inserted() const { return progress_.inserted; }
  std::int64_t next_step() const { return progress_.next_step; }

 private:
  InsertPackParams params_;
  ParticleDistributionDiscrete* dist_ = nullptr;
  core::Region* region_ = nullptr;
  RandomPark rng_;
  InsertionProgress progress_;
};

std::unique_ptr<core::Fix> make_insert_pack(FixArgs& a);

}  // namespace servodem::fix
