// Formulas: the contexts without a simulation, the generator of random() and normal(), and the
// tree's lifetime and printing. Parsing is in expression_parse.cpp, evaluation in
// expression_eval.cpp, the tree they share in expression_tree.h.

#include "script/expression.h"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "script/expression_tree.h"
#include "util/error.h"

namespace servodem::script {

// ---------------------------------------------------------------------------------------------
// Contexts without a simulation or variables.

namespace {
[[noreturn]] void no_simulation(const SourceSpan& where, std::string_view what) {
  script_error(where, fmt::format("{} needs a simulation, and none exists yet", what));
}
}  // namespace

std::optional<double> NoSimulationContext::thermo_keyword(std::string_view, const SourceSpan&) {
  return std::nullopt;
}
double NoSimulationContext::compute_value(std::string_view id, int, const SourceSpan& where) {
  no_simulation(where, fmt::format("compute reference 'c_{}'", id));
}
double NoSimulationContext::fix_value(std::string_view id, int, const SourceSpan& where) {
  no_simulation(where, fmt::format("fix reference 'f_{}'", id));
}
double NoSimulationContext::atom_value_by_id(std::string_view field, long long id,
                                             const SourceSpan& where) {
  no_simulation(where, fmt::format("particle value '{}[{}]'", field, id));
}
int NoSimulationContext::resolve_atom_field(std::string_view, const SourceSpan&) { return -1; }
int NoSimulationContext::resolve_atom_compute(std::string_view id, int, const SourceSpan& where) {
  no_simulation(where, fmt::format("compute reference 'c_{}'", id));
}
int NoSimulationContext::resolve_atom_fix(std::string_view id, int, const SourceSpan& where) {
  no_simulation(where, fmt::format("fix reference 'f_{}'", id));
}
double NoSimulationContext::atom_value(int, std::size_t) { return 0.0; }
double NoSimulationContext::group_value(const GroupQuery& query, const SourceSpan& where) {
  script_error(where, fmt::format("'{}()' reads particles: no simulation box yet", query.function));
}

double NoSimulationContext::ramp_fraction(const SourceSpan& where) {
  script_error(where, "ramp() can only be used during a run");
}

double NoVariables::variable_value(std::string_view name, const SourceSpan& where) {
  script_error(where, fmt::format("unknown variable '{}'", name));
}
void NoVariables::atom_values(std::string_view name, const SourceSpan& where,
                              std::vector<double>&) {
  script_error(where, fmt::format("unknown variable '{}'", name));
}

// ---------------------------------------------------------------------------------------------
// The deterministic generator.

FormulaRandom::FormulaRandom(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) {
    x += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    s = z ^ (z >> 31);
  }
}

std::uint64_t FormulaRandom::next() {
  auto rotl = [](std::uint64_t v, int k) { return (v << k) | (v >> (64 - k)); };
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double FormulaRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double FormulaRandom::normal() {
  // Box–Muller; 1 - u keeps the logarithm finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// ---------------------------------------------------------------------------------------------
// The canonical form (to_string).

namespace formula {
namespace {

const char* op_text(BinOp op) {
  switch (op) {
    case BinOp::add:
      return "+";
    case BinOp::sub:
      return "-";
    case BinOp::mul:
      return "*";
    case BinOp::div:
      return "/";
    case BinOp::mod:
      return "%";
    case BinOp::pow:
      return "^";
    case BinOp::lt:
      return "<";
    case BinOp::le:
      return "<=";
    case BinOp::gt:
      return ">";
    case BinOp::ge:
      return ">=";
    case BinOp::eq:
      return "==";
    case BinOp::ne:
      return "!=";
    case BinOp::land:
      return "&&";
    case BinOp::lor:
      return "||";
  }
  return "?";
}

void write_node(const Expression::Tree& t, int i, std::string& out) {
  const Node& n = t.nodes[static_cast<std::size_t>(i)];
  switch (n.kind) {
    case NodeKind::number:
      out += n.name;
      return;
    case NodeKind::negate:
    case NodeKind::logical_not:
      out += n.kind == NodeKind::negate ? "(-" : "(!";
      write_node(t, n.args[0], out);
      out += ')';
      return;
    case NodeKind::binary:
      out += '(';
      write_node(t, n.args[0], out);
      out += op_text(n.op);
      write_node(t, n.args[1], out);
      out += ')';
      return;
    case NodeKind::function:
      out += n.name;
      out += '(';
      for (int k = 0; k < n.nargs; ++k) {
        if (k) out += ',';
        write_node(t, n.args[static_cast<std::size_t>(k)], out);
      }
      out += ')';
      return;
    case NodeKind::thermo:
      out += n.name;
      return;
    case NodeKind::compute:
    case NodeKind::fix:
      out += n.kind == NodeKind::compute ? "c_" : "f_";
      out += n.name;
      if (n.index) out += fmt::format("[{}]", n.index);
      return;
    case NodeKind::atom_by_id:
      out += fmt::format("{}[{}]", n.name, n.index);
      return;
    case NodeKind::variable:
      out += "v_" + n.name;
      return;
    case NodeKind::group:
      out += n.name + "(" + n.group.group;
      if (!n.group.detail.empty()) out += "," + n.group.detail;
      if (!n.group.region.empty()) out += "," + n.group.region;
      out += ")";
      return;
  }
}

}  // namespace
}  // namespace formula

Expression::Expression() : tree_(std::make_unique<Tree>()) {}
Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

FormulaKind Expression::kind() const { return tree_->kind; }
const std::string& Expression::text() const { return tree_->text; }

std::string Expression::to_string() const {
  std::string out;
  formula::write_node(*tree_, tree_->root, out);
  return out;
}

}  // namespace servodem::script
