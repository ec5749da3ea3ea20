#pragma once
// What the insertion fixes (insert/pack, insert/stream) share: the common keywords, the
// schedule, the placement loop (attempt, overlap check, add, progress), the restart state, and
// their tools (the overlap grid, the particle factory, a region sampler, a feed rate).
//
// A style derives from Insertion and supplies only where to sample (an InsertionVolume) and
// when and how many to insert (period_, due). insert/pack: a region (RegionSampler) filled up
// to a target; insert/stream: a face's prism fed at a rate (FeedRate). A steady feed into a
// region (LIGGGHTS' insert/rate/region) would combine RegionSampler with FeedRate.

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

/// The keywords every insertion style takes.
struct InsertionParams {
  std::int64_t seed = 0;
  std::string distribution_id;
  SourceSpan distribution_span;
  std::int64_t every = 0;   ///< insertion period [steps]; 0 = the style's default
  std::int64_t start = -1;  ///< first insertion step; -1 = the next step
  bool overlapcheck = true;
  bool all_in = false;      ///< keep whole particles inside the sampled volume
  int maxattempt = 50;      ///< random positions tried per particle
  Vec3 velocity;            ///< [m/s]
  Vec3 omega;               ///< [rad/s]
  SourceSpan command_span;  ///< the fix command, for errors found at insertion time
  bool verbose = true;      ///< print the per-insertion report line (LIGGGHTS' default)
};

/// Reads the shared keywords of one insertion style and checks the required ones.
class InsertionKeywords {
 public:
  /// `style` names the style in errors ("insert/pack"); `every_once` accepts
  /// `insert_every once` (stored as every = 0).
  InsertionKeywords(FixArgs& a, std::string style, bool every_once)
      : a_(a), style_(std::move(style)), every_once_(every_once) {}
  /// Reads the value of `kw` into p if it is a shared keyword; false if it is not one. As in
  /// LIGGGHTS, `seed` comes first and the shared keywords before the style's own.
  bool parse(const std::string& kw, InsertionParams& p);
  /// Fails at the command with "STYLE: missing 'what'" unless `have`.
  void require(bool have, const char* what) const;
  /// Fails unless seed and distributiontemplate were given, and unless the seed differs from
  /// the distribution's and its templates' (LIGGGHTS' rule).
  void require_shared() const;

 private:
  FixArgs& a_;
  std::string style_;
  bool every_once_;
  bool have_seed_ = false, have_dist_ = false;
  script::Word seed_word_;
  std::int64_t seed_ = 0;
  std::string dist_id_, first_style_kw_;
  bool first_ = true;
};

/// The most particles one insertion fix may insert in total or at once: LIGGGHTS holds the
/// counts in an int.
inline constexpr std::int64_t kMaxInsertionCount = 2147483647;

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

/// A steady feed: `nparticles N | mass M` in total at `particlerate R | massrate R`, the
/// fraction of a particle owed carried from one insertion to the next.
struct FeedRate {
  bool by_mass = false;  ///< total and rate given as mass (mass, massrate)
  double total = -1;     ///< particles [-] or mass [kg]; < 0: not given
  double rate = -1;      ///< particles/s or kg/s; < 0: not given
  double carry = 0;      ///< particles [-] or mass [kg] owed from earlier insertions

  /// Reads the value of `kw` if it is a feed keyword; false if it is not one.
  bool parse(script::ArgReader& args, const std::string& kw);
  /// Fails unless a total and a rate were given.
  void require(const InsertionKeywords& keywords) const;
  /// Particles due for an insertion `every` steps of `dt` [s] after the last; marks
  /// `progress` finished when the total is reached. mean_mass [kg].
  std::int64_t due(double dt, std::int64_t every, double mean_mass, InsertionProgress& progress);
  /// The total as a particle count (LIGGGHTS' ninsert): `mass` gives floor(mass / mean_mass).
  std::int64_t total_count(double mean_mass) const;
  /// LIGGGHTS' run-start report of a feed inserting every `every` steps of `dt` [s];
  /// mean_mass [kg].
  std::string start_report(const std::string& fix_id, std::int64_t every, double dt,
                           double mean_mass) const;
  /// Fails at `span` when a mass total is more particles than kMaxInsertionCount.
  void check_total(double mean_mass, const std::string& me, const SourceSpan& span) const;
  void write(core::StateWriter& out) const;
  /// Reads the carry; `fix_id` names the fix in the error for an impossible one.
  void read(core::StateReader& in, const std::string& fix_id);
};

