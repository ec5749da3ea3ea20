// The servo wall's diagnoses: what a run or its set-up shows about the servo's settings, each
// saying what happened and what to change (servodem-script(7), "mesh/surface/stress/servo").
#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "fix/mesh_surface_stress_servo.h"
#include "util/error.h"

namespace servodem::fix {

void MeshSurfaceStressServo::warn_far_com(core::Simulation& sim) const {
  if (mesh_.size() == 0) return;
  const mesh::Box3& m = mesh_.bounding_box();
  const Vec3 gap{std::max({m.lo.x - servo_.com.x, 0.0, servo_.com.x - m.hi.x}),
                 std::max({m.lo.y - servo_.com.y, 0.0, servo_.com.y - m.hi.y}),
                 std::max({m.lo.z - servo_.com.z, 0.0, servo_.com.z - m.hi.z})};
  const double distance = norm(gap), size = norm(m.hi - m.lo);
  if (!(distance > size)) return;
  sim.warn(located_text(
      servo_.com_span,
      fmt::format("fix {}: com ({:g}, {:g}, {:g}) is {:.4g} m from the mesh, farther than the "
                  "mesh's size ({:.4g} m). com is the wall's reference point (the torque is taken "
                  "about it, f_{}[7..9] report it, torque mode turns about it); it does not move "
                  "the mesh: place the mesh with 'move dx dy dz' and give com inside it",
                  id, servo_.com.x, servo_.com.y, servo_.com.z, distance, size, id)));
}

std::string MeshSurfaceStressServo::loop_rule(core::Simulation& sim) const {
  // Contacts under the wall act in parallel: K = Σ kn and γ = Σ γn, projected on the wall's
  // motion; out_max_ is vel_max [m/s] or vel_max/r_max [rad/s]. The P gain kp·out_max/|s| of
  // PID mode; auto mode in contact at most v_min/|s| (its schedule tops out at v_min).
  const bool torque = servo_.quantity == ServoQuantity::torque;
  const bool automatic = servo_.mode == ServoMode::automatic;
  const double target = evaluate_target(sim);
  const double kp = automatic ? 1.0 : controller_.gains.kp;
  const double speed = automatic ? v_min_ : out_max_;
  const contact::ServoLoopGain g =
      contact::servo_loop_gain(kp, speed, stiffness_sum(), damping_sum(), sim.dt, target);
  const std::string gain_name = automatic ? "v_min" : (torque ? "kp*vel_max/r_max" : "kp*vel_max");
  const std::string values =
      automatic
          ? fmt::format("v_min = ratio*r_min/dt = {:.4g} {}", v_min_, torque ? "rad/s" : "m/s")
          : fmt::format("kp {}, {} {:.4g} {}", controller_.gains.kp,
                        torque ? "vel_max/r_max" : "vel_max", out_max_, torque ? "rad/s" : "m/s");
  std::string rule = fmt::format(
      "the P loop on this bed settles only while {}*(K*dt + 2*gamma)/|target| < 2; here {}, K ~ "
      "{:.3g} {}, gamma ~ {:.3g} {} ({} wall contacts), dt {} s, |target| {:g} give {:.3g} + "
      "2*{:.3g} = {:.3g}",
      gain_name, values, stiffness_sum(), torque ? "N m/rad" : "N/m", damping_sum(),
      torque ? "kg m^2/(s rad)" : "kg/s", contact_count(), sim.dt, std::abs(target),
      g.stiffness_term, g.damping_term, g.index());
  if (!(g.index() > 0)) return rule;
  // The loop index is proportional to the gain: this gain makes it 1, half the limit.
  if (automatic)
    rule += fmt::format("; ratio {:.3g} makes it 1", servo_.ratio / g.index());
  else
    rule += fmt::format("; kp {:.3g} makes it 1", controller_.gains.kp / g.index());
  return rule;
}

void MeshSurfaceStressServo::check_loop_gain(core::Simulation& sim) {
  if (servo_.mode != ServoMode::pid || contact_count() == 0 || !servo_.has_target) return;
  const contact::ServoLoopGain g = contact::servo_loop_gain(
      controller_.gains.kp, out_max_, stiffness_sum(), damping_sum(), sim.dt, evaluate_target(sim));
  // Between 1 and 2 the step-rate ringing dies out within tens of steps: not worth a warning.
  if (g.index() < 2.0) return;
  sim.console.warning_at(
      defined_at, fmt::format("fix {}: expect chatter at ±vel_max (the loop is unstable): {}", id,
                              loop_rule(sim)));
}

std::string MeshSurfaceStressServo::out_of_box_consequence(core::Simulation& sim) const {
  if (contact_count() == 0)
    return fmt::format(
        ". No particle touches the servo wall, so it moved towards target_val {:g} "
        "at up to vel_max; check the target's sign (a negative target moves the "
        "wall along -axis)",
        evaluate_target(sim));
  return fmt::format(
      ". The servo did not reach target_val {:g}: the {} on the wall along its axis was {:.6g} at "
      "the last step. The bed cannot carry this target with this contact model (particles are "
      "pushed through the wall or out of the box: {} lost so far); lower the target or stop the "
      "wall at a position",
      evaluate_target(sim), servo_.quantity == ServoQuantity::force ? "force [N]" : "torque [N m]",
      state_.last_pv, sim.lost_particles);
}

void MeshSurfaceStressServo::watch_chatter(core::Simulation& sim) {
  const double u = controller_.state.output;
  const bool reversal = u * state_.velocity < 0 && std::abs(u) >= 0.99 * out_max_;
  state_.reversal_run = reversal ? state_.reversal_run + 1 : 0;
  if (state_.reversal_run >= 20 && !state_.chatter_warned) {
    state_.chatter_warned = true;
    sim.console.deferred_warning(located_text(
        defined_at,
        fmt::format(
            "fix {}: the servo wall reverses at ±vel_max on every step since step {} (chatter): "
            "the "
            "force alternates and never settles. {}{}; lower the gain or use 'mode adaptive'",
            id, sim.step - state_.reversal_run,
            servo_.mode == ServoMode::pid
                ? fmt::format("Gains kp {} ki {} kd {}: ", controller_.gains.kp,
                              controller_.gains.ki, controller_.gains.kd)
                : std::string(),
            loop_rule(sim))));
  }
}

void MeshSurfaceStressServo::run_end(core::Simulation& sim) {
  if (run_updates_ == 0 || run_touched_ || !servo_.has_target) return;
  const bool torque = servo_.quantity == ServoQuantity::torque;
  const double moved = torque ? state_.angle - run_start_angle_
                              : dot(state_.centre - run_start_centre_, state_.axis);
  // The farthest the clamp lets the wall go in this run [m] (torque mode [rad]).
  const double reach = out_max_ * static_cast<double>(run_updates_) * sim.dt;
  const std::string motion =
      torque ? fmt::format(
                   "turned {:.4g} rad (vel_max/r_max = {:.4g} rad/s allows at most {:.4g} "
                   "rad in {} steps)",
                   moved, out_max_, reach, run_updates_)
             : fmt::format(
                   "moved {:.4g} m along the axis (vel_max {:g} m/s allows at most {:.4g} m "
                   "in {} steps)",
                   moved, servo_.vel_max, reach, run_updates_) +
                   (servo_.mode == ServoMode::pid
                        ? fmt::format("; without contact the PID drives it at kp*vel_max = {:.4g} "
                                      "m/s plus the ki term",
                                      controller_.gains.kp * servo_.vel_max)
                        : std::string());
  sim.warn(located_text(
      defined_at,
      fmt::format("fix {}: the servo wall touched no particle in this run, so it never reached "
                  "target_val {:g}: it {}. Raise vel_max, place the wall nearer the particles "
                  "('move dx dy dz' on the fix line), or check the target's sign (a negative "
                  "target moves the wall along -axis)",
                  id, evaluate_target(sim), motion)));
}

void MeshSurfaceStressServo::note_replaced_placement(const ServoSection& s) {
  // The line's com and mesh (file and transforms) against the file's run-start state.
  const bool com_differs = norm(servo_.com - s.servo.centre_origin) > params_.precision;
  bool mesh_differs = s.nodes_orig.size() != static_cast<std::size_t>(mesh_.size()) * 3;
  for (int t = 0; t < mesh_.size() && !mesh_differs; ++t)
    for (int k = 0; k < 3 && !mesh_differs; ++k)
      mesh_differs = norm(mesh_.node_orig(t, k) -
                          s.nodes_orig[static_cast<std::size_t>(t * 3 + k)]) > params_.precision;
  if (!com_differs && !mesh_differs) return;
  const Vec3& c = s.servo.centre;
  std::string what;
  if (com_differs)
    what = fmt::format("com ({:g}, {:g}, {:g}; the file's run began at ({:g}, {:g}, {:g}))",
                       servo_.com.x, servo_.com.y, servo_.com.z, s.servo.centre_origin.x,
                       s.servo.centre_origin.y, s.servo.centre_origin.z);
  if (mesh_differs)
    what += std::string(what.empty() ? "" : " and ") +
            "mesh placement (the file or its scale/move/rotate)";
  pending_warnings_.push_back(located_text(
      com_differs ? servo_.com_span : params_.file_span,
      fmt::format("fix {}: this line's {} differ from the state the restart file holds; the "
                  "file's state replaces them: the wall continues at centre ({:.6g}, {:.6g}, "
                  "{:.6g}) with its nodes from the file. To start a wall at the new place, "
                  "give the fix another ID",
                  id, what, c.x, c.y, c.z)));
}

void MeshSurfaceStressServo::note_integral_reset(const std::string& option,
                                                 const SourceSpan& where) {
  // With ki = 0 the integral does not reach the output: the reset changes nothing.
  if (!restored_ || reset_warned_ || controller_.state.integral == 0.0 ||
      controller_.gains.ki == 0.0)
    return;
  reset_warned_ = true;
  pending_warnings_.push_back(located_text(
      where,
      fmt::format("fix {}: fix_modify {} resets the integral I = {:.6g} {} that {} restored (as "
                  "LIGGGHTS does), so this run departs from the uninterrupted one. To continue "
                  "exactly, write the {} on the fix line after read_restart instead",
                  id, option, controller_.state.integral,
                  servo_.quantity == ServoQuantity::torque ? "N m s" : "N s", restored_from_,
                  option == "ctrlParam" ? "gains (kp ki kd)" : "target_val")));
}

}  // namespace servodem::fix
