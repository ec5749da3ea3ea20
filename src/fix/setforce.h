#pragma once
// `fix ID group setforce fx fy fz [region ID]`: after the other forces of each pass, sets the
// force components of the group's particles [N] (NULL leaves one alone; v_name reads an
// equal- or atom-style variable every pass). Torques are left alone, as in LIGGGHTS. Global
// vector: the total force on the affected particles before the reset [N] (3, extensive).

#include "fix/force_component.h"

namespace servodem::fix {

struct SetforceParams {
  ForceComponent force[3];  ///< fx fy fz
  std::string region;       ///< only particles inside it ("" = all of the group)
  SourceSpan region_span;
};

SetforceParams parse_setforce(FixArgs& a);

class Setforce : public core::Fix {
 public:
  Setforce(std::string fix_id, std::uint32_t group_bit, SetforceParams params)
      : core::Fix(std::move(fix_id), "setforce", group_bit), params_(std::move(params)) {}
  unsigned stages() const override { return core::stage_post_force; }
  void init(core::Simulation& sim) override;
  void post_force(core::Simulation& sim) override;
  void setup_force(core::Simulation& sim) override { post_force(sim); }
  int vector_size() const override { return 3; }
  double vector(core::Simulation&, int i) override { return original_[i]; }
  bool vector_extensive() const override { return true; }

 private:
  SetforceParams params_;
  const core::Region* region_ = nullptr;
  Vec3 original_;  ///< [N]
};

std::unique_ptr<core::Fix> make_setforce(FixArgs& a);

}  // namespace servodem::fix
