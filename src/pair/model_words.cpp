#include "pair/model_words.h"

#include <fmt/format.h>
#include <cstddef>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::pair {

using contact::CohesionModel;
using contact::ModelSettings;
using contact::NormalModel;
using contact::RollingModel;
using contact::TangentialModel;

namespace {

/// One script word of a model enum. Each table lists the words in the order the error
/// messages show them.
template <class E>
struct ModelWord {
  const char* word;
  E model;
};

constexpr ModelWord<NormalModel> normal_words[] = {
    {"hertz", NormalModel::hertz},
    {"hooke", NormalModel::hooke},
    {"hertz/stiffness", NormalModel::hertz_stiffness},
    {"hooke/stiffness", NormalModel::hooke_stiffness}};
constexpr ModelWord<TangentialModel> tangential_words[] = {
    {"no_history", TangentialModel::no_history},
    {"history", TangentialModel::history},
    {"off", TangentialModel::off}};
constexpr ModelWord<CohesionModel> cohesion_words[] = {
    {"off", CohesionModel::off}, {"sjkr", CohesionModel::sjkr}, {"sjkr2", CohesionModel::sjkr2}};
constexpr ModelWord<RollingModel> rolling_words[] = {{"off", RollingModel::off},
                                                     {"cdt", RollingModel::cdt},
                                                     {"epsd", RollingModel::epsd},
                                                     {"epsd2", RollingModel::epsd2},
                                                     {"epsd3", RollingModel::epsd3}};

/// Reads one of the table's words and returns its model.
template <class E, std::size_t K>
E choose_model(script::ArgReader& args, std::string_view what, const ModelWord<E> (&table)[K]) {
  std::vector<std::string> words;
  for (const ModelWord<E>& w : table) words.emplace_back(w.word);
  const std::string word = args.choice(what, words);
  for (const ModelWord<E>& w : table)
    if (word == w.word) return w.model;
  return table[0].model;  // not reached: choice() accepts only the table's words
}

}  // namespace

ModelSettings parse_model_words(script::ArgReader& args) {
  ModelSettings s;
  if (!args.accept("model"))
    args.fail_expected("'model' followed by hertz, hooke, hertz/stiffness or hooke/stiffness");
  s.normal = choose_model(args, "a normal model", normal_words);
  while (!args.done()) {
    if (args.accept("tangential")) {
      s.tangential = choose_model(args, "a tangential model", tangential_words);
    } else if (args.accept("cohesion")) {
      s.cohesion = choose_model(args, "a cohesion model", cohesion_words);
    } else if (args.accept("rolling_friction")) {
      s.rolling = choose_model(args, "a rolling friction model", rolling_words);
    } else if (args.accept("surface")) {
      args.choice("a surface model", {"default"});
    } else {
      break;
    }
  }
  return s;
}

const std::vector<std::string>& model_setting_names() {
  static const std::vector<std::string> names{
      "tangential_damping", "limitForce",     "ktToKnUser",     "torsionTorque",
      "tangential_reduce",  "soft_particles", "hard_particles", "absolute_damping"};
  return names;
}

int parse_model_settings(script::ArgReader& args, ModelSettings& s,
                         std::vector<script::Word>* legacy_words) {
  int count = 0;
  while (!args.done()) {
    bool* target = nullptr;
    const std::string& word = args.peek().text;
    if (legacy_words && (word == "soft_particles" || word == "hard_particles"))
      legacy_words->push_back(args.peek());
    if (word == "tangential_damping")
      target = &s.tangential_damping;
    else if (word == "limitForce")
      target = &s.limit_force;
    else if (word == "ktToKnUser")
      target = &s.kt_to_kn_user;
    else if (word == "torsionTorque")
      target = &s.torsion_torque;
    else if (word == "tangential_reduce")
      target = &s.tangential_reduce;
    else if (word == "soft_particles")
      target = &s.soft_particles;
    else if (word == "hard_particles")
      target = &s.hard_particles;
    else if (word == "absolute_damping")
      target = &s.absolute_damping;
    else
      break;
    // LIGGGHTS registers absolute_damping with hooke/stiffness only (hertz/stiffness has none).
    if (target == &s.absolute_damping && s.normal != NormalModel::hooke_stiffness)
      args.fail(args.peek(), "absolute_damping is a setting of model hooke/stiffness only");
    args.next("a setting");
    const std::string value =
        args.choice("'on' or 'off' ('yes' or 'no')", {"on", "off", "yes", "no"});
    *target = value == "on" || value == "yes";
    ++count;
  }
  return count;
}

