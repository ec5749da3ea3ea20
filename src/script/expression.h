#pragma once
// Equal-style and atom-style formulas (grammar/expressions.md): parsed once into a flat tree
// that keeps a span for every node, evaluated many times through abstract contexts, so this
// layer needs no simulation.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script/lexer.h"
#include "util/source.h"

namespace servodem::script {

/// A group function of a formula: count(g), mass(g), ke(g), xcm(g,dim), vcm(g,dim),
/// fcm(g,dim), bound(g,xmin|xmax|…), each with an optional region as last argument.
struct GroupQuery {
  std::string function;  ///< count, mass, ke, xcm, vcm, fcm or bound
  std::string group;
  std::string detail;  ///< x|y|z for xcm/vcm/fcm; xmin … zmax for bound; else ""
  std::string region;  ///< "" = no region
};

/// The simulation as formulas see it. The interpreter layer implements it; every method may
/// throw a servodem::Error (use the span given) when the name is unknown or not available.
class ExpressionContext {
 public:
  virtual ~ExpressionContext() = default;
  /// A thermo keyword (step, time, atoms, ke, …) in its output units, or nullopt if the name
  /// is not a thermo keyword.
  virtual std::optional<double> thermo_keyword(std::string_view name, const SourceSpan& where) = 0;
  /// A global compute value: index 0 = the scalar, else the 1-based vector element.
  virtual double compute_value(std::string_view id, int index, const SourceSpan& where) = 0;
  /// A global fix value: index 0 = the scalar, else the 1-based vector element.
  virtual double fix_value(std::string_view id, int index, const SourceSpan& where) = 0;
  /// An element of a fix's global array, f_ID[row][column] (1-based); by default an error
  /// saying that array elements are not supported.
  virtual double fix_array_value(std::string_view id, int row, int column, const SourceSpan& where);
  /// A per-particle field (x, vx, fz, radius, mass, type, …) of the particle with this id.
  virtual double atom_value_by_id(std::string_view field, long long id,
                                  const SourceSpan& where) = 0;

  // Atom-style formulas resolve names once per evaluation, then read per dense particle index.
  /// A handle for a per-particle field, or -1 when `field` is not a per-particle field.
  virtual int resolve_atom_field(std::string_view field, const SourceSpan& where) = 0;
  /// A handle for a per-particle compute (column 0 = its vector, else the 1-based array
  /// column), or -1 when the compute is global (then compute_value is used).
  virtual int resolve_atom_compute(std::string_view id, int column, const SourceSpan& where) = 0;
  /// As resolve_atom_compute, for fixes with per-particle data.
  virtual int resolve_atom_fix(std::string_view id, int column, const SourceSpan& where) = 0;
  /// The value of a resolved field/compute/fix handle for particle `index` (0-based, dense).
  virtual double atom_value(int handle, std::size_t index) = 0;
  /// Number of particles (the length of atom-style results).
  virtual std::size_t atom_count() = 0;
  /// (step - run start) / (run length) for ramp(); throws between runs.
  virtual double ramp_fraction(const SourceSpan& where) = 0;
  /// A group function's value (count [-], mass [kg], ke [J], xcm [m], vcm [m/s], fcm [N],
  /// bound [m]).
  virtual double group_value(const GroupQuery& query, const SourceSpan& where) = 0;
};

/// A context without a simulation: every simulation reference is an error at its span.
/// Used before the box exists and in tests.
class NoSimulationContext : public ExpressionContext {
 public:
  std::optional<double> thermo_keyword(std::string_view name, const SourceSpan& where) override;
  double compute_value(std::string_view id, int index, const SourceSpan& where) override;
  double fix_value(std::string_view id, int index, const SourceSpan& where) override;
  double atom_value_by_id(std::string_view field, long long id, const SourceSpan& where) override;
  int resolve_atom_field(std::string_view field, const SourceSpan& where) override;
  int resolve_atom_compute(std::string_view id, int column, const SourceSpan& where) override;
  int resolve_atom_fix(std::string_view id, int column, const SourceSpan& where) override;
  double atom_value(int handle, std::size_t index) override;
  std::size_t atom_count() override { return 0; }
  double ramp_fraction(const SourceSpan& where) override;
  double group_value(const GroupQuery& query, const SourceSpan& where) override;
};

/// How formulas reach `v_name`; the variable store implements it (and detects cycles).
class VariableResolver {
 public:
  virtual ~VariableResolver() = default;
  /// The numeric value of a variable (equal-style evaluated, index/loop/string parsed).
  virtual double variable_value(std::string_view name, const SourceSpan& where) = 0;
  /// True when `name` is an atom-style variable (then atom_values is used in atom formulas).
  virtual bool is_atom_variable(std::string_view name) = 0;
  /// The per-particle values of an atom-style variable.
  virtual void atom_values(std::string_view name, const SourceSpan& where,
                           std::vector<double>& out) = 0;
};

/// A resolver without variables: every `v_name` is "unknown variable".
class NoVariables : public VariableResolver {
 public:
  double variable_value(std::string_view name, const SourceSpan& where) override;
  bool is_atom_variable(std::string_view) override { return false; }
  void atom_values(std::string_view name, const SourceSpan& where,
                   std::vector<double>& out) override;
};

enum class FormulaKind { equal, atom };

/// A parsed formula. Not thread-safe: random() keeps its generator state in the expression.
class Expression {
 public:
  /// Parses a formula whose characters map back to the script (e.g. line_from_word(word)).
  /// Throws a script error pointing at the bad token.
  static Expression parse(const LogicalLine& text, FormulaKind kind);
  /// Parses `text`, every character of which maps to `where`.
  static Expression parse(std::string_view text, const SourceSpan& where, FormulaKind kind);

  Expression();
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  FormulaKind kind() const;
  const std::string& text() const;

  /// Equal-style value. Division/modulo by zero and domain errors throw with the node's span.
  double evaluate(ExpressionContext& context, VariableResolver& variables);
  /// Atom-style values, one per particle (out is resized to context.atom_count()).
  void evaluate_atoms(ExpressionContext& context, VariableResolver& variables,
                      std::vector<double>& out);
  /// Canonical fully parenthesised form, e.g. "((2^3)^2)": for tests and grammar examples.
  std::string to_string() const;

  struct Tree;  // defined in expression_tree.h

 private:
  std::unique_ptr<Tree> tree_;
};

/// The deterministic generator behind random() and normal(): same seed, same digits on every
/// platform (xoshiro256** seeded through splitmix64).
class FormulaRandom {
 public:
  explicit FormulaRandom(std::uint64_t seed);
  double uniform();  ///< in [0, 1)
  double normal();   ///< standard normal (Box–Muller)

 private:
  std::uint64_t s_[4];
  std::uint64_t next();
};

}  // namespace servodem::script
