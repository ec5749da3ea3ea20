#include "fix/insert_pack.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include <cmath>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

InsertPackParams parse_insert_pack(FixArgs& a) {
  InsertPackParams p;
  script::ArgReader& args = a.args;
  InsertionKeywords shared(a, "insert/pack", true);
  bool have_region = false;
  const std::vector<std::string> keywords = {"seed",
                                             "distributiontemplate",
                                             "vel",
                                             "omega",
                                             "insert_every",
                                             "start",
                                             "overlapcheck",
                                             "all_in",
                                             "maxattempt",
                                             "verbose",
                                             "ntry_mc",
                                             "region",
                                             "volumefraction_region",
                                             "particles_in_region",
                                             "mass_in_region"};
  while (!args.done()) {
    const std::string kw = args.choice("an insert/pack keyword", keywords);
    if (shared.parse(kw, p)) continue;
    if (parse_region_keyword(a, kw, p.region_id, p.region_span, &p.ntry_mc)) {
      have_region = have_region || kw == "region";
    } else {
      if (p.has_target)
        args.fail(args.previous(),
                  "insert/pack takes exactly one of volumefraction_region, particles_in_region, "
                  "mass_in_region");
      p.has_target = true;
      if (kw == "particles_in_region") {
        p.target = PackTarget::count;
        p.target_value = static_cast<double>(args.integer("a number of particles"));
        if (p.target_value > static_cast<double>(kMaxInsertionCount))
          args.fail(args.previous(),
                    fmt::format("particles_in_region must be at most {} (LIGGGHTS counts "
                                "particles in an int), got {:.0f}",
                                kMaxInsertionCount, p.target_value));
      } else {
        p.target = kw == "mass_in_region" ? PackTarget::mass : PackTarget::volume_fraction;
        p.target_value = args.number(kw == "mass_in_region" ? "a mass" : "a volume fraction");
      }
      if (p.target_value < 0) args.fail(args.previous(), fmt::format("{} must be >= 0", kw));
      if (p.target == PackTarget::volume_fraction && p.target_value > 1)
        args.fail(args.previous(),
                  fmt::format("volumefraction_region must be <= 1, got {}", p.target_value));
    }
  }
  shared.require_shared();
  shared.require(have_region, "region");
  if (!p.has_target)
    args.fail(args.command(),
              "insert/pack: missing the target: one of volumefraction_region, particles_in_region, "
              "mass_in_region");
  return p;
}

void InsertPack::init_style(core::Simulation& sim) {
  sampler_.init(sim, params_.region_id, params_.region_span, me());
  period_ = params_.every;
  // LIGGGHTS 3.8 estimates the region's volume once, at the fix's first run, and again before
  // every insertion while the box may change (a shrink-wrapped side, fix deform).
  if (!volume_estimated_) estimate_volume(sim);
  volume_estimated_ = true;
  box_may_change_ = sim.box.any_shrink_wrapped();
  for (const auto& f : sim.fixes) box_may_change_ = box_may_change_ || f->style == "deform";
}

void InsertPack::estimate_volume(const core::Simulation& sim) {
  // A volume fraction is of this estimate in LIGGGHTS 3.8, not of the exact volume: the count
  // it gives (and the draws after it) are LIGGGHTS'.
  const core::Region& region = sampler_.region();
  Vec3 lo, hi;
  region.bounding_box(lo, hi);
  std::int64_t inside = 0;
  for (std::int64_t k = 0; k < params_.ntry_mc; ++k) {
    const Vec3 x = region_rng_.point_in(lo, hi);
    bool in_box = true;
    for (int d = 0; d < 3 && sim.box.defined; ++d)
      in_box = in_box && x[d] >= sim.box.lo[d] && x[d] < sim.box.hi[d];
    if (in_box && region.inside(x)) ++inside;
  }
  const Vec3 span = hi - lo;
  volume_estimate_ = static_cast<double>(inside) / static_cast<double>(params_.ntry_mc) *
                     (span.x * span.y * span.z);
}