/// Where an insertion draws positions: a volume, sampled per particle template.
class InsertionVolume {
 public:
  virtual ~InsertionVolume() = default;
  /// A box holding every position sample() returns [m] (the overlap grid's extent).
  virtual void bounds(Vec3& lo, Vec3& hi) const = 0;
  /// Prepares sample() for spheres of radius r [m], with `all_in` wholly inside; false if
  /// none fits.
  virtual bool prepare(double r, bool all_in) = 0;
  /// Draws one position into x [m] (wrapped into the box); false if it is rejected before
  /// the overlap check (a failed attempt). Draws that miss the volume itself are redrawn and
  /// are not attempts.
  virtual bool sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) = 0;
  /// The region's id when the volume is a region that must lie inside the box where a side is
  /// fixed (LIGGGHTS' rule for insert/pack and insert/rate/region), else "".
  virtual std::string boxed_region_id() const { return {}; }
};

/// The keywords of a region-sampling style: `region ID` (checked now) and `ntry_mc N`
/// (LIGGGHTS' Monte Carlo count for region volumes; servodem's volumes are exact, but the
/// points LIGGGHTS draws for it decide where insert/pack's particles go: stored in `ntry_mc`
/// when given). Reads the value after `kw` and returns true for those two, false otherwise.
bool parse_region_keyword(FixArgs& a, const std::string& kw, std::string& region_id,
                          SourceSpan& region_span, std::int64_t* ntry_mc = nullptr);

/// Positions uniform in a bounded region (centre inside, or with `all_in` the whole sphere).
class RegionSampler final : public InsertionVolume {
 public:
  /// Looks up the region at run start; `me` ("fix ID STYLE") names the caller in errors.
  void init(const core::Simulation& sim, const std::string& region_id, const SourceSpan& span,
            const std::string& me);
  const core::Region& region() const { return *region_; }
  /// The region's bounding box [m].
  void bounds(Vec3& lo, Vec3& hi) const override { region_->bounding_box(lo, hi); }
  bool prepare(double r, bool all_in) override;
  bool sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) override;
  std::string boxed_region_id() const override { return region_->id; }

 private:
  const core::Region* region_ = nullptr;
  Vec3 slo_, shi_;  // the bounding box centres are drawn in [m]
};

/// LIGGGHTS 3.8's draws for a region insertion (insert/pack, insert/rate/region): the region's
/// own generator, seeded S + 12, which first draws `ntry_mc` points of the bounding box for a
/// Monte Carlo estimate of the region's volume inside the box (at the fix's first run, and
/// again after each insertion's count while the box may change), then the positions.
class RegionDraws {
 public:
  RegionDraws(std::int64_t seed, std::int64_t ntry_mc) : rng_(seed + 12), ntry_mc_(ntry_mc) {}
  /// At each run start: the first estimate, and whether the box may change (shrink-wrapped
  /// sides, fix deform).
  void init(const core::Simulation& sim, const core::Region& region);
  /// After an insertion's count: a new estimate while the box may change.
  void after_count(const core::Simulation& sim, const core::Region& region);
  RandomPark& rng() { return rng_; }
  double volume() const { return volume_; }  ///< the estimate [m^3]
  void write(core::StateWriter& out) const;
  /// `present`: the file holds the state (else the next run estimates again afresh).
  void read(core::StateReader& in, bool present, const std::string& fix_id);

 private:
  void estimate(const core::Simulation& sim, const core::Region& region);
  RandomPark rng_;
  std::int64_t ntry_mc_;
  bool estimated_ = false;
  bool box_may_change_ = false;
  double volume_ = 0;
};

/// The base of the insertion fixes: schedule, placement loop, progress and restart state.
class Insertion : public core::Fix {
 public:
  unsigned stages() const override { return core::stage_pre_exchange; }
  void init(core::Simulation& sim) override;
  bool pre_exchange(core::Simulation& sim) override;

