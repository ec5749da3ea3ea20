#include "interp/variables.h"

#include <fmt/format.h>
#include <cctype>
#include <cstdio>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

std::string_view style_name(VariableStyle style) {
  switch (style) {
    case VariableStyle::index:
      return "index";
    case VariableStyle::loop:
      return "loop";
    case VariableStyle::equal:
      return "equal";
    case VariableStyle::string:
      return "string";
    case VariableStyle::atom:
      return "atom";
  }
  return "?";
}

struct Variables::Variable {
  std::string name;
  VariableStyle style = VariableStyle::index;
  std::vector<std::string> values;  // index
  long long loop_first = 1;         // loop
  long long loop_last = 1;
  bool pad = false;
  std::size_t current = 0;                      // index and loop position
  std::string text;                             // string
  std::unique_ptr<script::Expression> formula;  // equal and atom
  SourceSpan defined;
  bool evaluating = false;

  std::size_t count() const {
    return style == VariableStyle::loop ? static_cast<std::size_t>(loop_last - loop_first + 1)
                                        : values.size();
  }
  std::string current_text() const {
    switch (style) {
      case VariableStyle::index:
        return values[current];
      case VariableStyle::loop: {
        const long long v = loop_first + static_cast<long long>(current);
        if (!pad) return std::to_string(v);
        const std::size_t width = std::to_string(loop_last).size();
        std::string s = std::to_string(v);
        return std::string(width > s.size() ? width - s.size() : 0, '0') + s;
      }
      case VariableStyle::string:
        return text;
      default:
        return {};
    }
  }
};

namespace {

// Marks a variable as being evaluated, so a formula that reaches it again is caught.
class EvaluationGuard {
 public:
  EvaluationGuard(bool& flag, const std::string& name, const SourceSpan& where) : flag_(flag) {
    if (flag_)
      script_error(where, fmt::format("circular reference: variable '{}' depends on itself", name));
    flag_ = true;
  }
  ~EvaluationGuard() { flag_ = false; }
  EvaluationGuard(const EvaluationGuard&) = delete;
  EvaluationGuard& operator=(const EvaluationGuard&) = delete;

 private:
  bool& flag_;
};

bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// A printf conversion for one double: %[flags][width][.precision](f|e|g|E|G), nothing else
// but literal text around it.
bool valid_double_format(std::string_view f) {
  std::size_t conversions = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%') continue;
    if (i + 1 < f.size() && f[i + 1] == '%') {
      ++i;
      continue;
    }
    ++i;
    while (i < f.size() && std::string_view("-+ #0").find(f[i]) != std::string_view::npos) ++i;
    while (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) ++i;
    if (i < f.size() && f[i] == '.') {
      ++i;
      while (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) ++i;
    }
    if (i >= f.size() || std::string_view("fFeEgG").find(f[i]) == std::string_view::npos)
      return false;
    ++conversions;
  }
  return conversions == 1;
}

}  // namespace

Variables::Variables() : no_simulation_(std::make_unique<script::NoSimulationContext>()) {}
Variables::~Variables() = default;

void Variables::set_context(script::ExpressionContext* context) { context_ = context; }

script::ExpressionContext& Variables::context() { return context_ ? *context_ : *no_simulation_; }

Variables::Variable* Variables::find(std::string_view name) const {
  auto it = vars_.find(name);
  return it == vars_.end() ? nullptr : it->second.get();
}

Variables::Variable& Variables::require(std::string_view name, const SourceSpan& where) const {
  Variable* v = find(name);
  if (!v)
    script_error(where, fmt::format("unknown variable '{}'{}", name, did_you_mean(name, names())));
  return *v;
}

bool Variables::exists(std::string_view name) const { return find(name) != nullptr; }

VariableStyle Variables::style(std::string_view name) const { return find(name)->style; }

std::string Variables::style_text(std::string_view name) const {
  const Variable* v = find(name);
  return v ? std::string(style_name(v->style)) : std::string();
}

const SourceSpan& Variables::defined_at(std::string_view name) const { return find(name)->defined; }

std::vector<std::string> Variables::names() const {
  std::vector<std::string> out;
  out.reserve(vars_.size());
  for (const auto& [name, v] : vars_) out.push_back(name);
  return out;
}

