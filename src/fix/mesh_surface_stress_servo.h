#pragma once
// `fix ID group mesh/surface/stress/servo file F … com x y z ctrlPV force|torque axis x y z
// target_val V vel_max V [kp ki kd] [mode auto ratio R]`: a mesh wall pushed along (or
// turned about) an axis by a controller until the force (torque) on it reaches the target.
// Normative description: shared/spec/servo.md.

#include <array>

#include "contact/servo_controller.h"
#include "fix/mesh_surface.h"

namespace servodem::fix {

enum class ServoQuantity { force, torque };
enum class ServoMode { pid, automatic, adaptive };

struct ServoParams {
  bool has_com = false;
  Vec3 com;  ///< wall centre [m]
  bool has_ctrl = false;
  ServoQuantity quantity = ServoQuantity::force;
  bool has_axis = false;
  std::array<script::NumberOrVariable, 3> axis;  ///< numbers or v_name components [-]
  bool has_target = false;
  script::NumberOrVariable target;  ///< [N] or [N m]
  bool has_vel_max = false;
  double vel_max = 0;  ///< [m/s]
  contact::ServoGains gains;
  ServoMode mode = ServoMode::pid;
  bool has_ratio = false;
  double ratio = 0;  ///< auto mode: in-contact speed ratio·r_min/dt [-]
  SourceSpan com_span, axis_span, target_span, vel_max_span, gain_span, ratio_span, mode_span;
};

/// Consumes one servo keyword; false if the next word is not one.
bool parse_servo_keyword(script::ArgReader& args, ServoParams& p);
const std::vector<std::string>& servo_keyword_names();
/// The checks that the fix line alone shows (servo.md "Errors").
void check_servo_params(const FixArgs& a, const ServoParams& p);

/// The dynamic state a restart must carry (servo.md "Restart").
struct ServoState {
  Vec3 centre;          ///< current wall centre [m]
  Vec3 centre_origin;   ///< wall centre at run start [m]
  double velocity = 0;  ///< u along the axis [m/s] (torque mode: ω [rad/s])
  double angle = 0;     ///< total rotation since run start [rad]
  bool integrating = true;
  contact::ServoControllerState controller;
};

class MeshSurfaceStressServo : public MeshSurface, public ModifiableFix {
 public:
  MeshSurfaceStressServo(FixArgs& a, MeshParams mesh_params, StressParams stress_params,
                         ServoParams servo);

  unsigned stages() const override {
    return core::stage_initial_integrate | core::stage_pre_force | core::stage_final_integrate;
  }
  void init(core::Simulation& sim) override;
  void setup(core::Simulation& sim) override;
  void initial_integrate(core::Simulation& sim) override;
  void final_integrate(core::Simulation& sim) override;
  int vector_size() const override { return 16; }
  double vector(core::Simulation& sim, int i) override;

  bool modify_option(script::ArgReader& args) override;
  std::vector<std::string> modify_option_names() const override;

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  const ServoState& state() const { return state_; }
  const ServoParams& servo_params() const { return servo_; }
  Vec3 axis() const { return axis_; }

 protected:
  bool moves_itself() const override { return true; }

 private:
  Vec3 evaluate_axis(core::Simulation& sim) const;
  double evaluate_target(core::Simulation& sim) const;
  void set_node_velocities();
  void check_loop_gain(core::Simulation& sim);
  void watch_chatter(core::Simulation& sim);
  /// The end of the message when the wall leaves the box: why, and what to change.
  std::string out_of_box_consequence(core::Simulation& sim) const;

  ServoParams servo_;
  ServoState state_;
  contact::ServoController controller_;
  Vec3 axis_{0, 0, 1};
  double out_max_ = 0;  ///< clamp [m/s] or [rad/s]
  double v_min_ = 0;    ///< auto: in-contact clamp [m/s] or [rad/s]
  double r_max_ = 0;    ///< farthest node from the axis [m]
  double last_pv_ = 0;
  int reversal_run_ = 0;
  bool chatter_warned_ = false;
};

std::unique_ptr<core::Fix> make_mesh_surface_stress_servo(FixArgs& a);

}  // namespace servodem::fix