  /// [0] particles inserted so far, [1] their mass [kg].
  int vector_size() const override { return 2; }
  double vector(core::Simulation&, int i) override {
    return i == 0 ? static_cast<double>(progress_.inserted) : progress_.mass_inserted;
  }

  bool inserts_unchecked() const override { return !shared_.overlapcheck; }
  bool has_restart_state() const override { return true; }
  /// 2 adds the last step seen (so a later reset_timestep shifts the schedule) and the style's
  /// version-2 state; 3 insert/pack's region generator. Versions 1 and 2 are still read.
  int restart_version() const override { return 3; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  /// Inserts now (the pre_exchange body); returns the number of particles added.
  std::int64_t insert(core::Simulation& sim);
  /// Refuses a region beyond the box when a side is fixed (see InsertionVolume).
  void check_region_in_box(const core::Simulation& sim, const InsertionVolume& where) const;
  std::int64_t inserted() const { return progress_.inserted; }
  std::int64_t next_step() const { return progress_.next_step; }

 protected:
  Insertion(std::string fix_id, std::string style, std::uint32_t group_bit,
            const InsertionParams& shared, std::int64_t step_now);

  /// "fix ID STYLE", for messages.
  std::string me() const;

  // ---- what a style supplies ----
  /// Resolves the style's references at run start (after the distribution) and sets
  /// period_.
  virtual void init_style(core::Simulation& sim) = 0;
  /// Particles wanted by the insertion now; may set progress_.finished.
  virtual std::int64_t due(core::Simulation& sim) = 0;
  /// Where the particles go.
  virtual InsertionVolume& volume() = 0;
  /// The attempts one insertion of `wanted` particles may spend: maxattempt per particle
  /// wanted, as LIGGGHTS' insert/stream and insert/rate/region give.
  virtual std::int64_t attempt_budget(std::int64_t wanted) const;
  /// The generator positions are drawn from: the fix's own by default.
  virtual RandomPark& position_rng() { return rng_; }
  /// The end of the "less insertions than requested" warning, after "... particles inserted";
  /// mass_added and mass_wanted [kg].
  virtual std::string shortfall_advice(double mass_added, double mass_wanted) const = 0;
  /// The line printed at the first run set-up (LIGGGHTS' print_stats_start); insert/pack's
  /// by default.
  virtual std::string start_report(const core::Simulation&) const {
    return "INFO: Particle insertion " + id + ": inserting every " + std::to_string(period_) +
           " steps";
  }
  /// Called for each particle placed, with its local index (e.g. to mark it in insertion).
  virtual void on_placed(core::Simulation&, std::size_t) {}
  /// Shifts the style's own step-numbered state by `delta` [steps] after reset_timestep.
  virtual void shift_steps(core::Simulation&, std::int64_t /*delta*/) {}
  /// The style's own restart state, after the shared one; `version` as written.
  virtual void write_style_state(core::StateWriter&) const {}
  virtual void read_style_state(core::StateReader&, int /*version*/) {}

  InsertionParams shared_;
  ParticleDistributionDiscrete* dist_ = nullptr;
  RandomPark rng_;
  InsertionProgress progress_;
  std::int64_t period_ = 0;  ///< steps between insertions (set by init_style); 0: once
  /// The step the schedule last saw (creation or the last step run); a run starting at
  /// another step follows a reset_timestep, which shifts the schedule as in LIGGGHTS. -1:
  /// unknown (a version-1 restart).
  std::int64_t last_step_ = -1;
  bool start_reported_ = false;
};

/// An insertion style built from its params struct P: P derives from InsertionParams and names
/// the style (P::style_name). Styles inherit this constructor.
template <class P>
class InsertionStyle : public Insertion {
 public:
  InsertionStyle(std::string fix_id, std::uint32_t group_bit, P p, std::int64_t step_now)
      : Insertion(std::move(fix_id), P::style_name, group_bit, p, step_now),
        params_(std::move(p)) {}

 protected:
  P params_;
};

}  // namespace servodem::fix
