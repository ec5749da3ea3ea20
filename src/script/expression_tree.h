#pragma once
// The parsed form of a formula, shared by the parser (expression_parse.cpp), the evaluator
// (expression_eval.cpp) and the printer (expression.cpp). Internal to the script layer: only
// expression.h is its interface.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "script/expression.h"
#include "util/source.h"

namespace servodem::script {

namespace formula {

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

struct Node {
  NodeKind kind = NodeKind::number;
  BinOp op = BinOp::add;
  Func func = Func::sqrt_;
  std::array<int, 3> args{-1, -1, -1};
  int nargs = 0;
  double value = 0.0;
  std::string name;      // keyword, ID, field or variable name
  long long index = 0;   // c_/f_ vector index (0 = scalar) or particle id
  long long index2 = 0;  // f_ID[i][j]: the 1-based column j (0: no second index)
  SourceSpan span;
  GroupQuery group;                       // NodeKind::group
  std::unique_ptr<FormulaRandom> random;  // random()/normal(): created on first use
  // Atom-style binding, refreshed on each evaluate_atoms.
  bool per_atom = false;
  int handle = -1;
  std::vector<double> values;
};

}  // namespace formula

struct Expression::Tree {
  FormulaKind kind = FormulaKind::equal;
  std::string text;
  std::vector<formula::Node> nodes;
  int root = -1;
  std::size_t random_counter = 0;
};

}  // namespace servodem::script
