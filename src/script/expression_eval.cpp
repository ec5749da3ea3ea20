// Formulas, part 2: evaluation, equal-style (once) and atom-style (per particle), and the
// operators and functions a formula applies.

#include <fmt/format.h>
#include <cmath>
#include <cstdint>
#include <memory>

#include "script/expression.h"
#include "script/expression_tree.h"
#include "script/reference.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::script {

double ExpressionContext::fix_array_value(std::string_view id, int, int, const SourceSpan& where) {
  script_error(where, fmt::format("'f_{}[i][j]' (array elements) is not supported", id));
}

namespace formula {
namespace {

// Recursion left for evaluation, shared by nested formulas (a v_name evaluates its own): a
// chain of variables each referring to the next must end in an error, not a stack overflow.
constexpr int evaluation_budget = 20000;
constexpr int cost_of_a_formula = 16;  // the frames between one formula and the next
thread_local int evaluation_depth = 0;

class DepthGuard {
 public:
  DepthGuard(int cost, const SourceSpan& where) : cost_(cost) {
    evaluation_depth += cost_;
    if (evaluation_depth > evaluation_budget) {
      evaluation_depth -= cost_;
      script_error(where, "formulas nested too deeply (variables referring to variables?)");
    }
  }
  ~DepthGuard() { evaluation_depth -= cost_; }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;

 private:
  int cost_;
};

class Evaluator {
 public:
  Evaluator(Expression::Tree& tree, ExpressionContext& context, VariableResolver& variables)
      : t_(tree), ctx_(context), vars_(variables) {}

  double eval(int i) {
    Node& n = t_.nodes[static_cast<std::size_t>(i)];
    const DepthGuard guard(1, n.span);
    switch (n.kind) {
      case NodeKind::number:
        return n.value;
      case NodeKind::negate:
        return -eval(n.args[0]);
      case NodeKind::logical_not:
        return eval(n.args[0]) == 0.0 ? 1.0 : 0.0;
      case NodeKind::binary: {
        // Left operand first, as LIGGGHTS: function arguments have no order in C++, and
        // compilers differ (the first error must not depend on the compiler).
        const double left = eval(n.args[0]);
        return binary(n, left, eval(n.args[1]));
      }
      case NodeKind::function:
        return function(n, [&](int k) { return eval(n.args[static_cast<std::size_t>(k)]); });
      case NodeKind::thermo:
        return thermo(n);
      case NodeKind::compute:
        return ctx_.compute_value(n.name, static_cast<int>(n.index), n.span);
      case NodeKind::fix:
        if (n.index2 > 0)
          return ctx_.fix_array_value(n.name, static_cast<int>(n.index), static_cast<int>(n.index2),
                                      n.span);
        return ctx_.fix_value(n.name, static_cast<int>(n.index), n.span);
      case NodeKind::atom_by_id:
        return ctx_.atom_value_by_id(n.name, n.index, n.span);
      case NodeKind::variable:
        return vars_.variable_value(n.name, n.span);
      case NodeKind::group:
        return ctx_.group_value(n.group, n.span);
    }
    return 0.0;
  }

  // Atom-style: decide per node whether it varies per particle, evaluating the rest once.
  void bind(int i) {
    Node& n = t_.nodes[static_cast<std::size_t>(i)];
    const DepthGuard guard(1, n.span);
    n.per_atom = false;
    n.handle = -1;
    for (int k = 0; k < n.nargs; ++k) {
      bind(n.args[static_cast<std::size_t>(k)]);
      if (t_.nodes[static_cast<std::size_t>(n.args[static_cast<std::size_t>(k)])].per_atom)
        n.per_atom = true;
    }
    switch (n.kind) {
      case NodeKind::thermo:
        n.handle = ctx_.resolve_atom_field(n.name, n.span);
        if (n.handle >= 0) {
          copy_atom_values(n);
          return;
        }
        break;
      case NodeKind::compute:
      case NodeKind::fix:
        n.handle = n.kind == NodeKind::compute
                       ? ctx_.resolve_atom_compute(n.name, static_cast<int>(n.index), n.span)
                       : ctx_.resolve_atom_fix(n.name, static_cast<int>(n.index), n.span);
        if (n.handle >= 0) {
          copy_atom_values(n);
          return;
        }
        break;
      case NodeKind::variable:
        if (vars_.is_atom_variable(n.name)) {
          vars_.atom_values(n.name, n.span, n.values);
          n.per_atom = true;
          return;
        }
        break;
      case NodeKind::function:
        // Each particle draws its own random number, as in LIGGGHTS.
        if (n.func == Func::random_ || n.func == Func::normal_) n.per_atom = true;
        break;
      default:
        break;
    }
    if (!n.per_atom) n.value = eval_bound(i);
  }

