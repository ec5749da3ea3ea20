// Formulas, part 1: the tokens and the parser (precedence climbing) that build the tree.

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <numbers>

#include "script/expression.h"
#include "script/expression_tree.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::script {

namespace formula {
namespace {

// The functions a formula may call, with their number of arguments.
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
        if (tok_.kind == Tok::lbracket) {
          // f_ID[i][j]: an element of a fix's global array (a property/global matrix).
          if (name[0] != 'f')
            error_here(fmt::format("'{}[i][j]' (array elements) is not supported", name));
          n.index2 = parse_index(name);
          if (n.index2 < 1)
            script_error(span_of(begin, pos_),
                         fmt::format("column index of '{}' must be 1 or more", name));
        }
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

}  // namespace
}  // namespace formula

Expression Expression::parse(const LogicalLine& text, FormulaKind kind) {
  Expression e;
  e.tree_->kind = kind;
  e.tree_->text = text.text;
  formula::Parser parser(text, *e.tree_);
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

}  // namespace servodem::script
