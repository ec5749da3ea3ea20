#pragma once
// `pair_style gran model …`: granular particle–particle contacts over the half pair list.

#include "contact/materials.h"
#include "contact/model.h"
#include "core/simulation.h"
#include "script/args.h"

namespace servodem::pair {

struct PairGranParams {
  contact::ModelSettings settings;
  std::vector<script::Word> legacy_words;  ///< soft_/hard_particles on the line (deprecated)
};

/// Parses the words after `pair_style gran`.
PairGranParams parse_pair_gran(script::ArgReader& args);
/// The factory of `pair_style gran …` (the pair style table's row).
std::unique_ptr<core::PairStyle> make_pair_gran(script::ArgReader& args);

class PairGran : public core::PairStyle {
 public:
  explicit PairGran(PairGranParams params) : params_(std::move(params)) {}
  int history_size() const override { return params_.settings.history_size(); }
  void init(core::Simulation& sim) override;
  void compute(core::Simulation& sim, bool update_history) override;
  /// Evaluates the touching pairs again without adding forces or updating history
  /// (pair_gran_report.cpp).
  bool report_contacts(core::Simulation& sim, const core::PairContactVisitor& visit) override;
  const contact::ModelSettings& settings() const { return params_.settings; }
  const contact::MaterialTable& materials() const { return materials_; }

 private:
  /// Stops the run at the contact the force pass flagged: beyond the integrator's stability
  /// limit or passing through (pair_gran_guard.cpp).
  /// `passing`: whether a deep overlap counts (not at set-up, where it was created).
  [[noreturn]] void stop_at_bad_contact(core::Simulation& sim, bool passing) const;

  PairGranParams params_;
  contact::MaterialTable materials_;
  /// The group of a fix freeze (0: none): a contact with a frozen particle takes the other
  /// particle's mass as its effective mass, as in LIGGGHTS.
  std::uint32_t freeze_groupbit_ = 0;
  /// The time step the restitution prediction was last reported for [s] (0: none yet).
  double restitution_reported_dt_ = 0.0;
};

}  // namespace servodem::pair
