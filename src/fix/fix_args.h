#pragma once
// What every fix style's factory receives: the simulation, its id and group, and the words
// after the style name. Each style parses these into its own params struct, then builds.

#include <functional>
#include <memory>
#include <string>

#include "core/simulation.h"
#include "script/args.h"

namespace servodem::fix {

struct FixArgs {
  core::Simulation& sim;
  std::string id;
  std::string group;
  std::uint32_t groupbit;
  const script::Word& style;  ///< the style word (for errors)
  script::ArgReader& args;    ///< positioned after the style word
  SourceSpan defined_at;      ///< the `fix` command word
  /// Substitutes `$` references in a quoted word again at execution time (fix print).
  std::function<std::string(const script::Word&)> substitute;
};

using FixFactory = std::function<std::unique_ptr<core::Fix>(FixArgs&)>;

/// A fix that accepts `fix_modify ID …` options beyond the generic ones.
class ModifiableFix {
 public:
  virtual ~ModifiableFix() = default;
  /// Consumes one option and its values; returns false if the option is unknown.
  virtual bool modify_option(script::ArgReader& args) = 0;
  /// Names of the options, for the error listing the valid ones.
  virtual std::vector<std::string> modify_option_names() const = 0;
};

/// The group bit of a group name, or a script error at `word`.
std::uint32_t group_bit_or_error(const core::Simulation& sim, const script::Word& word,
                                 script::ArgReader& args);

}  // namespace servodem::fix