  double at(int i, std::size_t p) {
    Node& n = t_.nodes[static_cast<std::size_t>(i)];
    if (!n.per_atom) return n.value;
    switch (n.kind) {
      case NodeKind::negate:
        return -at(n.args[0], p);
      case NodeKind::logical_not:
        return at(n.args[0], p) == 0.0 ? 1.0 : 0.0;
      case NodeKind::binary:
        return binary(n, at(n.args[0], p), at(n.args[1], p));
      case NodeKind::function:
        return function(n, [&](int k) { return at(n.args[static_cast<std::size_t>(k)], p); });
      default:
        return p < n.values.size() ? n.values[p] : 0.0;
    }
  }

  /// Particles of this evaluation (context.atom_count(), taken before bind()).
  void set_atom_count(std::size_t count) { count_ = count; }

 private:
  // The context's handles only live until the next atom-style evaluation starts, and binding
  // a nested atom variable starts one: take the values now.
  void copy_atom_values(Node& n) {
    n.per_atom = true;
    n.values.resize(count_);
    for (std::size_t p = 0; p < count_; ++p) n.values[p] = ctx_.atom_value(n.handle, p);
  }

  std::size_t count_ = 0;
  Expression::Tree& t_;
  ExpressionContext& ctx_;
  VariableResolver& vars_;

  // A node whose children are bound: combine their values (already in child.value).
  double eval_bound(int i) {
    Node& n = t_.nodes[static_cast<std::size_t>(i)];
    auto child = [&](int k) {
      return t_.nodes[static_cast<std::size_t>(n.args[static_cast<std::size_t>(k)])].value;
    };
    switch (n.kind) {
      case NodeKind::negate:
        return -child(0);
      case NodeKind::logical_not:
        return child(0) == 0.0 ? 1.0 : 0.0;
      case NodeKind::binary:
        return binary(n, child(0), child(1));
      case NodeKind::function:
        return function(n, child);
      default:
        return eval(i);
    }
  }

  double thermo(const Node& n) {
    if (auto v = ctx_.thermo_keyword(n.name, n.span)) return *v;
    if (t_.kind == FormulaKind::atom)
      script_error(n.span, fmt::format("unknown particle field or thermo keyword '{}'", n.name));
    script_error(n.span, fmt::format("unknown thermo keyword '{}' in formula{}", n.name,
                                     missing_thermo_keyword_hint(n.name)));
  }

  static double binary(const Node& n, double a, double b) {
    switch (n.op) {
      case BinOp::add:
        return a + b;
      case BinOp::sub:
        return a - b;
      case BinOp::mul:
        return a * b;
      case BinOp::div:
        if (b == 0.0) script_error(n.span, "division by zero");
        return a / b;
      case BinOp::mod:
        if (b == 0.0) script_error(n.span, "modulo by zero");
        return std::fmod(a, b);
      case BinOp::pow:
        if (b == 0.0) return 1.0;  // LIGGGHTS stops with an error here; see grammar/expressions.md
        if (a < 0.0 && b != std::floor(b))
          script_error(n.span, fmt::format("negative number {} raised to the non-integer power {}",
                                           format_g(a, 15), format_g(b, 15)));
        return std::pow(a, b);
      case BinOp::lt:
        return a < b ? 1.0 : 0.0;
      case BinOp::le:
        return a <= b ? 1.0 : 0.0;
      case BinOp::gt:
        return a > b ? 1.0 : 0.0;
      case BinOp::ge:
        return a >= b ? 1.0 : 0.0;
      case BinOp::eq:
        return a == b ? 1.0 : 0.0;
      case BinOp::ne:
        return a != b ? 1.0 : 0.0;
      case BinOp::land:
        return (a != 0.0 && b != 0.0) ? 1.0 : 0.0;
      case BinOp::lor:
        return (a != 0.0 || b != 0.0) ? 1.0 : 0.0;
    }
    return 0.0;
  }

