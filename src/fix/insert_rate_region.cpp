#include "fix/insert_rate_region.h"

#include <fmt/format.h>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

InsertRateRegionParams parse_insert_rate_region(FixArgs& a) {
  InsertRateRegionParams p;
  script::ArgReader& args = a.args;
  InsertionKeywords shared(a, "insert/rate/region", false);
  bool have_region = false, have_every = false;
  const std::vector<std::string> keywords = {"seed",
                                             "distributiontemplate",
                                             "nparticles",
                                             "mass",
                                             "particlerate",
                                             "massrate",
                                             "insert_every",
                                             "vel",
                                             "omega",
                                             "overlapcheck",
                                             "all_in",
                                             "maxattempt",
                                             "start",
                                             "verbose",
                                             "region",
                                             "ntry_mc",
                                             "volumefraction_region",
                                             "particles_in_region",
                                             "mass_in_region"};
  while (!args.done()) {
    const std::string kw = args.choice("an insert/rate/region keyword", keywords);
    if (kw == "insert_every") have_every = true;
    if (shared.parse(kw, p) || p.feed.parse(args, kw)) continue;
    if (parse_region_keyword(a, kw, p.region_id, p.region_span, &p.ntry_mc)) {
      have_region = have_region || kw == "region";
    } else {
      // LIGGGHTS reads insert/pack's targets here and ignores them: a script that gives one
      // expects a fill that never happens.
      args.fail(args.previous(),
                fmt::format("insert/rate/region feeds at a rate and takes no {}; use nparticles "
                            "or mass with particlerate or massrate, or insert/pack for a target",
                            kw));
    }
  }
  shared.require_shared();
  shared.require(have_region, "region");
  // As LIGGGHTS: "must define 'insert_every'", and `once` is not allowed (the reader takes
  // numbers only).
  shared.require(have_every, "insert_every");
  p.feed.require(shared);
  return p;
}

void InsertRateRegion::init_style(core::Simulation& sim) {
  feed_.check_total(dist_->mean_mass(), me(), params_.command_span);
  sampler_.init(sim, params_.region_id, params_.region_span, me());
  period_ = params_.every;
  draws_.init(sim, sampler_.region());
}

std::int64_t InsertRateRegion::due(core::Simulation& sim) {
  // LIGGGHTS 3.8: the particles per insertion rounded down after adding a uniform draw of the
  // fix's own generator, the last insertion cut to the total; insertions go on until the
  // total is placed (one that placed fewer is made up later).
  const double mean_mass = dist_->mean_mass();
  const std::int64_t left = feed_.total_count(mean_mass) - progress_.inserted;
  if (left <= 0) {
    progress_.finished = true;
    return 0;
  }
  const double particle_rate = feed_.by_mass ? feed_.rate / mean_mass : feed_.rate;
  const double per = particle_rate * static_cast<double>(period_) * sim.dt;
  const std::int64_t wanted = std::min(left, static_cast<std::int64_t>(per + rng_.uniform()));
  draws_.after_count(sim, sampler_.region());
  return wanted;
}

void InsertRateRegion::write_style_state(core::StateWriter& out) const {
  feed_.write(out);
  draws_.write(out);
}

void InsertRateRegion::read_style_state(core::StateReader& in, int version) {
  feed_.read(in, id);
  draws_.read(in, version >= 3, id);
}

std::string InsertRateRegion::shortfall_advice(double mass_added, double mass_wanted) const {
  return fmt::format(
      ", {:.6g} of {:.6g} kg; the region is too full for the rate: enlarge it, lower the rate or "
      "raise maxattempt",
      mass_added, mass_wanted);
}

std::unique_ptr<core::Fix> make_insert_rate_region(FixArgs& a) {
  return std::make_unique<InsertRateRegion>(a.id, a.groupbit, parse_insert_rate_region(a),
                                            a.sim.step);
}

}  // namespace servodem::fix
