#pragma once
// `fix ID group insert/pack seed S distributiontemplate D [vel constant vx vy vz]
// [omega constant wx wy wz] [insert_every once|N] [start step] [overlapcheck yes|no]
// [all_in yes|no] [maxattempt n] [verbose yes|no] [ntry_mc n] region R
// volumefraction_region φ | particles_in_region N | mass_in_region m`:
// fills a region with the particles of a distribution, larger ones first, at random
// non-overlapping positions, up to a target that counts the particles already there.
// `ntry_mc` (LIGGGHTS' Monte Carlo volume estimate) is accepted; region volumes are exact here.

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
  std::string shortfall_advice(double mass_added, double mass_wanted) const override;

  RegionSampler sampler_;
  /// How much of the target the region held at the last due() [-], in [0, 1].
  double filled_fraction_ = 0;
};

std::unique_ptr<core::Fix> make_insert_pack(FixArgs& a);

}  // namespace servodem::fix
