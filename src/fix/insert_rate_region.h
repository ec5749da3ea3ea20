#pragma once
// `fix ID group insert/rate/region seed S distributiontemplate D nparticles N | mass M
// particlerate R | massrate R insert_every N [vel constant vx vy vz] [omega constant wx wy wz]
// [overlapcheck yes|no] [all_in yes|no] [maxattempt n] [start step] [verbose yes|no]
// region R [ntry_mc n]`: a steady feed into a region. Every N steps it places rate·N·dt
// particles (the fraction rounded at random, as LIGGGHTS 3.8 does) at random non-overlapping
// positions in the region (LIGGGHTS' own sequence), larger ones first, until the total is
// reached: insert/pack's placement at insert/stream's rate.
// As in LIGGGHTS 3.8, insert_every is required and may not be `once`, and the shared keywords
// come before `region` and `ntry_mc`.

#include <string>

#include "fix/fix_args.h"
#include "fix/insertion.h"

namespace servodem::fix {

/// The shared keywords, the feed and the region.
struct InsertRateRegionParams : InsertionParams {
  static constexpr const char* style_name = "insert/rate/region";
  std::string region_id;
  SourceSpan region_span;
  FeedRate feed;                  ///< total and rate
  std::int64_t ntry_mc = 100000;  ///< LIGGGHTS' Monte Carlo points per volume estimate
};

InsertRateRegionParams parse_insert_rate_region(FixArgs& a);

/// Inserts into the region, every period, what the feed rate owes.
class InsertRateRegion : public InsertionStyle<InsertRateRegionParams> {
 public:
  using InsertionStyle::InsertionStyle;

 private:
  void init_style(core::Simulation& sim) override;
  std::int64_t due(core::Simulation& sim) override;
  InsertionVolume& volume() override { return sampler_; }
  RandomPark& position_rng() override { return draws_.rng(); }
  std::string start_report(const core::Simulation& sim) const override {
    return feed_.start_report(id, period_, sim.dt, dist_->mean_mass());
  }
  std::string shortfall_advice(double mass_added, double mass_wanted) const override;
  // The feed's carry (kept for older files), then LIGGGHTS' region draws.
  void write_style_state(core::StateWriter& out) const override;
  void read_style_state(core::StateReader& in, int version) override;

  FeedRate feed_ = params_.feed;  // the feed with its carry
  RegionSampler sampler_;
  RegionDraws draws_{params_.seed, params_.ntry_mc};
};

std::unique_ptr<core::Fix> make_insert_rate_region(FixArgs& a);

}  // namespace servodem::fix
