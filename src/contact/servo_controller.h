#pragma once
// The servo wall's controller (servo.md "One time step", step 3) as a pure value type: it maps
// the measured process value to the wall's velocity along the axis. It fixes two LIGGGHTS
// defects on purpose: the anti-windup back-calculation uses |s| and includes kd·D, and the
// first update takes pv_prev from the first measurement, so there is no derivative kick.

namespace servodem::contact {

/// PID gains: kp [-], ki [1/s], kd [s] (the PID sum is normalised by |s| and scaled by out_max).
struct ServoGains {
  double kp = 0.01;
  double ki = 0.0;
  double kd = 0.0;
};

/// The controller's dynamic state; plain data so restarts can store and restore it exactly.
struct ServoControllerState {
  double integral = 0.0;     ///< I = Σ e·dt [N s] (torque mode [N m s])
  double pv_prev = 0.0;      ///< pv of the previous update [N] (torque mode [N m])
  bool has_pv_prev = false;  ///< false until the first update (then pv_prev = first pv)
  double output = 0.0;       ///< last output u [m/s] (torque mode [rad/s])
  double error = 0.0;        ///< last error: PID e = s - pv [N]; auto e_n = e/|s| [-]
  bool saturated = false;    ///< whether the last output was clamped
};

/// Output u is a velocity along the axis [m/s] (torque mode: an angular velocity [rad/s]).
/// The controller is the one owner of its gains and its state: the fix reads them from here,
/// `fix_modify … ctrlParam` sets them here, and a restart stores and restores `state`.
class ServoController {
 public:
  ServoController() = default;
  explicit ServoController(ServoGains g) : gains(g) {}

  /// PID mode. pv: process value along the axis (force [N] or torque [N m]); set_point
  /// s = -target (≠ 0, same unit as pv); out_max: clamp for |u| [m/s or rad/s]; dt [s].
  /// Returns u and stores it in state.output.
  double update_pid(double pv, double set_point, double out_max, double dt);

  /// `mode auto`: P control with the gain schedule. v_min_in_contact = ratio·r_min/dt [m/s or
  /// rad/s], used while particles_in_reach; out_max otherwise. dt [s] (kept for pv_prev).
  double update_auto(double pv, double set_point, double v_min_in_contact, double out_max,
                     bool particles_in_reach, double dt);

  /// `mode adaptive` (servodem's own): a deadbeat-style step from the measured bed. It picks u
  /// so that the next step's force closes `adaptive_fraction` of the error, from the model
  /// pv' ≈ pv − K·u·dt − γ·(u − velocity): u = (γ·velocity − fraction·e)/(K·dt + γ), e = s − pv.
  /// Without contacts (K·dt + γ = 0) it cruises at u = −out_max·clamp(e/|s|, −1, 1). |u| is
  /// clamped to out_max. pv, set_point as in update_pid; stiffness K [N/m] (torque mode
  /// [N m/rad]); damping γ [kg/s] (torque mode [kg m²/(s rad)]); velocity: the wall's current
  /// velocity [m/s or rad/s] (0 after `integrate stop`); out_max [m/s or rad/s]; dt [s].
  /// Keeps the integral and the saturation flag; stores e, pv_prev and u.
  double update_adaptive(double pv, double set_point, double stiffness, double damping,
                         double velocity, double out_max, double dt);

  /// The share of the error that one adaptive step closes [-].
  static constexpr double adaptive_fraction = 0.3;

  /// Clears the integral (after `fix_modify … target_val` or `ctrlParam`).
  void reset_integral() { state.integral = 0.0; }

  ServoGains gains;
  ServoControllerState state;
};

/// The P loop on a spring-damper bed, as `mode adaptive` models it: pv' = pv − K·u·dt −
/// γ·(u − u_old). With u = −g·e, g = kp·out_max/|s|, the error obeys e' = (1 − a − b)·e + b·e_old,
/// a = g·K·dt, b = g·γ. Both roots of z² − (1 − a − b)·z − b lie inside the unit circle (Jury)
/// iff a + 2b < 2 (b < 1 follows): the loop index a + 2b below 2 settles, above it the error
/// grows until the clamp holds it at ±out_max every step (chatter).
struct ServoLoopGain {
  double stiffness_term = 0;  ///< a = kp·out_max·K·dt/|s| [-]
  double damping_term = 0;    ///< b = kp·out_max·γ/|s| [-]
  /// a + 2b [-]: the loop is stable below 2.
  double index() const { return stiffness_term + 2.0 * damping_term; }
};
/// The loop terms for gain kp [-], clamp out_max [m/s or rad/s], bed stiffness K [N/m or
/// N m/rad], damping γ [kg/s or kg m²/(s rad)], dt [s] and set point s [N or N m] (≠ 0).
ServoLoopGain servo_loop_gain(double kp, double out_max, double stiffness, double damping,
                              double dt, double set_point);

/// The auto-mode gain for a normalised error e_n [-] and in-contact speed v_min [m/s]:
/// 0.1·v_min for |e_n| ≤ 0.9, v_min for |e_n| ≥ 1, linear between.
double auto_mode_gain(double error_normalised, double v_min_in_contact);

}  // namespace servodem::contact
