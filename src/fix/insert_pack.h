#pragma once
// `fix ID group insert/pack seed S distributiontemplate D [vel constant vx vy vz]
// [omega constant wx wy wz] [insert_every once|N] [start step] [overlapcheck yes|no]
// [all_in yes|no] [maxattempt n] [verbose yes|no] [ntry_mc n] region R
// volumefraction_region φ | particles_in_region N | mass_in_region m`:
// fills a region with the particles of a distribution, larger ones first, at random
// non-overlapping positions, up to a target that counts the particles already there.
// Positions come from LIGGGHTS 3.8's own sequence (the region's generator, seeded S + 12 and
// advanced by the points of its Monte Carlo volume estimate, `ntry_mc`, 100000 by default), so
// the same script places the same particles in both programs; region volumes are exact here.

#include <cstdint>
#include <string>

#include "fix/fix_args.h"
#include "fix/insertion.h"

namespace servodem::fix {

enum class PackTarget { count, volume_fraction, mass };

/// The shared keywords (`every` 0 = once), then the region and the target.
struct InsertPackParams : InsertionParams {
  static constexpr const char* style_name = "insert/pack";
  std::string region_id;
  SourceSpan region_span;
  std::int64_t ntry_mc = 100000;  ///< LIGGGHTS' Monte Carlo points per volume estimate
  PackTarget target = PackTarget::count;
  double target_value = 0;  ///< particles [-], volume fraction [-] or mass [kg]
  bool has_target = false;
};

InsertPackParams parse_insert_pack(FixArgs& a);

/// Samples the region's bounding box; inserts once or every `insert_every` steps what the
/// target still lacks.
class InsertPack : public InsertionStyle<InsertPackParams> {
 public:
  using InsertionStyle::InsertionStyle;

 private:
  void init_style(core::Simulation& sim) override;
  std::int64_t due(core::Simulation& sim) override;
  InsertionVolume& volume() override { return sampler_; }
  std::int64_t attempt_budget(std::int64_t wanted) const override;
  RandomPark& position_rng() override { return draws_.rng(); }
  void write_style_state(core::StateWriter& out) const override;
  void read_style_state(core::StateReader& in, int version) override;
  std::string shortfall_advice(double mass_added, double mass_wanted) const override;

  RegionSampler sampler_;
  /// How much of the target the region held at the last due() [-], in [0, 1].
  double filled_fraction_ = 0;
  /// LIGGGHTS' positions and volume estimate; the fix's own generator draws the rounding of
  /// the count.
  RegionDraws draws_{params_.seed, params_.ntry_mc};
};

std::unique_ptr<core::Fix> make_insert_pack(FixArgs& a);

}  // namespace servodem::fix
