#pragma once
// The glue between formulas and the simulation: formulas read the simulation through an
// ExpressionContext, and fixes (adapt, servo set points) read script variables through
// VariableBridge.

#include <memory>
#include <string>
#include <vector>

#include "compute/peratom_input.h"
#include "core/simulation.h"
#include "fix/adapt.h"
#include "interp/variables.h"
#include "script/expression.h"

namespace servodem::interp {

/// The context formulas evaluate in: thermo keywords, c_/f_ references, per-particle values
/// and group functions of `sim`.
std::unique_ptr<script::ExpressionContext> make_formula_context(core::Simulation& sim);

/// Lets fixes evaluate script variables (equal-style for set points, atom-style for adapt), and
/// computes and dumps read atom-style variables per particle.
class VariableBridge : public core::VariableAccess,
                       public fix::AtomVariableAccess,
                       public compute::AtomVariables {
 public:
  explicit VariableBridge(Variables& v) : vars_(v) {}
  bool exists(const std::string& name) const override { return vars_.exists(name); }
  std::vector<std::string> names() const override { return vars_.names(); }
  void evaluate(const std::string& name, const SourceSpan& at, std::vector<double>& out) override {
    vars_.evaluate_atoms(name, at, out);
  }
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
