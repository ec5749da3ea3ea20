#pragma once
// `fix ID group freeze`: a frozen (rough, immobile) part of the bed. After the other forces of
// each pass it zeroes the group's force and torque, so an integrator leaves the particles where
// they are; velocities are left as they are (LIGGGHTS 3.8 does not touch them either). The
// pair style gives a contact with a frozen particle the other particle's mass as its effective
// mass. Global vector: the total force removed [N] (3 values, extensive).

#include "fix/fix_args.h"

namespace servodem::fix {

class Freeze : public core::Fix {
 public:
  Freeze(std::string fix_id, std::uint32_t group_bit)
      : core::Fix(std::move(fix_id), "freeze", group_bit) {}
  unsigned stages() const override { return core::stage_post_force; }
  /// LIGGGHTS allows one fix freeze (the pair style reads its group).
  void init(core::Simulation& sim) override;
  void post_force(core::Simulation& sim) override;
  void setup_force(core::Simulation& sim) override { post_force(sim); }
  int vector_size() const override { return 3; }
  double vector(core::Simulation&, int i) override { return removed_[i]; }
  bool vector_extensive() const override { return true; }

 private:
  Vec3 removed_;  ///< sum of the group's forces before zeroing [N]
};

std::unique_ptr<core::Fix> make_freeze(FixArgs& a);

}  // namespace servodem::fix