void InsertPack::write_style_state(core::StateWriter& out) const {
  region_rng_.write(out);
  out.put_bool(volume_estimated_);
  out.put_double(volume_estimate_);
}

void InsertPack::read_style_state(core::StateReader& in, int version) {
  if (version < 3) {
    // Written before the region generator was kept: the next run estimates the volume again
    // from a fresh generator.
    volume_estimated_ = false;
    return;
  }
  region_rng_.read(in);
  if (region_rng_.state() < 1 || region_rng_.state() > 2147483646)
    io_error(fmt::format("{}: fix {} holds an impossible generator state {}", in.what(), id,
                         region_rng_.state()));
  volume_estimated_ = in.get_bool();
  volume_estimate_ = in.get_double();
  if (!(volume_estimate_ >= 0 && volume_estimate_ < 1e300))
    io_error(fmt::format("{}: fix {} holds an impossible region volume {}", in.what(), id,
                         volume_estimate_));
}

std::int64_t InsertPack::due(core::Simulation& sim) {
  const core::Region& region = sampler_.region();
  const core::Particles& p = sim.particles;
  // What is in the region already: the particles whose centres are inside, all_in or not
  // (as LIGGGHTS 3.8 counts).
  std::int64_t count_in = 0;
  double mass_in = 0, volume_in = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!region.inside(p.x[i])) continue;
    ++count_in;
    mass_in += p.mass[i];
    volume_in += p.mass[i] / p.density[i];
  }
  // A volume or mass target rounds the fraction of a particle at random, so repeated
  // insertions meet it on average.
  const auto rounded = [&](double n) {
    return static_cast<std::int64_t>(std::floor(std::max(0.0, n) + rng_.uniform()));
  };
  const auto filled = [&](double have, double want) {
    filled_fraction_ = want > 0 ? std::clamp(have / want, 0.0, 1.0) : 1.0;
  };
  std::int64_t wanted = 0;
  switch (params_.target) {
    case PackTarget::count:
      filled(static_cast<double>(count_in), params_.target_value);
      wanted = static_cast<std::int64_t>(params_.target_value) - count_in;
      break;
    case PackTarget::volume_fraction:
      filled(volume_in, params_.target_value * volume_estimate_);
      wanted =
          rounded((params_.target_value * volume_estimate_ - volume_in) / dist_->mean_volume());
      break;
    case PackTarget::mass:
      filled(mass_in, params_.target_value);
      wanted = rounded((params_.target_value - mass_in) / dist_->mean_mass());
      break;
  }
  // While the box may change, LIGGGHTS estimates the volume again after counting (for the next
  // insertion), before drawing this one's positions.
  if (box_may_change_) estimate_volume(sim);
  return wanted;
}

std::int64_t InsertPack::attempt_budget(std::int64_t wanted) const {
  // LIGGGHTS 3.8 gives a region that is partly full more attempts, maxattempt per particle
  // wanted divided by the fraction still empty, so a top-up of a settled bed does not give up
  // early (its FixInsertPack::calc_maxtry).
  const std::int64_t base = Insertion::attempt_budget(wanted);
  if (filled_fraction_ >= 1.0) return base;
  const double scaled = static_cast<double>(base) / (1.0 - filled_fraction_);
  return scaled >= 9.0e18 ? std::numeric_limits<std::int64_t>::max()
                          : static_cast<std::int64_t>(scaled);
}

std::string InsertPack::shortfall_advice(double mass_added, double mass_wanted) const {
  return fmt::format(
      ", {:.6g} of {:.6g} kg; try a larger region, a smaller target or more maxattempt", mass_added,
      mass_wanted);
}

std::unique_ptr<core::Fix> make_insert_pack(FixArgs& a) {
  return std::make_unique<InsertPack>(a.id, a.groupbit, parse_insert_pack(a), a.sim.step);
}

}  // namespace servodem::fix
