#include "fix/force_component.h"

#include <fmt/format.h>

#include "core/lookup.h"
#include "fix/adapt.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

ForceComponent parse_force_component(script::ArgReader& args, std::string_view what,
                                     bool allow_null) {
  ForceComponent c;
  if (allow_null && !args.done() && args.peek().text == "NULL") {
    c.kind = ForceComponent::Kind::none;
    c.span = args.next(what).span;
    return c;
  }
  const script::NumberOrVariable n = args.number_or_variable(
      allow_null ? fmt::format("{}, NULL or v_name", what) : fmt::format("{} or v_name", what));
  c.span = n.span;
  c.value = n.value;
  c.variable = n.variable;
  return c;
}

void resolve_force_components(core::Simulation& sim, const std::string& style,
                              ForceComponent* components, int count) {
  auto* atoms = dynamic_cast<AtomVariableAccess*>(sim.variables);
  for (int k = 0; k < count; ++k) {
    ForceComponent& c = components[k];
    if (!c.is_variable()) continue;
    if (sim.variables && sim.variables->is_equal_style(c.variable) &&
        !(atoms && atoms->is_atom_style(c.variable))) {
      c.kind = ForceComponent::Kind::equal;
    } else if (atoms && atoms->is_atom_style(c.variable)) {
      c.kind = ForceComponent::Kind::atom;
    } else {
      setup_error(fmt::format("Variable name for fix {} does not exist: '{}'", style, c.variable),
                  c.span);
    }
  }
}

void evaluate_force_components(core::Simulation& sim, ForceComponent* components, int count) {
  for (int k = 0; k < count; ++k) {
    ForceComponent& c = components[k];
    if (c.kind == ForceComponent::Kind::equal)
      c.value = sim.variables->evaluate_equal(c.variable);
    else if (c.kind == ForceComponent::Kind::atom)
      dynamic_cast<AtomVariableAccess*>(sim.variables)->evaluate_atom(c.variable, c.per_particle);
  }
}

std::string parse_force_region(FixArgs& a, const std::string& style, SourceSpan& span) {
  const script::Word& w = a.args.next("a region ID");
  core::region_or_error(a.sim, w.text, w.span,
                        fmt::format("Region ID for fix {} does not exist: '{}'", style, w.text));
  span = w.span;
  return w.text;
}

const core::Region* find_force_region(const core::Simulation& sim, const std::string& style,
                                      const std::string& region_id, const SourceSpan& span) {
  if (region_id.empty()) return nullptr;
  return &core::region_or_error(
      sim, region_id, span,
      fmt::format("Region ID for fix {} does not exist: '{}'", style, region_id));
}

}  // namespace servodem::fix
