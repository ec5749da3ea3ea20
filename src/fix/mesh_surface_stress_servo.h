#pragma once
// `fix ID group mesh/surface/stress/servo file F … com x y z ctrlPV force|torque axis x y z
// target_val V vel_max V [kp ki kd] [mode auto ratio R]`: a mesh wall pushed along (or
// turned about) an axis by a controller until the force (torque) on it reaches the target.
// Normative description: shared/spec/servo.md.

#include <array>
#include <cstdint>
#include <vector>

#include "contact/servo_controller.h"
#include "core/state_io.h"
#include "fix/mesh_surface.h"

namespace servodem::fix {

enum class ServoQuantity { force, torque };
enum class ServoMode { pid, automatic, adaptive };

/// The servo settings the fix keeps from its line; `fix_modify` may change target_val, vel_max
/// and ratio (through the same reader). The gains are not here: the controller owns them.
struct ServoSettings {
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
  ServoMode mode = ServoMode::pid;
  bool has_ratio = false;
  double ratio = 0;  ///< auto mode: in-contact speed ratio·r_min/dt [-]
  SourceSpan com_span, axis_span, target_span, vel_max_span, ratio_span, mode_span;
};

/// The servo part of the fix line: the settings, and the gains the controller starts with.
struct ServoParams {
  ServoSettings settings;
  contact::ServoGains gains;
  SourceSpan gain_span;  ///< the last gain written
};

/// Consumes one servo keyword; false if the next word is not one.
bool parse_servo_keyword(script::ArgReader& args, ServoParams& p);
const std::vector<std::string>& servo_keyword_names();
/// The checks that the fix line alone shows (servo.md "Errors").
void check_servo_params(const FixArgs& a, const ServoParams& p);

/// The servo's own dynamic state (servo.md "Restart"); the controller keeps its own state.
struct ServoState {
  Vec3 centre;          ///< current wall centre [m]
  Vec3 centre_origin;   ///< wall centre at run start [m]
  double velocity = 0;  ///< u along the axis [m/s] (torque mode: ω [rad/s])
  double angle = 0;     ///< total rotation since run start [rad]
  bool integrating = true;
  Vec3 axis{0, 0, 1};             ///< unit axis of the last controller update [-]
  double last_pv = 0;             ///< pv of the last update [N] (torque mode [N m])
  std::int32_t reversal_run = 0;  ///< consecutive steps reversing at ±out_max (chatter)
  bool chatter_warned = false;
};

/// The servo's restart section (version 1), field for field. write_servo_section and
/// read_servo_section walk one list of its fields, so both directions keep the same bytes in
/// the same order.
struct ServoSection {
  std::int32_t triangles = 0;
  std::vector<Vec3> nodes_orig;  ///< run-start nodes, 3 per triangle [m]
  ServoState servo;
  contact::ServoControllerState controller;
  Vec3 total_force;                   ///< force on the mesh in the last force pass [N]
  Vec3 total_torque;                  ///< torque about the wall centre [N m]
  double stiffness_sum = 0;           ///< [N/m] (torque mode [N m/rad])
  double damping_sum = 0;             ///< [kg/s] (torque mode [kg m²/(s rad)])
  std::int32_t contacts = 0;          ///< particle–triangle contacts in the last force pass
  std::int64_t candidates = 0;        ///< particle–triangle candidates at the last build
  std::vector<Vec3> triangle_forces;  ///< force on each triangle [N]
};

/// Appends the section's fields in file order.
void write_servo_section(core::StateWriter& out, const ServoSection& s);
/// Reads the fields only (a short payload is an io error); the fix checks the values.
ServoSection read_servo_section(core::StateReader& in);

/// The fix's global vector f_ID[1..16], here 0-based (servo.md "Output"; servodem-script(7)).
enum class ServoColumn : int {
  force_x,  ///< force on the mesh [N]
  force_y,
  force_z,
  torque_x,  ///< torque about the wall centre [N m]
  torque_y,
  torque_z,
  centre_x,  ///< wall centre [m]
  centre_y,
  centre_z,
  centre_again_x,  ///< the wall centre again, as LIGGGHTS 3.8 numbers its vector [m]
  centre_again_y,
  centre_again_z,
  velocity,     ///< wall velocity along the axis [m/s] (torque mode [rad/s])
  angle,        ///< rotation angle since run start [rad]
  error,        ///< control error: PID and adaptive e [N] (torque [N m]), auto e/|s| [-]
  integrating,  ///< 1 while integrating, else 0
};
inline constexpr int servo_column_count = static_cast<int>(ServoColumn::integrating) + 1;
static_assert(servo_column_count == 16, "servodem-script(7) documents f_ID[1..16]");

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
  /// Warns when the wall touched no particle in the whole run and so missed its target.
  void run_end(core::Simulation& sim) override;
  int vector_size() const override { return servo_column_count; }
  double vector(core::Simulation& sim, int i) override;
  /// f_ID[13..16] are servodem's (LIGGGHTS 3.8 has 12: "Thermo fix vector is accessed
  /// out-of-range").
  bool is_extension_column(int i) const override {
    return i >= static_cast<int>(ServoColumn::velocity);
  }

  bool modify_option(script::ArgReader& args) override;
  std::vector<std::string> modify_option_names() const override;

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  const ServoState& state() const { return state_; }
  const ServoSettings& settings() const { return servo_; }
  const contact::ServoController& controller() const { return controller_; }

 protected:
  bool moves_itself() const override { return true; }

 private:
  Vec3 evaluate_axis(core::Simulation& sim) const;
  double evaluate_target(core::Simulation& sim) const;
  void set_node_velocities();
  /// A com farther from the mesh than the mesh's size: a warning that com does not move it.
  void warn_far_com(core::Simulation& sim) const;
  void check_loop_gain(core::Simulation& sim);
  /// The stability rule of the P loop with this step's bed and the gain that fits.
  std::string loop_rule(core::Simulation& sim) const;
  void watch_chatter(core::Simulation& sim);
  /// After read_restart: a line whose com or mesh placement differs from the file's state.
  void note_replaced_placement(const ServoSection& s);
  /// fix_modify `option` (at `where`) reset the integral the restart file restored.
  void note_integral_reset(const std::string& option, const SourceSpan& where);
  /// The end of the message when the wall leaves the box: why, and what to change.
  std::string out_of_box_consequence(core::Simulation& sim) const;

  ServoSettings servo_;
  ServoState state_;
  contact::ServoController controller_;  // the gains and the controller state
  double out_max_ = 0;                   ///< clamp [m/s] or [rad/s]
  double v_min_ = 0;                     ///< auto: in-contact clamp [m/s] or [rad/s]
  double r_max_ = 0;                     ///< farthest node from the axis [m]
  // This run, for run_end: controller updates, whether the wall touched a particle, and the
  // wall at the run start.
  // After read_restart: the file's integral [N s] (torque mode [N m s]) and its name, and the
  // warnings the restart and a later fix_modify leave for the next run start (neither
  // read_restart nor fix_modify sees the console).
  bool restored_ = false;
  double restored_integral_ = 0;
  std::string restored_from_;
  bool reset_warned_ = false;
  std::vector<std::string> pending_warnings_;
  std::int64_t run_updates_ = 0;
  bool run_touched_ = false;
  Vec3 run_start_centre_;
  double run_start_angle_ = 0;
};

std::unique_ptr<core::Fix> make_mesh_surface_stress_servo(FixArgs& a);

}  // namespace servodem::fix