void Variables::define(script::ArgReader& args) {
  const script::Word& name_word = args.next("a variable name");
  const std::string name = name_word.text;
  if (!valid_name(name))
    args.fail(name_word,
              fmt::format("variable name '{}' may contain only letters, digits and '_'", name));
  if (!args.done()) {
    static const std::vector<std::string> unsupported{"world",    "universe", "uloop",  "getenv",
                                                      "file",     "atomfile", "python", "format",
                                                      "internal", "vector",   "timer"};
    for (const auto& u : unsupported)
      if (args.peek().text == u)
        args.fail(args.peek(), fmt::format("variable style '{}' is not supported", u));
  }
  const std::string style_text =
      args.choice("a variable style", {"index", "loop", "equal", "string", "atom", "delete"});
  const script::Word& style_word = args.previous();

  if (style_text == "delete") {
    args.expect_end();
    remove(name);
    return;
  }

  auto fresh = std::make_unique<Variable>();
  Variable& v = *fresh;
  v.name = name;
  v.defined = name_word.span;
  if (style_text == "index") {
    v.style = VariableStyle::index;
    v.values.push_back(args.next("a value").text);
    while (!args.done()) v.values.push_back(args.next("a value").text);
  } else if (style_text == "loop") {
    v.style = VariableStyle::loop;
    const long long first = args.integer("the loop count");
    const script::Word& first_word = args.previous();
    if (!args.done() && !args.peek_is("pad")) {
      v.loop_first = first;
      v.loop_last = args.integer("the last loop value");
      if (v.loop_last < v.loop_first)
        args.fail(args.previous(),
                  fmt::format("loop end {} is less than its start {}", v.loop_last, v.loop_first));
    } else {
      if (first < 1)
        args.fail(first_word, fmt::format("loop count must be at least 1, got {}", first));
      v.loop_first = 1;
      v.loop_last = first;
    }
    v.pad = args.accept("pad");
    args.expect_end();
  } else if (style_text == "string") {
    v.style = VariableStyle::string;
    v.text = args.next("the string").text;
    if (!args.done())
      args.fail(args.peek(),
                fmt::format("unexpected '{}' after '{}': quote a string that has spaces",
                            args.peek().text, args.previous().text));
  } else {
    v.style = style_text == "equal" ? VariableStyle::equal : VariableStyle::atom;
    const script::Word& formula = args.next("a formula");
    if (!args.done())
      args.fail(args.peek(),
                fmt::format("unexpected '{}' after '{}': quote a formula that has spaces",
                            args.peek().text, formula.text));
    v.formula = std::make_unique<script::Expression>(script::Expression::parse(
        script::line_from_word(formula),
        v.style == VariableStyle::equal ? script::FormulaKind::equal : script::FormulaKind::atom));
  }

  Variable* existing = find(name);
  if (!existing) {
    vars_.emplace(name, std::move(fresh));
    return;
  }
  // LIGGGHTS: index and loop never replace an existing variable (so -var wins).
  if (v.style == VariableStyle::index || v.style == VariableStyle::loop) return;
  if (existing->style != v.style) {
    const std::string where = existing->defined.valid()
                                  ? " at " + location_string(existing->defined)
                                  : " on the command line";
    args.fail(style_word,
              fmt::format("variable '{}' is already {}-style (defined{}); it cannot be "
                          "redefined as {}-style",
                          name, style_name(existing->style), where, style_name(v.style)));
  }
  if (existing->evaluating)
    args.fail(name_word,
              fmt::format("variable '{}' cannot be redefined while it is evaluated", name));
  *existing = std::move(v);
}

void Variables::define_command_line(const std::string& name,
                                    const std::vector<std::string>& values) {
  if (!valid_name(name))
    throw Error(
        ErrorKind::script,
        fmt::format("-var: variable name '{}' may contain only letters, digits and '_'", name));
  if (values.empty())
    throw Error(ErrorKind::script, fmt::format("-var {}: expected at least one value", name));
  if (find(name)) return;
  auto v = std::make_unique<Variable>();
  v->name = name;
  v->style = VariableStyle::index;
  v->values = values;
  vars_.emplace(name, std::move(v));
}

std::optional<std::string> Variables::text(std::string_view name, const SourceSpan& where) {
  Variable* v = find(name);
  if (!v) return std::nullopt;
  switch (v->style) {
    case VariableStyle::equal:
      return format_g(evaluate(name, where), 15);
    case VariableStyle::atom:
      script_error(where, fmt::format("atom-style variable '{}' has one value per particle and "
                                      "cannot be substituted; use v_{} in a formula",
                                      name, name));
    default:
      return v->current_text();
  }
}

