#pragma once
// `fix ID group addforce fx fy fz [region ID] [energy v_name]`: after the other forces of
// each pass, adds a force [N] to each particle of the group (v_name: an equal- or atom-style
// variable, every pass). Global scalar: the potential energy of the added force [J], -x·f
// summed over unwrapped positions for constant forces, the atom-style `energy` variable summed
// for variable ones (0 without it). Global vector: the total force before the addition [N].
// Both extensive. LIGGGHTS 3.8 has no `every` keyword.

#include "fix/force_component.h"

namespace servodem::fix {

struct AddforceParams {
  ForceComponent force[3];  ///< fx fy fz
  std::string region;       ///< only particles inside it ("" = all of the group)
  SourceSpan region_span;
  std::string energy;  ///< atom-style variable of per-particle energy [J] ("" = none)
  SourceSpan energy_span;
};

AddforceParams parse_addforce(FixArgs& a);

class Addforce : public core::Fix {
 public:
  Addforce(std::string fix_id, std::uint32_t group_bit, AddforceParams params)
      : core::Fix(std::move(fix_id), "addforce", group_bit), params_(std::move(params)) {}
  unsigned stages() const override { return core::stage_post_force; }
  void init(core::Simulation& sim) override;
  void post_force(core::Simulation& sim) override;
  void setup_force(core::Simulation& sim) override { post_force(sim); }
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation&) override { return energy_; }
  int vector_size() const override { return 3; }
  double vector(core::Simulation&, int i) override { return original_[i]; }
  bool vector_extensive() const override { return true; }

 private:
  AddforceParams params_;
  const core::Region* region_ = nullptr;
  bool variable_force_ = false;
  std::vector<double> energy_values_;  ///< [J] by local index
  double energy_ = 0;                  ///< [J]
  Vec3 original_;                      ///< [N]
};

std::unique_ptr<core::Fix> make_addforce(FixArgs& a);

}  // namespace servodem::fix
