#pragma once
// `fix ID group adapt N atom diameter v_name [reset no]`: every N steps, the atom-style
// variable gives each particle of the group its new diameter [m], and at the set-up of every
// run; the mass follows from the density. This is how LIGGGHTS users grow particles in place
// into a dense packing. As in LIGGGHTS, a change of radius does not by itself rebuild the
// neighbour lists (rebuilds, and with them contact history, fall on LIGGGHTS' steps); only a
// growth of more than a quarter skin since the last build does, so no contact is missed.

#include <string>
#include <vector>

#include "fix/fix_args.h"

namespace servodem::fix {

/// Per-particle values of atom-style variables, for fixes. The interpreter's bridge behind
/// core::VariableAccess implements it too; fix adapt finds it with a cross-cast.
class AtomVariableAccess {
 public:
  virtual ~AtomVariableAccess() = default;
  virtual bool is_atom_style(const std::string& name) const = 0;
  /// Values indexed by local particle index (out resized to the particle count).
  virtual void evaluate_atom(const std::string& name, std::vector<double>& out) = 0;
};

struct AdaptParams {
  std::int64_t every = 1;
  std::string variable;  ///< name without `v_`
  SourceSpan variable_span;
};

AdaptParams parse_adapt(FixArgs& a);

class Adapt : public core::Fix {
 public:
  Adapt(std::string fix_id, std::uint32_t group_bit, AdaptParams p);
  unsigned stages() const override { return core::stage_pre_exchange; }
  /// Checks the variable and applies the diameters, as LIGGGHTS does at each run's set-up
  /// (so a run split in two grows once more than the whole, as in LIGGGHTS).
  void init(core::Simulation& sim) override;
  /// Applies the diameters on multiples of N; true when a radius grew by more than a quarter
  /// of the skin since the last neighbour build (rebuild now).
  bool pre_exchange(core::Simulation& sim) override;
  /// Takes the radii the new lists were built with.
  void after_rebuild(core::Simulation& sim, const core::IndexRemap& remap) override;
  /// Evaluates the variable and sets radius and mass; returns whether any radius changed.
  bool apply(core::Simulation& sim);

 private:
  AdaptParams params_;
  AtomVariableAccess* access_ = nullptr;
  std::vector<double> values_;
  std::vector<double> radius_at_build_;  ///< [m], local order of the last build
};

std::unique_ptr<core::Fix> make_adapt(FixArgs& a);

}  // namespace servodem::fix
