#include "script/expression.h"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>

#include "util/error.h"
#include "util/strings.h"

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
// The tree.

namespace {

enum class NodeKind {
  number,
  negate,
  logical_not,
  binary,
  function,
  thermo,      // bare name: thermo keyword (or, in atom formulas, a per-particle field)
  compute,     // c_ID, c_ID[i]
  fix,         // f_ID, f_ID[i]
  atom_by_id,  // x[5]
  variable,    // v_name
  group,       // count(all), xcm(bed,z), bound(all,zmax,top)
};

enum class BinOp { add, sub, mul, div, mod, pow, lt, le, gt, ge, eq, ne, land, lor };

enum class Func {
  sqrt_,
  exp_,
  ln_,
  log_,
  abs_,
  sin_,
  cos_,
  tan_,
  asin_,
  acos_,
  atan_,
  atan2_,
  ceil_,
  floor_,
  round_,
  random_,
  normal_,
  ramp_
};

struct FuncInfo {
  const char* name;
  Func func;
  int arity;
};

constexpr std::array<FuncInfo, 18> functions{{
    {"sqrt", Func::sqrt_, 1},
    {"exp", Func::exp_, 1},
    {"ln", Func::ln_, 1},
    {"log", Func::log_, 1},
    {"abs", Func::abs_, 1},
    {"sin", Func::sin_, 1},
    {"cos", Func::cos_, 1},
    {"tan", Func::tan_, 1},
    {"asin", Func::asin_, 1},
    {"acos", Func::acos_, 1},
    {"atan", Func::atan_, 1},
    {"atan2", Func::atan2_, 2},
    {"ceil", Func::ceil_, 1},
    {"floor", Func::floor_, 1},
    {"round", Func::round_, 1},
    {"random", Func::random_, 3},
    {"normal", Func::normal_, 3},
    {"ramp", Func::ramp_, 2},
}};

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

struct Node {
  NodeKind kind = NodeKind::number;
  BinOp op = BinOp::add;
  Func func = Func::sqrt_;
  std::array<int, 3> args{-1, -1, -1};
  int nargs = 0;
  double value = 0.0;
  std::string name;     // keyword, ID, field or variable name
  long long index = 0;  // c_/f_ vector index (0 = scalar) or particle id
  SourceSpan span;
  GroupQuery group;                       // NodeKind::group
  std::unique_ptr<FormulaRandom> random;  // random()/normal(): created on first use
  // Atom-style binding, refreshed on each evaluate_atoms.
  bool per_atom = false;
  int handle = -1;
  std::vector<double> values;
};

}  // namespace

struct Expression::Tree {
  FormulaKind kind = FormulaKind::equal;
  std::string text;
  std::vector<Node> nodes;
  int root = -1;
  std::size_t random_counter = 0;
};

namespace {

// ---------------------------------------------------------------------------------------------
// Tokens and the parser (precedence climbing; every binary level is left-associative).

enum class Tok { number, name, op, lparen, rparen, lbracket, rbracket, comma, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;
  std::size_t begin = 0, end = 0;
};

// Evaluation recurses over the tree and parsing over the nesting: both are bounded so a
// formula (a 1 MB line, a fuzzer's input) can never overflow the stack.
constexpr int max_nesting = 200;      // parentheses, unary operators and function calls
constexpr int max_tree_depth = 2000;  // operators applied one after the other (ASan frames too)

class Parser {
 public:
  Parser(const LogicalLine& line, Expression::Tree& tree) : line_(line), tree_(tree) {}

  int parse() {
    advance();
    if (tok_.kind == Tok::end) error_here("empty formula");
    const int root = parse_level(0);
    if (tok_.kind != Tok::end) {
      if (tok_.kind == Tok::rparen) error_here("unexpected ')' in formula: no '(' to close");
      error_here(fmt::format("unexpected '{}' in formula", tok_.text));
    }
    return root;
  }

