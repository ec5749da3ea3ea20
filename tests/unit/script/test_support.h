#pragma once
// Shared helpers for the script-layer tests: catch an error as its full message, a substituter
// over a map of variables, and a tiny simulation context.

#include <functional>
#include <map>
#include <string>

#include "script/args.h"
#include "script/expression.h"
#include "script/lexer.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::script::testing {

/// The full formatted message of the error `f` throws, or "no error".
inline std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.format();
  }
  return "no error";
}

/// Just the message (no location) of the error `f` throws, or "no error".
inline std::string error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.message();
  }
  return "no error";
}

class MapVariables : public VariableResolver {
 public:
  std::map<std::string, double, std::less<>> values;
  double variable_value(std::string_view name, const SourceSpan& where) override {
    auto it = values.find(name);
    if (it == values.end()) script_error(where, "unknown variable '" + std::string(name) + "'");
    return it->second;
  }
  bool is_atom_variable(std::string_view) override { return false; }
  void atom_values(std::string_view name, const SourceSpan& where, std::vector<double>&) override {
    variable_value(name, where);
  }
};

/// Thermo keyword step = 100; three particles with ids 1..3, x = 0.1·id, radius = 0.01·id;
/// compute "ke" with scalar 7 and vector [1, 2, 3]; per-particle compute "rad".
class FakeContext : public NoSimulationContext {
 public:
  std::optional<double> thermo_keyword(std::string_view name, const SourceSpan&) override {
    if (name == "step") return 100.0;
    return std::nullopt;
  }
  double compute_value(std::string_view id, int index, const SourceSpan& where) override {
    if (id != "ke") script_error(where, "unknown compute '" + std::string(id) + "'");
    return index == 0 ? 7.0 : index;
  }
  double atom_value_by_id(std::string_view field, long long id, const SourceSpan& where) override {
    if (id < 1 || id > 3) script_error(where, "no particle with id " + std::to_string(id));
    if (field == "x") return 0.1 * static_cast<double>(id);
    if (field == "radius") return 0.01 * static_cast<double>(id);
    script_error(where, "unknown particle field '" + std::string(field) + "'");
  }
  int resolve_atom_field(std::string_view field, const SourceSpan&) override {
    if (field == "x") return 0;
    if (field == "radius") return 1;
    if (field == "id") return 2;
    return -1;
  }
  int resolve_atom_compute(std::string_view id, int, const SourceSpan&) override {
    return id == "rad" ? 1 : -1;
  }
  double atom_value(int handle, std::size_t index) override {
    const double id = static_cast<double>(index + 1);
    return handle == 0 ? 0.1 * id : handle == 1 ? 0.01 * id : id;
  }
  std::size_t atom_count() override { return 3; }
};

/// `$name` from a map; `$(…)` evaluated with MapVariables and FakeContext.
class MapSubstituter : public Substituter {
 public:
  std::map<std::string, std::string, std::less<>> texts;
  MapVariables numbers;
  FakeContext context;
  std::optional<Value> variable_text(std::string_view name, const SourceSpan&) override {
    auto it = texts.find(name);
    if (it == texts.end()) return std::nullopt;
    return Value{it->second, nullptr, 0, 0};
  }
  std::vector<std::string> variable_names() const override {
    std::vector<std::string> names;
    for (const auto& [n, t] : texts) names.push_back(n);
    return names;
  }
  std::string immediate(const LogicalLine& expression, std::string_view format) override {
    Expression e = Expression::parse(expression, FormulaKind::equal);
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, std::string(format).c_str(), e.evaluate(context, numbers));
    return buffer;
  }
};

/// Words of every logical line of `text` (file "in.test"), substituted with `subst`.
inline std::vector<std::vector<Word>> lex(const std::string& text, Substituter* subst = nullptr) {
  auto file = SourceFile::from_text("in.test", text);
  LineReader reader(file);
  LogicalLine line;
  std::vector<std::vector<Word>> out;
  while (reader.next(line)) out.push_back(words_of(line, subst));
  return out;
}

/// Keeps the words alive for an ArgReader over the first line of `text` (file "in.test").
struct Line {
  std::vector<Word> words;
  ArgReader args;
  explicit Line(const std::string& text)
      : words(lex(text).at(0)), args(words.at(0), {words.begin() + 1, words.end()}) {}
};

/// Words shown as "[a] [b] [\"c d\"]".
inline std::string show(const std::vector<Word>& words) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s += ' ';
    s += w.quoted ? "[\"" + w.text + "\"]" : "[" + w.text + "]";
  }
  return s;
}

}  // namespace servodem::script::testing
