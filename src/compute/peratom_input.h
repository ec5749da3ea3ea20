#pragma once
// The per-particle inputs of compute reduce, dump custom and atom formulas: a field (`vx`), a
// compute column (`c_ID`, `c_ID[i]`), a fix column (`f_ID[i]`) or an atom-style variable
// (`v_name`). One rule tells them apart; each user words its own errors.

#include <string>
#include <string_view>
#include <vector>

#include "compute/particle_fields.h"
#include "util/source.h"

namespace servodem::compute {

struct PeratomInput {
  enum class Kind { field, compute, fix, variable, other };
  Kind kind = Kind::other;
  std::string name;         ///< the field, compute or fix ID, or variable name
  int index = 0;            ///< the 1-based column of `c_ID[i]`/`f_ID[i]`; 0 when not given
  bool well_formed = true;  ///< false for a bad `[i]`
};

/// What a per-particle input word names (fields first, so a field never reads as a reference).
PeratomInput classify_peratom_input(std::string_view word);

/// Atom-style script variables, for inputs `v_name` (the interpreter implements it).
class AtomVariables {
 public:
  virtual ~AtomVariables() = default;
  virtual bool exists(const std::string& name) const = 0;
  virtual bool is_atom_style(const std::string& name) const = 0;
  virtual std::vector<std::string> names() const = 0;
  /// One value per particle; errors point at `at`.
  virtual void evaluate(const std::string& name, const SourceSpan& at,
                        std::vector<double>& out) = 0;
};

/// Every particle's value of atom-style variable `name`, evaluated when filled.
PeratomSource variable_source(AtomVariables& variables, std::string name, SourceSpan at);

}  // namespace servodem::compute