double Variables::evaluate(std::string_view name, const SourceSpan& where) {
  Variable& v = require(name, where);
  switch (v.style) {
    case VariableStyle::equal: {
      EvaluationGuard guard(v.evaluating, v.name, where);
      return v.formula->evaluate(context(), *this);
    }
    case VariableStyle::atom:
      script_error(where, fmt::format("atom-style variable '{}' has one value per particle; it "
                                      "cannot be used where one number is needed",
                                      name));
    default: {
      const std::string t = v.current_text();
      if (const auto d = parse_double(t)) return *d;
      script_error(where, fmt::format("{}-style variable '{}' is '{}', which is not a number",
                                      style_name(v.style), name, t));
    }
  }
}

std::function<double()> Variables::equal_evaluator(const std::string& name,
                                                   const SourceSpan& where) {
  Variable& v = require(name, where);
  if (v.style == VariableStyle::atom)
    script_error(where, fmt::format("atom-style variable '{}' has one value per particle; an "
                                    "equal-style variable is needed here",
                                    name));
  return [this, name, where] { return evaluate(name, where); };
}

void Variables::evaluate_atoms(std::string_view name, const SourceSpan& where,
                               std::vector<double>& out) {
  Variable& v = require(name, where);
  if (v.style == VariableStyle::atom) {
    EvaluationGuard guard(v.evaluating, v.name, where);
    v.formula->evaluate_atoms(context(), *this, out);
    return;
  }
  const double value = evaluate(name, where);
  out.assign(context().atom_count(), value);
}

bool Variables::next(script::ArgReader& args) {
  std::vector<Variable*> list;
  const script::Word& first = args.next("a variable name");
  args.rewind_to(args.position() - 1);
  while (!args.done()) {
    const script::Word& w = args.next("a variable name");
    Variable& v = require(w.text, w.span);
    if (v.style != VariableStyle::index && v.style != VariableStyle::loop)
      args.fail(w, fmt::format("next works on index and loop variables; '{}' is {}-style", w.text,
                               style_name(v.style)));
    if (!list.empty() && v.style != list.front()->style)
      args.fail(
          w, fmt::format("all variables of one next command must have the same style: '{}' "
                         "is {}-style, '{}' is {}-style",
                         first.text, style_name(list.front()->style), w.text, style_name(v.style)));
    list.push_back(&v);
  }
  bool exhausted = false;
  for (Variable* v : list) {
    ++v->current;
    if (v->current >= v->count()) exhausted = true;
  }
  if (exhausted) {
    std::vector<std::string> gone;
    for (Variable* v : list) gone.push_back(v->name);
    for (const auto& n : gone) remove(n);
  }
  return exhausted;
}

void Variables::remove(std::string_view name) {
  auto it = vars_.find(name);
  if (it == vars_.end()) return;
  vars_.erase(it);
}

double Variables::evaluate_formula(const script::LogicalLine& formula) {
  script::Expression e = script::Expression::parse(formula, script::FormulaKind::equal);
  return e.evaluate(context(), *this);
}

double Variables::variable_value(std::string_view name, const SourceSpan& where) {
  return evaluate(name, where);
}

bool Variables::is_atom_variable(std::string_view name) {
  const Variable* v = find(name);
  return v && v->style == VariableStyle::atom;
}

void Variables::atom_values(std::string_view name, const SourceSpan& where,
                            std::vector<double>& out) {
  evaluate_atoms(name, where, out);
}

std::optional<script::Substituter::Value> Variables::variable_text(std::string_view name,
                                                                   const SourceSpan& where) {
  auto t = text(name, where);
  if (!t) return std::nullopt;
  const Variable& v = *find(name);
  Value out;
  out.text = std::move(*t);
  out.defined_file = v.defined.file;
  out.defined_line = v.defined.line;
  out.defined_column = v.defined.column;
  return out;
}

std::string Variables::immediate(const script::LogicalLine& expression, std::string_view format) {
  const double value = evaluate_formula(expression);
  const std::string f(format);
  if (!valid_double_format(f))
    script_error(expression.span(0, expression.text.size()),
                 fmt::format("bad format '{}' for an immediate formula: use one floating-point "
                             "conversion such as %.3f or %g",
                             f));
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, f.c_str(), value);
  return buffer;
}

}  // namespace servodem::interp
