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
  draws_.init(sim, sampler_.region());
}

void InsertPack::write_style_state(core::StateWriter& out) const { draws_.write(out); }

void InsertPack::read_style_state(core::StateReader& in, int version) {
  // Before version 3 the region generator was not kept: the next run estimates again.
  draws_.read(in, version >= 3, id);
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
      filled(volume_in, params_.target_value * draws_.volume());
      wanted = rounded((params_.target_value * draws_.volume() - volume_in) / dist_->mean_volume());
      break;
    case PackTarget::mass:
      filled(mass_in, params_.target_value);
      wanted = rounded((params_.target_value - mass_in) / dist_->mean_mass());
      break;
  }
  // While the box may change, LIGGGHTS estimates the volume again after counting (for the next
  // insertion), before drawing this one's positions.
  draws_.after_count(sim, region);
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