  template <typename Arg>
  double function(Node& n, Arg&& arg) {
    const double a = arg(0);
    auto domain = [&](const char* what) {
      script_error(n.span, fmt::format("{} ({})", what, format_g(a, 15)));
    };
    switch (n.func) {
      case Func::sqrt_:
        if (a < 0.0) domain("square root of a negative number");
        return std::sqrt(a);
      case Func::exp_:
        return std::exp(a);
      case Func::ln_:
        if (a <= 0.0) domain("logarithm of a non-positive number");
        return std::log(a);
      case Func::log_:
        if (a <= 0.0) domain("logarithm of a non-positive number");
        return std::log10(a);
      case Func::abs_:
        return std::fabs(a);
      case Func::sin_:
        return std::sin(a);
      case Func::cos_:
        return std::cos(a);
      case Func::tan_:
        return std::tan(a);
      case Func::asin_:
        if (a < -1.0 || a > 1.0) domain("asin of a number outside [-1, 1]");
        return std::asin(a);
      case Func::acos_:
        if (a < -1.0 || a > 1.0) domain("acos of a number outside [-1, 1]");
        return std::acos(a);
      case Func::atan_:
        return std::atan(a);
      case Func::atan2_:
        return std::atan2(a, arg(1));
      case Func::ceil_:
        return std::ceil(a);
      case Func::floor_:
        return std::floor(a);
      case Func::round_:
        return (a - std::floor(a)) < 0.5 ? std::floor(a) : std::ceil(a);
      case Func::random_:
      case Func::normal_: {
        const double b = arg(1);
        const double seed = arg(2);
        if (!(seed > 0.0) || seed != std::floor(seed))
          script_error(n.span, fmt::format("the seed of {}() must be a positive integer, got {}",
                                           n.name, format_g(seed, 15)));
        if (!n.random) n.random = std::make_unique<FormulaRandom>(static_cast<std::uint64_t>(seed));
        if (n.func == Func::random_) return a + (b - a) * n.random->uniform();
        if (b < 0.0)
          script_error(
              n.span, fmt::format("the standard deviation of normal() must not be negative, got {}",
                                  format_g(b, 15)));
        return a + b * n.random->normal();
      }
      case Func::ramp_: {
        const double b = arg(1);
        return a + (b - a) * ctx_.ramp_fraction(n.span);
      }
    }
    return 0.0;
  }
};

SourceSpan root_span(const Expression::Tree& t) {
  return t.root >= 0 ? t.nodes[static_cast<std::size_t>(t.root)].span : SourceSpan{};
}

}  // namespace
}  // namespace formula

double Expression::evaluate(ExpressionContext& context, VariableResolver& variables) {
  const formula::DepthGuard guard(formula::cost_of_a_formula, formula::root_span(*tree_));
  formula::Evaluator ev(*tree_, context, variables);
  return ev.eval(tree_->root);
}

void Expression::evaluate_atoms(ExpressionContext& context, VariableResolver& variables,
                                std::vector<double>& out) {
  const formula::DepthGuard guard(formula::cost_of_a_formula, formula::root_span(*tree_));
  formula::Evaluator ev(*tree_, context, variables);
  const std::size_t n = context.atom_count();
  ev.set_atom_count(n);
  ev.bind(tree_->root);
  out.resize(n);
  for (std::size_t p = 0; p < n; ++p) out[p] = ev.at(tree_->root, p);
}

}  // namespace servodem::script
