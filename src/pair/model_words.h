#pragma once
// The contact-model words shared by `pair_style gran …` and `fix wall/gran …`:
// `model M [tangential T] [cohesion C] [rolling_friction R] [surface default]`, then
// settings `name on|off`.

#include "contact/materials.h"
#include "contact/model.h"
#include "core/simulation.h"
#include "script/args.h"

namespace servodem::pair {

/// Reads the model words. LIGGGHTS requires the order model, tangential, cohesion,
/// rolling_friction, surface; any order is accepted here. Stops at the first other word.
contact::ModelSettings parse_model_words(script::ArgReader& args);

/// Reads `setting on|off` pairs (tangential_damping, limitForce, ktToKnUser, torsionTorque,
/// tangential_reduce) while the next word is one; returns how many were read.
/// `soft_particles`/`hard_particles` words on the line are servodem's older spelling of the
/// top-level commands: their words go to `legacy_words` when given, for a note at run start.
int parse_model_settings(script::ArgReader& args, contact::ModelSettings& settings,
                         std::vector<script::Word>* legacy_words = nullptr);
/// The note for such words: LIGGGHTS 3.8 rejects them there and wants the command.
std::string legacy_hardness_note(const script::Word& word);

/// The names parse_model_settings() knows (for "did you mean" in callers).
const std::vector<std::string>& model_setting_names();

/// Collects the `fix property/global` material values and builds the checked table for
/// types 1..ntypes. `caller` names the requester in errors.
contact::MaterialTable build_materials(const core::Simulation& sim,
                                       const contact::ModelSettings& settings,
                                       const std::string& caller);

}  // namespace servodem::pair
