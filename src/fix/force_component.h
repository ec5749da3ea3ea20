#pragma once
// The three force arguments of fix setforce and fix addforce: each is NULL (setforce only:
// that component is left alone), a constant [N], or `v_name` of an equal-style or atom-style
// variable, evaluated at every force pass as LIGGGHTS does. fix move's variable style keeps
// its displacements [m] and velocities [m/s] in the same form.

#include <string>
#include <vector>

#include "fix/fix_args.h"

namespace servodem::fix {

class AtomVariableAccess;

/// One component of a prescribed force [N] (or of fix move's displacement [m], velocity [m/s]).
struct ForceComponent {
  enum class Kind { none, constant, equal, atom };
  Kind kind = Kind::constant;
  double value = 0;                  ///< the constant or the equal-style value of this pass [N]
  std::string variable;              ///< the variable name without `v_`
  SourceSpan span;                   ///< the word, for errors at run start
  std::vector<double> per_particle;  ///< atom-style values of this pass [N], by local index

  bool is_variable() const { return !variable.empty(); }
  /// The component for particle i (precondition: kind is not none).
  double at(std::size_t i) const { return kind == Kind::atom ? per_particle[i] : value; }
};

/// Reads one component: a number, `v_name`, or (when `allow_null`) NULL.
ForceComponent parse_force_component(script::ArgReader& args, std::string_view what,
                                     bool allow_null);

/// Run start: finds each variable and whether it is equal- or atom-style (LIGGGHTS' errors
/// "Variable name for fix STYLE does not exist" and "… is invalid style", at the word).
void resolve_force_components(core::Simulation& sim, const std::string& style,
                              ForceComponent* components, int count);

/// Evaluates the variables of this pass (atom-style ones for every particle).
void evaluate_force_components(core::Simulation& sim, ForceComponent* components, int count);

/// `region ID` after the force arguments: checks that the region exists now (LIGGGHTS:
/// "Region ID for fix STYLE does not exist"); the fix looks it up again at run start.
std::string parse_force_region(FixArgs& a, const std::string& style, SourceSpan& span);

/// The region a fix names, looked up at run start (nullptr for none).
const core::Region* find_force_region(const core::Simulation& sim, const std::string& style,
                                      const std::string& region_id, const SourceSpan& span);

}  // namespace servodem::fix