 private:
  const LogicalLine& line_;
  Expression::Tree& tree_;
  std::size_t pos_ = 0;
  Token tok_;
  std::size_t last_end_ = 0;  // end of the last consumed token (tok_ is one ahead)
  int nesting_ = 0;
  std::vector<int> depth_;  // per node: the longest path to a leaf

  // Counts one level of parentheses, unary operator or function call while it is parsed.
  class Nest {
   public:
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.nesting_ > max_nesting)
        p_.error_here(
            fmt::format("formula nested too deeply (more than {} levels of "
                        "parentheses, signs and function calls)",
                        max_nesting));
    }
    ~Nest() { --p_.nesting_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser& p_;
  };

  SourceSpan span_of(std::size_t begin, std::size_t end) const {
    if (line_.origins.empty()) return line_.end_span();
    if (begin >= line_.text.size()) return line_.end_span();
    return line_.span(begin, end);
  }
  SourceSpan tok_span() const { return span_of(tok_.begin, tok_.end); }
  [[noreturn]] void error_here(const std::string& message) const {
    script_error(tok_span(), message);
  }

  void advance() {
    last_end_ = tok_.end;
    const std::string& t = line_.text;
    while (pos_ < t.size() && (t[pos_] == ' ' || t[pos_] == '\t' || t[pos_] == '\n')) ++pos_;
    tok_ = Token{};
    tok_.begin = pos_;
    if (pos_ >= t.size()) {
      tok_.kind = Tok::end;
      tok_.end = pos_;
      return;
    }
    const char c = t[pos_];
    auto single = [&](Tok k) {
      tok_.kind = k;
      tok_.text = std::string(1, c);
      tok_.end = ++pos_;
    };
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t e = pos_;
      while (e < t.size() && (std::isdigit(static_cast<unsigned char>(t[e])) || t[e] == '.')) ++e;
      if (e < t.size() && (t[e] == 'e' || t[e] == 'E')) {
        std::size_t f = e + 1;
        if (f < t.size() && (t[f] == '+' || t[f] == '-')) ++f;
        if (f < t.size() && std::isdigit(static_cast<unsigned char>(t[f]))) {
          e = f;
          while (e < t.size() && std::isdigit(static_cast<unsigned char>(t[e]))) ++e;
        }
      }
      tok_.kind = Tok::number;
      tok_.text = t.substr(pos_, e - pos_);
      tok_.end = pos_ = e;
      return;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t e = pos_;
      while (e < t.size() && (std::isalnum(static_cast<unsigned char>(t[e])) || t[e] == '_')) ++e;
      tok_.kind = Tok::name;
      tok_.text = t.substr(pos_, e - pos_);
      tok_.end = pos_ = e;
      return;
    }
    switch (c) {
      case '(':
        return single(Tok::lparen);
      case ')':
        return single(Tok::rparen);
      case '[':
        return single(Tok::lbracket);
      case ']':
        return single(Tok::rbracket);
      case ',':
        return single(Tok::comma);
      default:
        break;
    }
    static const char* two[] = {"<=", ">=", "==", "!=", "&&", "||"};
    for (const char* op : two) {
      if (t.compare(pos_, 2, op) == 0) {
        tok_.kind = Tok::op;
        tok_.text = op;
        tok_.end = pos_ += 2;
        return;
      }
    }
    if (std::string_view("+-*/%^<>!").find(c) != std::string_view::npos) return single(Tok::op);
    tok_.text = std::string(1, c);
    tok_.end = pos_ + 1;
    if (c == '&' || c == '|' || c == '=')
      error_here(fmt::format("unknown operator '{}' in formula (use '{}{}')", c, c, c));
    error_here(fmt::format("unexpected character '{}' in formula", c));
  }

  int add(Node n) {
    int depth = 1;
    for (int k = 0; k < n.nargs; ++k)
      depth = std::max(depth,
                       1 + depth_[static_cast<std::size_t>(n.args[static_cast<std::size_t>(k)])]);
    if (depth > max_tree_depth)
      script_error(n.span,
                   fmt::format("formula too long: more than {} operations in a chain; split "
                               "it over several variables",
                               max_tree_depth));
    depth_.push_back(depth);
    tree_.nodes.push_back(std::move(n));
    return static_cast<int>(tree_.nodes.size()) - 1;
  }

  // Levels, lowest precedence first.
  static constexpr int kLevels = 7;
  static bool op_at_level(const std::string& op, int level, BinOp& out) {
    static const struct {
      const char* text;
      BinOp op;
      int level;
    } table[] = {
        {"||", BinOp::lor, 0}, {"&&", BinOp::land, 1}, {"==", BinOp::eq, 2}, {"!=", BinOp::ne, 2},
        {"<", BinOp::lt, 3},   {"<=", BinOp::le, 3},   {">", BinOp::gt, 3},  {">=", BinOp::ge, 3},
        {"+", BinOp::add, 4},  {"-", BinOp::sub, 4},   {"*", BinOp::mul, 5}, {"/", BinOp::div, 5},
        {"%", BinOp::mod, 5},  {"^", BinOp::pow, 6},
    };
    for (const auto& e : table) {
      if (e.level == level && op == e.text) {
        out = e.op;
        return true;
      }
    }
    return false;
  }

  int parse_level(int level) {
    if (level == kLevels) return parse_unary();
    int left = parse_level(level + 1);
    BinOp op;
    while (tok_.kind == Tok::op && op_at_level(tok_.text, level, op)) {
      Node n;
      n.kind = NodeKind::binary;
      n.op = op;
      n.span = tok_span();
      advance();
      const int right = parse_level(level + 1);
      n.args = {left, right, -1};
      n.nargs = 2;
      left = add(std::move(n));
    }
    return left;
  }

  int parse_unary() {
    if (tok_.kind == Tok::op && (tok_.text == "-" || tok_.text == "!" || tok_.text == "+")) {
      const Nest nest(*this);
      const std::string op = tok_.text;
      const SourceSpan span = tok_span();
      advance();
      const int operand = parse_unary();
      if (op == "+") return operand;
      Node n;
      n.kind = op == "-" ? NodeKind::negate : NodeKind::logical_not;
      n.span = span;
      n.args = {operand, -1, -1};
      n.nargs = 1;
      return add(std::move(n));
    }
    return parse_primary();
  }

  long long parse_index(const std::string& what) {
    // Called with tok_ at '['.
    advance();
    if (tok_.kind != Tok::number)
      error_here(fmt::format("expected an integer index in '{}[…]'", what));
    const auto value = parse_integer(tok_.text);
    if (!value)
      error_here(fmt::format("expected an integer index in '{}[…]', got '{}'", what, tok_.text));
    advance();
    if (tok_.kind != Tok::rbracket)
      error_here(fmt::format("missing ']' after the index of '{}'", what));
    advance();
    return *value;
  }

  int parse_primary() {
    if (tok_.kind == Tok::number) {
      const auto value = parse_double(tok_.text);
      if (!value) error_here(fmt::format("bad number '{}' in formula", tok_.text));
      Node n;
      n.kind = NodeKind::number;
      n.value = *value;
      n.name = tok_.text;
      n.span = tok_span();
      advance();
      return add(std::move(n));
    }
    if (tok_.kind == Tok::lparen) {
      const Nest nest(*this);
      const SourceSpan open = tok_span();
      advance();
      const int inner = parse_level(0);
      if (tok_.kind != Tok::rparen) {
        if (tok_.kind == Tok::end) script_error(open, "missing ')' to close this '('");
        error_here(fmt::format("expected ')' in formula, got '{}'", tok_.text));
      }
      advance();
      return inner;
    }
    if (tok_.kind == Tok::name) return parse_name();
    if (tok_.kind == Tok::end)
      error_here("unexpected end of formula: expected a number, a name or '('");
    error_here(
        fmt::format("unexpected '{}' in formula: expected a number, a name or '('", tok_.text));
  }

  int parse_name() {
    const std::string name = tok_.text;
    const std::size_t begin = tok_.begin;
    advance();
    Node n;
    if (tok_.kind == Tok::lparen) return parse_function(name, begin);
    auto prefixed = [&](const char* p) { return name.size() > 2 && name.compare(0, 2, p) == 0; };
    if (name == "PI") {
      n.kind = NodeKind::number;
      n.value = std::numbers::pi;
      n.name = name;
    } else if (prefixed("v_")) {
      n.kind = NodeKind::variable;
      n.name = name.substr(2);
    } else if (prefixed("c_") || prefixed("f_")) {
      n.kind = name[0] == 'c' ? NodeKind::compute : NodeKind::fix;
      n.name = name.substr(2);
      if (tok_.kind == Tok::lbracket) {
        n.index = parse_index(name);
        if (n.index < 1)
          script_error(span_of(begin, pos_), fmt::format("index of '{}' must be 1 or more", name));
        if (tok_.kind == Tok::lbracket)
          error_here(fmt::format("'{}[i][j]' (array elements) is not supported", name));
      }
    } else if (tok_.kind == Tok::lbracket) {
      n.kind = NodeKind::atom_by_id;
      n.name = name;
      n.index = parse_index(name);
    } else {
      n.kind = NodeKind::thermo;
      n.name = name;
    }
    n.span = span_of(begin, last_end_);
    return add(std::move(n));
  }

  // After an argument of `name(`: true past a ',' (another argument follows), false at the
  // closing ')', else an error.
  bool next_argument(const std::string& name, const SourceSpan& name_span) {
    if (tok_.kind == Tok::comma) {
      advance();
      return true;
    }
    if (tok_.kind == Tok::rparen) return false;
    if (tok_.kind == Tok::end)
      script_error(name_span, fmt::format("missing ')' to close '{}('", name));
    error_here(
        fmt::format("expected ',' or ')' in the arguments of '{}', got '{}'", name, tok_.text));
  }

  // count(g), mass(g), ke(g), xcm(g,dim), vcm(g,dim), fcm(g,dim), bound(g,xmin…), each with
  // an optional region: the arguments are names, not formulas.
  int parse_group_function(const std::string& name, std::size_t begin) {
    const SourceSpan name_span = span_of(begin, begin + name.size());
    const bool with_detail = name == "xcm" || name == "vcm" || name == "fcm" || name == "bound";
    Node n;
    n.kind = NodeKind::group;
    n.name = name;
    n.group.function = name;
    advance();  // past '('
    std::vector<std::string> words;
    while (true) {
      if (tok_.kind != Tok::name)
        error_here(fmt::format("expected a {} in '{}(', got '{}'",
                               words.empty() ? "group name" : "name", name, tok_.text));
      words.push_back(tok_.text);
      advance();
      if (!next_argument(name, name_span)) break;
    }
    const std::size_t close_end = tok_.end;
    advance();
    n.span = span_of(begin, close_end);
    const std::size_t fixed = with_detail ? 2 : 1;
    if (words.size() < fixed || words.size() > fixed + 1)
      script_error(n.span,
                   fmt::format("'{}' takes {}, got {} argument{}", name,
                               with_detail ? (name == "bound" ? "a group, xmin|xmax|ymin|ymax|zmin|"
                                                                "zmax and an optional region"
                                                              : "a group, x|y|z and an optional "
                                                                "region")
                                           : "a group and an optional region",
                               words.size(), words.size() == 1 ? "" : "s"));
    n.group.group = words[0];
    if (with_detail) {
      n.group.detail = words[1];
      const std::vector<std::string> allowed =
          name == "bound" ? std::vector<std::string>{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}
                          : std::vector<std::string>{"x", "y", "z"};
      if (std::find(allowed.begin(), allowed.end(), words[1]) == allowed.end())
        script_error(n.span, fmt::format("'{}' needs {} as its second argument, got '{}'", name,
                                         name == "bound" ? "xmin, xmax, ymin, ymax, zmin or zmax"
                                                         : "x, y or z",
                                         words[1]));
    }
    if (words.size() == fixed + 1) n.group.region = words[fixed];
    return add(std::move(n));
  }

  int parse_function(const std::string& name, std::size_t begin) {
    const SourceSpan name_span = span_of(begin, begin + name.size());
    static const char* const group_functions[] = {"count", "mass", "ke",   "xcm",
                                                  "vcm",   "fcm",  "bound"};
    for (const char* g : group_functions)
      if (name == g) return parse_group_function(name, begin);
    for (const char* g : {"charge", "gyration", "angmom", "torque", "inertia", "omega"})
      if (name == g)
        script_error(name_span,
                     fmt::format("the group function '{}()' is not supported; count, mass, ke, "
                                 "xcm, vcm, fcm and bound are",
                                 name));
    const FuncInfo* info = nullptr;
    for (const auto& f : functions)
      if (name == f.name) info = &f;
    if (!info) {
      std::vector<std::string> names;
      for (const auto& f : functions) names.emplace_back(f.name);
      script_error(name_span,
                   fmt::format("unknown function '{}'{}", name, did_you_mean(name, names)));
    }
    const Nest nest(*this);
    Node n;
    n.kind = NodeKind::function;
    n.func = info->func;
    n.name = name;
    advance();  // past '('
    int count = 0;
    if (tok_.kind != Tok::rparen) {
      while (true) {
        const int arg = parse_level(0);
        if (count < 3) n.args[static_cast<std::size_t>(count)] = arg;
        ++count;
        if (!next_argument(name, name_span)) break;
      }
    }
    const std::size_t close_end = tok_.end;
    advance();
    n.span = span_of(begin, close_end);
    if (count != info->arity)
      script_error(n.span, fmt::format("'{}' takes {} argument{}, got {}", name, info->arity,
                                       info->arity == 1 ? "" : "s", count));
    n.nargs = count;
    return add(std::move(n));
  }
};

