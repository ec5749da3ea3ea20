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
    if (parse_region_keyword(a, kw, p.region_id, p.region_span)) {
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
