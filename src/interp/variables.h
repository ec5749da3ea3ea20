#pragma once
// The variable store behind `variable`, `next`, `$` substitution and `v_name` references, with
// LIGGGHTS' redefinition rules: index and loop definitions of an existing name are ignored
// (so `-var` wins), equal/string/atom are replaced in place, another style is an error.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script/args.h"
#include "script/expression.h"
#include "script/lexer.h"
#include "script/word.h"

namespace servodem::interp {

enum class VariableStyle { index, loop, equal, string, atom };

/// "index", "loop", "equal", "string", "atom".
std::string_view style_name(VariableStyle style);

class Variables : public script::VariableResolver, public script::Substituter {
 public:
  Variables();
  ~Variables() override;
  Variables(const Variables&) = delete;
  Variables& operator=(const Variables&) = delete;

  /// The simulation formulas read; nullptr (the default) means none yet: only pure math works.
  void set_context(script::ExpressionContext* context);
  script::ExpressionContext& context();

  /// The `variable` command: `variable NAME STYLE ARGS…` (args positioned after the command
  /// word). Throws script errors at the offending word.
  void define(script::ArgReader& args);
  /// `-var NAME VALUE…` on the command line: an index variable the script cannot override.
  void define_command_line(const std::string& name, const std::vector<std::string>& values);

  bool exists(std::string_view name) const;
  /// The style of an existing variable (precondition: exists(name)).
  VariableStyle style(std::string_view name) const;
  /// "index", "equal", … or "" when the variable does not exist.
  std::string style_text(std::string_view name) const;
  /// Where the variable was defined (invalid span for `-var`); precondition exists(name).
  const SourceSpan& defined_at(std::string_view name) const;
  std::vector<std::string> names() const;

  /// The text `$name` substitutes (equal-style: %.15g of the value), errors at `where`.
  /// nullopt if there is no such variable.
  std::optional<std::string> text(std::string_view name, const SourceSpan& where);
  /// The value of an equal-style formula (or index/loop/string text parsed as a number).
  /// Unknown name or a circular reference → script error at `where`.
  double evaluate(std::string_view name, const SourceSpan& where);
  /// A callable evaluating equal-style variable `name` each time (for fixes that read `v_name`
  /// every step); the name is looked up per call, so redefinition in place is seen. Throws now
  /// if `name` does not exist or is atom-style.
  std::function<double()> equal_evaluator(const std::string& name, const SourceSpan& where);
  /// Per-particle values of an atom-style variable (out resized to the particle count).
  void evaluate_atoms(std::string_view name, const SourceSpan& where, std::vector<double>& out);

  /// The `next` command (args after the command word). Returns true when the variables ran
  /// out: they are deleted and the caller must skip the next `jump`.
  bool next(script::ArgReader& args);
  /// Removes a variable (no-op if it does not exist).
  void remove(std::string_view name);

  /// An immediate formula `$(…)` or an `if` condition, evaluated equal-style.
  double evaluate_formula(const script::LogicalLine& formula);

  // script::VariableResolver
  double variable_value(std::string_view name, const SourceSpan& where) override;
  bool is_atom_variable(std::string_view name) override;
  void atom_values(std::string_view name, const SourceSpan& where,
                   std::vector<double>& out) override;
  // script::Substituter
  std::optional<Value> variable_text(std::string_view name, const SourceSpan& where) override;
  std::vector<std::string> variable_names() const override { return names(); }
  std::string immediate(const script::LogicalLine& expression, std::string_view format) override;

  struct Variable;  // defined in variables.cpp

 private:
  Variable* find(std::string_view name) const;
  Variable& require(std::string_view name, const SourceSpan& where) const;

  std::map<std::string, std::unique_ptr<Variable>, std::less<>> vars_;
  script::ExpressionContext* context_ = nullptr;
  std::unique_ptr<script::NoSimulationContext> no_simulation_;
};

}  // namespace servodem::interp