// ---------------------------------------------------------------------------------------------
// Evaluation.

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
    script_error(n.span, fmt::format("unknown thermo keyword '{}' in formula", n.name));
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

Expression::Expression() : tree_(std::make_unique<Tree>()) {}
Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

Expression Expression::parse(const LogicalLine& text, FormulaKind kind) {
  Expression e;
  e.tree_->kind = kind;
  e.tree_->text = text.text;
  Parser parser(text, *e.tree_);
  e.tree_->root = parser.parse();
  return e;
}

Expression Expression::parse(std::string_view text, const SourceSpan& where, FormulaKind kind) {
  LogicalLine line;
  line.file = where.file;
  line.first_line = line.last_line = where.line;
  line.text = std::string(text);
  line.origins.assign(text.size(),
                      CharOrigin{where.line, where.column, where.length, where.origin});
  return parse(line, kind);
}

FormulaKind Expression::kind() const { return tree_->kind; }
const std::string& Expression::text() const { return tree_->text; }

namespace {
SourceSpan root_span(const Expression::Tree& t) {
  return t.root >= 0 ? t.nodes[static_cast<std::size_t>(t.root)].span : SourceSpan{};
}
}  // namespace

double Expression::evaluate(ExpressionContext& context, VariableResolver& variables) {
  const DepthGuard guard(cost_of_a_formula, root_span(*tree_));
  Evaluator ev(*tree_, context, variables);
  return ev.eval(tree_->root);
}

void Expression::evaluate_atoms(ExpressionContext& context, VariableResolver& variables,
                                std::vector<double>& out) {
  const DepthGuard guard(cost_of_a_formula, root_span(*tree_));
  Evaluator ev(*tree_, context, variables);
  const std::size_t n = context.atom_count();
  ev.set_atom_count(n);
  ev.bind(tree_->root);
  out.resize(n);
  for (std::size_t p = 0; p < n; ++p) out[p] = ev.at(tree_->root, p);
}

std::string Expression::to_string() const {
  std::string out;
  write_node(*tree_, tree_->root, out);
  return out;
}

}  // namespace servodem::script
