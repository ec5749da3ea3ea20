#include "contact/servo_controller.h"

#include <algorithm>
#include <cmath>

namespace servodem::contact {

ServoLoopGain servo_loop_gain(double kp, double out_max, double stiffness, double damping,
                              double dt, double set_point) {
  const double g = kp * out_max / std::abs(set_point);
  return {g * stiffness * dt, g * damping};
}

double auto_mode_gain(double error_normalised, double v_min_in_contact) {
  const double abs_e = std::fabs(error_normalised);
  if (abs_e <= 0.9) return 0.1 * v_min_in_contact;
  if (abs_e >= 1.0) return v_min_in_contact;
  return 0.1 * v_min_in_contact + 0.9 * v_min_in_contact * (abs_e - 0.9) / 0.1;
}

double ServoController::update_pid(double pv, double set_point, double out_max, double dt) {
  if (!state.has_pv_prev) {
    state.pv_prev = pv;  // no derivative kick on the first update
    state.has_pv_prev = true;
  }
  const double abs_s = std::fabs(set_point);
  const double e = set_point - pv;
  state.integral += e * dt;
  const double d = -(pv - state.pv_prev) / dt;
  double u = -out_max * (gains.kp * e + gains.ki * state.integral + gains.kd * d) / abs_s;
  state.pv_prev = pv;
  state.saturated = std::fabs(u) > out_max;
  if (state.saturated) {
    const double sign = u > 0.0 ? 1.0 : -1.0;
    u = sign * out_max;
    // Back-calculation: put I where the unclamped output equals the clamp.
    if (gains.ki > 0.0) state.integral = (-sign * abs_s - gains.kp * e - gains.kd * d) / gains.ki;
  }
  state.error = e;
  state.output = u;
  return u;
}

double ServoController::update_auto(double pv, double set_point, double v_min_in_contact,
                                    double out_max, bool particles_in_reach, double dt) {
  (void)dt;
  state.pv_prev = pv;
  state.has_pv_prev = true;
  const double e_n = (set_point - pv) / std::fabs(set_point);
  const double gain = particles_in_reach ? auto_mode_gain(e_n, v_min_in_contact) : out_max;
  const double cap = particles_in_reach ? v_min_in_contact : out_max;
  double u = -gain * e_n;
  state.saturated = std::fabs(u) > cap;
  if (state.saturated) u = u > 0.0 ? cap : -cap;
  state.error = e_n;
  state.output = u;
  return u;
}

double ServoController::update_adaptive(double pv, double set_point, double stiffness,
                                        double damping, double velocity, double out_max,
                                        double dt) {
  const double e = set_point - pv;
  const double k_dt = stiffness * dt;
  double u = 0.0;
  if (k_dt + damping > 0)
    u = (damping * velocity - adaptive_fraction * e) / (k_dt + damping);
  else
    u = -out_max * std::clamp(e / std::abs(set_point), -1.0, 1.0);
  u = std::clamp(u, -out_max, out_max);
  state.error = e;
  state.pv_prev = pv;
  state.has_pv_prev = true;
  state.output = u;
  return u;
}

}  // namespace servodem::contact
