#pragma once
// `fix ID group property/global NAME STYLE [N] values…`: named material tables.

#include "fix/fix_args.h"

namespace servodem::fix {

struct PropertyGlobalParams {
  core::GlobalProperty property;
};

PropertyGlobalParams parse_property_global(FixArgs& a);

/// Holds no state of its own: it registers the table in the simulation and removes it when
/// unfixed.
class PropertyGlobal : public core::Fix {
 public:
  PropertyGlobal(FixArgs& a, PropertyGlobalParams params);
  ~PropertyGlobal() override;
  const core::GlobalProperty& property() const { return property_; }
  bool has_scalar() const override { return property_.style == "scalar"; }
  double scalar(core::Simulation&) override {
    return property_.values.empty() ? 0.0 : property_.values[0];
  }
  /// The vector styles (vector, peratomtype) are a global vector, as in LIGGGHTS; a scalar
  /// is f_ID alone and a matrix f_ID[i][j] (formula_context.cpp).
  int vector_size() const override {
    const std::string& s = property_.style;
    return s == "vector" || s == "peratomtype" || s == "atomtype"
               ? static_cast<int>(property_.values.size())
               : 0;
  }
  double vector(core::Simulation&, int i) override {
    return property_.values[static_cast<std::size_t>(i)];
  }

 private:
  core::Simulation& sim_;
  core::GlobalProperty property_;
};

std::unique_ptr<core::Fix> make_property_global(FixArgs& a);

}  // namespace servodem::fix
