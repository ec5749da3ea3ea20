#pragma once
// `fix ID group property/atom NAME scalar|vector RESTART GHOST REVERSE values…`: a
// per-particle value the script defines (LIGGGHTS 3.8's syntax). Every particle, present and
// inserted later, starts with the values; `set … property/atom NAME v…` changes them; dumps
// and atom formulas read them as f_ID (scalar) or f_ID[i] (vector).

#include "fix/fix_args.h"

namespace servodem::fix {

struct PropertyAtomParams {
  std::string name;              ///< the property's name, which `set property/atom` uses
  bool vector = false;           ///< vector: one value per component given
  bool restart = true;           ///< RESTART yes: the values are kept in restart files
  std::vector<double> defaults;  ///< initial values (one for scalar)
};

PropertyAtomParams parse_property_atom(FixArgs& a);

class PropertyAtom : public core::Fix {
 public:
  PropertyAtom(FixArgs& a, PropertyAtomParams params);
  ~PropertyAtom() override;
  int peratom_columns() const override { return static_cast<int>(params_.defaults.size()); }
  void peratom(core::Simulation& sim, int column, std::vector<double>& out) override;
  const std::string& property_name() const { return params_.name; }

  /// Restart (RESTART yes): each particle's values by id, so they follow the particles into
  /// the continued run.
  bool has_restart_state() const override { return params_.restart; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

 private:
  core::Simulation& sim_;
  PropertyAtomParams params_;
};

std::unique_ptr<core::Fix> make_property_atom(FixArgs& a);

}  // namespace servodem::fix
