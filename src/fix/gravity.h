#pragma once
// `fix ID group gravity G vector x y z`: a uniform body force m·g along a direction.

#include "fix/fix_args.h"

namespace servodem::fix {

struct GravityParams {
  script::NumberOrVariable magnitude;  ///< g [m/s^2]
  Vec3 direction{0, 0, -1};            ///< normalised at construction [-]
};

GravityParams parse_gravity(FixArgs& a);

class Gravity : public core::Fix {
 public:
  Gravity(std::string fix_id, std::uint32_t group_bit, GravityParams params);
  unsigned stages() const override { return core::stage_post_force; }
  void init(core::Simulation& sim) override;
  void post_force(core::Simulation& sim) override;
  void setup_force(core::Simulation& sim) override { post_force(sim); }
  /// f_ID: the group's potential energy -Σ m g·x [J] (zero at the origin), as LIGGGHTS.
  bool has_scalar() const override { return true; }
  double scalar(core::Simulation& sim) override;
  int vector_size() const override { return 3; }
  double vector(core::Simulation&, int i) override { return acceleration_[i]; }
  /// Acceleration g·direction [m/s^2].
  Vec3 acceleration() const { return acceleration_; }

 private:
  GravityParams params_;
  Vec3 acceleration_;
};

std::unique_ptr<core::Fix> make_gravity(FixArgs& a);

}  // namespace servodem::fix
