#include "pair/pair_gran.h"

#include <fmt/format.h>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "contact/contact_law.h"
#include "pair/model_words.h"
#include "pair/pair_kernel.h"
#include "pair/restitution_check.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::pair {

PairGranParams parse_pair_gran(script::ArgReader& args) {
  PairGranParams p;
  p.settings = parse_model_words(args);
  parse_model_settings(args, p.settings, &p.legacy_words);
  if (!args.done()) {
    const auto& w = args.peek();
    std::vector<std::string> known = model_setting_names();
    for (const char* m : {"tangential", "cohesion", "rolling_friction", "surface"})
      known.emplace_back(m);
    args.fail(w, fmt::format("unknown pair_style gran setting or wrong keyword order: '{}'{}",
                             w.text, did_you_mean(w.text, known)));
  }
  return p;
}

std::unique_ptr<core::PairStyle> make_pair_gran(script::ArgReader& args) {
  return std::make_unique<PairGran>(parse_pair_gran(args));
}

void PairGran::init(core::Simulation& sim) {
  for (const script::Word& w : params_.legacy_words) sim.console.to_both(legacy_hardness_note(w));
  params_.legacy_words.clear();  // said once
  // Point at the pair_style line that asked for the materials, if nothing more precise.
  at_location(defined_at,
              [&] { materials_ = build_materials(sim, params_.settings, "pair_style gran"); });
  freeze_groupbit_ = 0;
  for (const auto& f : sim.fixes)
    if (f->style == "freeze") {
      freeze_groupbit_ = f->groupbit;
      break;
    }
  // What this dt costs in restitution, once per time step and only once particles exist.
  if (!sim.particles.empty() && sim.dt != restitution_reported_dt_) {
    restitution_reported_dt_ = sim.dt;
    report_restitution(sim, params_.settings, materials_);
  }
}

namespace {

/// Whether the force pass runs the four-lane AVX2 kernel: built, supported by this processor,
/// and not turned off by SERVODEM_PAIR_KERNEL=portable (which compares the two; both give the
/// same bits). Decided once.
bool use_avx2_kernel() {
  static const bool use = [] {
    if (!pair_pass_avx2_built()) return false;
    const char* choice = std::getenv("SERVODEM_PAIR_KERNEL");
    if (choice && std::string_view(choice) == "portable") return false;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    return __builtin_cpu_supports("avx2") != 0;
#else
    return false;
#endif
  }();
  return use;
}

}  // namespace

void PairGran::compute(core::Simulation& sim, bool update_history) {
  PairPass pass;
  pass.settings = &params_.settings;
  pass.materials = &materials_;
  pass.update_history = update_history;
  pass.freeze_bit = freeze_groupbit_;
  // The guard runs on the steps core::guard_step picks (see compute_pairs).
  pass.guard = core::guard_step(sim, update_history);
  if (sim.tally_pair_virial) {
    sim.pair_virial.assign(sim.particles.size(), core::PairVirial{});
    pass.virial = sim.pair_virial.data();
  }
  const bool alarm = use_avx2_kernel() ? pair_pass_avx2(sim, pass) : pair_pass_portable(sim, pass);
  if (sim.tally_pair_virial) sim.pair_virial_step = sim.step;
  if (alarm) stop_at_bad_contact(sim, update_history);
}

}  // namespace servodem::pair