namespace {

// The property `name` if defined with one of `styles` (nullptr if absent and optional).
// `layout` is how the error tells the user to define it, e.g. "peratomtype".
const core::GlobalProperty* find_checked(const core::Simulation& sim, const std::string& name,
                                         std::initializer_list<const char*> styles,
                                         const char* layout, const std::string& caller,
                                         bool required) {
  const core::GlobalProperty* p = sim.find_property(name);
  if (!p) {
    if (required)
      setup_error(fmt::format(
          "could not find a fix property/global storing '{}' as requested by {}; define "
          "it with 'fix ID all property/global {} {}'",
          name, caller, name, layout));
    return nullptr;
  }
  bool style_ok = false;
  for (const char* st : styles) style_ok = style_ok || p->style == st;
  if (!style_ok)
    setup_error(fmt::format("fix {} property/global {}: style {} required, got '{}'", p->fix_id,
                            name, *styles.begin(), p->style),
                p->defined_at);
  return p;
}

std::vector<double> per_type(const core::Simulation& sim, const std::string& name, int ntypes,
                             const std::string& caller, bool required) {
  const core::GlobalProperty* p = find_checked(sim, name, {"peratomtype", "atomtype", "vector"},
                                               "peratomtype …", caller, required);
  if (!p) return {};
  if (static_cast<int>(p->values.size()) < ntypes)
    setup_error(
        fmt::format("fix {} property/global {}: {} value(s) given but there are {} atom types (as "
                    "used by {})",
                    p->fix_id, name, p->values.size(), ntypes, caller),
        p->defined_at);
  return p->values;
}

contact::TypePairMatrix per_pair(const core::Simulation& sim, const std::string& name, int ntypes,
                                 const std::string& caller, bool required) {
  const core::GlobalProperty* p =
      find_checked(sim, name, {"peratomtypepair", "atomtypepair", "matrix"}, "peratomtypepair N …",
                   caller, required);
  if (!p) return {};
  if (p->columns < ntypes)
    setup_error(
        fmt::format(
            "fix {} property/global {}: a {}x{} matrix is given but there are {} atom types "
            "(as used by {})",
            p->fix_id, name, p->columns, p->columns, ntypes, caller),
        p->defined_at);
  return contact::TypePairMatrix{p->columns, p->values};
}

}  // namespace

contact::MaterialTable build_materials(const core::Simulation& sim, const ModelSettings& settings,
                                       const std::string& caller) {
  const int ntypes = sim.ntypes;
  contact::MaterialProperties props;
  props.friction = per_pair(sim, "coefficientFriction", ntypes, caller,
                            settings.tangential != TangentialModel::off);
  props.rolling_friction = per_pair(sim, "coefficientRollingFriction", ntypes, caller,
                                    settings.rolling != RollingModel::off);
  props.cohesion_energy_density = per_pair(sim, "cohesionEnergyDensity", ntypes, caller,
                                           settings.cohesion != CohesionModel::off);
  const bool epsd =
      settings.rolling == RollingModel::epsd || settings.rolling == RollingModel::epsd3;
  props.rolling_viscous_damping =
      per_pair(sim, "coefficientRollingViscousDamping", ntypes, caller, epsd);
  if (settings.rolling == RollingModel::epsd3) {
    const core::GlobalProperty* k =
        find_checked(sim, "rollingStiffness", {"scalar"}, "scalar …", caller, true);
    props.has_rolling_stiffness = true;
    props.rolling_stiffness = k->values.empty() ? 0.0 : k->values[0];
  }
  if (contact::is_stiffness_model(settings.normal)) {
    const bool abs = settings.absolute_damping;
    props.kn = per_pair(sim, "kn", ntypes, caller, true);
    props.kt = per_pair(sim, "kt", ntypes, caller, true);
    props.gamman = per_pair(sim, abs ? "gamman_abs" : "gamman", ntypes, caller, true);
    props.gammat = per_pair(sim, abs ? "gammat_abs" : "gammat", ntypes, caller, true);
  } else {
    props.youngs_modulus = per_type(sim, "youngsModulus", ntypes, caller, true);
    props.poisson_ratio = per_type(sim, "poissonsRatio", ntypes, caller, true);
    props.restitution = per_pair(sim, "coefficientRestitution", ntypes, caller, true);
  }
  if (const core::GlobalProperty* v = sim.find_property("characteristicVelocity")) {
    props.has_characteristic_velocity = true;
    props.characteristic_velocity = v->values.empty() ? 0.0 : v->values[0];
  }
  props.soft_particles = settings.soft_particles || sim.soft_particles;
  props.hard_particles = settings.hard_particles || sim.hard_particles;
  props.si_units = sim.units == "si";
  return contact::MaterialTable::build(props, settings, ntypes, caller);
}

std::string legacy_hardness_note(const script::Word& word) {
  return fmt::format(
      "{}: warning: servodem extension: LIGGGHTS 3.8 rejects '{}' on this line; write the "
      "command '{} yes' on a line of its own (before the run), which both programs read\n{}",
      location_string(word.span), word.text, word.text, caret_excerpt(word.span));
}

}  // namespace servodem::pair
