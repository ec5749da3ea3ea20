#pragma once
// The glue between formulas and the simulation: formulas read the simulation through an
// ExpressionContext, and fixes (adapt, servo set points) read script variables through
// VariableBridge.

#include <memory>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "fix/adapt.h"
#include "interp/variables.h"
#include "script/expression.h"

namespace servodem::interp {

/// The context formulas evaluate in: thermo keywords, c_/f_ references, per-particle values
/// and group functions of `sim`.
std::unique_ptr<script::ExpressionContext> make_formula_context(core::Simulation& sim);

/// Lets fixes evaluate script variables (equal-style for set points, atom-style for adapt).
class VariableBridge : public core::VariableAccess, public fix::AtomVariableAccess {
 public:
  explicit VariableBridge(Variables& v) : vars_(v) {}
  bool is_atom_style(const std::string& name) const override {
    return vars_.exists(name) && vars_.style(name) == VariableStyle::atom;
  }
  void evaluate_atom(const std::string& name, std::vector<double>& out) override {
    vars_.evaluate_atoms(name, SourceSpan{}, out);
  }
  bool is_equal_style(const std::string& name) const override {
    return vars_.exists(name) && vars_.style(name) != VariableStyle::atom;
  }
  double evaluate_equal(const std::string& name) override {
    return vars_.evaluate(name, SourceSpan{});
  }

 private:
  Variables& vars_;
};
}  // namespace servodem::interp
