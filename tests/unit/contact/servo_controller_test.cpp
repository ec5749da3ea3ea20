#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "contact/servo_controller.h"

using namespace servodem::contact;

namespace {

ServoController pid(double kp, double ki, double kd) {
  return ServoController(ServoGains{kp, ki, kd});
}

}  // namespace

TEST_CASE("servo defaults are LIGGGHTS' gains") {
  const ServoController c;
  CHECK(c.gains.kp == 0.01);
  CHECK(c.gains.ki == 0.0);
  CHECK(c.gains.kd == 0.0);
  CHECK_FALSE(c.state.has_pv_prev);
}

TEST_CASE("zero error gives zero output, for every gain") {
  ServoController c = pid(0.5, 3.0, 0.2);
  // Target T = 20 N ⇒ s = -20; the wall already feels pv = -20.
  for (int step = 0; step < 5; ++step) CHECK(c.update_pid(-20.0, -20.0, 0.1, 1e-4) == 0.0);
  CHECK(c.state.integral == 0.0);
  CHECK(c.state.output == 0.0);
}

TEST_CASE("each gain on its own") {
  const double s = -10.0, vmax = 2.0, dt = 1e-3;
  SUBCASE("kp: u = -vmax kp e / |s|") {
    ServoController c = pid(0.3, 0.0, 0.0);
    // pv = -4: e = s - pv = -6.
    CHECK(c.update_pid(-4.0, s, vmax, dt) == doctest::Approx(-2.0 * 0.3 * -6.0 / 10.0));
    CHECK(c.state.error == -6.0);
  }
  SUBCASE("ki: u = -vmax ki (sum of e dt) / |s|") {
    ServoController c = pid(0.0, 50.0, 0.0);
    double u = 0.0;
    for (int step = 0; step < 3; ++step) u = c.update_pid(-4.0, s, vmax, dt);
    CHECK(c.state.integral == doctest::Approx(-6.0 * 3e-3));
    CHECK(u == doctest::Approx(-2.0 * 50.0 * -18e-3 / 10.0));
  }
  SUBCASE("kd: derivative of the measurement, no kick on the first update") {
    ServoController c = pid(0.0, 0.0, 0.01);
    CHECK(c.update_pid(-4.0, s, vmax, dt) == 0.0);  // pv_prev taken from this pv
    CHECK(c.state.has_pv_prev);
    CHECK(c.state.pv_prev == -4.0);
    // pv falls by 0.5 in one step: D = -(pv - pv_prev)/dt = 500.
    CHECK(c.update_pid(-4.5, s, vmax, dt) == doctest::Approx(-2.0 * 0.01 * 500.0 / 10.0));
    // A change of set point alone gives no derivative kick.
    CHECK(c.update_pid(-4.5, -30.0, vmax, dt) == 0.0);
  }
  SUBCASE("free flight with the default kp moves at 1 % of vel_max toward the target") {
    ServoController c;
    CHECK(c.update_pid(0.0, -10.0, 0.5, dt) == doctest::Approx(0.005));
    ServoController d;
    CHECK(d.update_pid(0.0, 10.0, 0.5, dt) == doctest::Approx(-0.005));
  }
}

TEST_CASE("step response of a P controller on a spring bed settles without overshoot") {
  // Plant: the wall presses a bed of stiffness K; the force on the wall along the axis is
  // pv = -K x, x the wall travel along the axis. Loop factor 1 - K vmax kp dt / T = 0.9.
  const double target = 10.0, k_bed = 1e4, vmax = 1.0, dt = 1e-3;
  ServoController c = pid(0.1, 0.0, 0.0);
  double x = 0.0, pv = 0.0, prev_error = target;
  for (int step = 0; step < 200; ++step) {
    const double u = c.update_pid(pv, -target, vmax, dt);
    x += u * dt;
    pv = -k_bed * x;
    const double error = target + pv;  // remaining force to reach
    CHECK(error > 0.0);                // never overshoots
    CHECK(error <= prev_error);        // monotone approach
    prev_error = error;
  }
  CHECK(-pv == doctest::Approx(target).epsilon(1e-6));
}

TEST_CASE("saturation with anti-windup: positive target, ki > 0, no reversal") {
  // LIGGGHTS back-calculates with the signed set point and gives +1.0, -0.999, -0.998, ...
  ServoController c = pid(1.0, 1.0, 0.0);
  for (int step = 0; step < 1000; ++step) {
    CHECK(c.update_pid(0.0, -10.0, 1.0, 1e-3) == 1.0);
    CHECK(c.state.saturated);
    // The unclamped output equals the clamp: kp e + ki I = -sgn(u)|s|.
    CHECK(c.gains.kp * c.state.error + c.gains.ki * c.state.integral ==
          doctest::Approx(-10.0).epsilon(1e-12));
  }
  // No wound-up integral: reaching the target stops the wall at once.
  CHECK(c.update_pid(-10.0, -10.0, 1.0, 1e-3) == doctest::Approx(0.0).scale(1.0));
  CHECK_FALSE(c.state.saturated);
}

TEST_CASE("saturation with anti-windup: negative target") {
  ServoController c = pid(1.0, 1.0, 0.0);
  for (int step = 0; step < 1000; ++step) CHECK(c.update_pid(0.0, 10.0, 1.0, 1e-3) == -1.0);
  CHECK(c.update_pid(10.0, 10.0, 1.0, 1e-3) == doctest::Approx(0.0).scale(1.0));
}

TEST_CASE("anti-windup includes the kd term") {
  ServoController c = pid(1.0, 2.0, 0.05);
  c.update_pid(-1.0, -10.0, 1.0, 1e-3);
  const double u = c.update_pid(0.0, -10.0, 1.0, 1e-3);  // the bed lets go: D = -1000
  CHECK(u == 1.0);
  const double d = -1000.0;
  CHECK(c.gains.kp * c.state.error + c.gains.ki * c.state.integral + c.gains.kd * d ==
        doctest::Approx(-10.0).epsilon(1e-12));
}

TEST_CASE("reset_integral clears only the integral") {
  ServoController c = pid(0.1, 1.0, 0.0);
  c.update_pid(-3.0, -10.0, 1.0, 1e-3);
  CHECK(c.state.integral != 0.0);
  c.reset_integral();
  CHECK(c.state.integral == 0.0);
  CHECK(c.state.pv_prev == -3.0);
}

TEST_CASE("auto mode gain schedule") {
  const double v_min = 2.0;
  CHECK(auto_mode_gain(0.0, v_min) == doctest::Approx(0.2));
  CHECK(auto_mode_gain(-0.9, v_min) == doctest::Approx(0.2));
  CHECK(auto_mode_gain(0.95, v_min) == doctest::Approx(1.1));
  CHECK(auto_mode_gain(-0.95, v_min) == doctest::Approx(1.1));
  CHECK(auto_mode_gain(1.0, v_min) == doctest::Approx(2.0));
  CHECK(auto_mode_gain(-3.0, v_min) == doctest::Approx(2.0));

  ServoController c;
  // Cruise: no particle in reach, gain vmax, clamp vmax. T = 10 ⇒ e_n = -1 in free flight.
  CHECK(c.update_auto(0.0, -10.0, v_min, 0.5, false, 1e-3) == doctest::Approx(0.5));
  CHECK(c.update_auto(-40.0, -10.0, v_min, 0.5, false, 1e-3) == -0.5);  // e_n = 3: clamped
  // In contact: gain from the schedule, clamp v_min.
  CHECK(c.update_auto(0.0, -10.0, v_min, 0.5, true, 1e-3) == doctest::Approx(2.0));
  CHECK(c.update_auto(-5.0, -10.0, v_min, 0.5, true, 1e-3) == doctest::Approx(0.2 * 0.5));
  CHECK(c.state.error == doctest::Approx(-0.5));
  CHECK(c.update_auto(-9.5, -10.0, v_min, 0.5, true, 1e-3) == doctest::Approx(0.2 * 0.05));
  CHECK(c.update_auto(-25.0, -10.0, v_min, 0.5, true, 1e-3) == -2.0);  // over-compressed
  CHECK(c.state.pv_prev == -25.0);
}

TEST_CASE("adaptive mode closes 30 % of the error per step on a spring bed") {
  // Plant: pv = -K x (no damping). u = -0.3 e/(K dt), so the next error is 0.7 e.
  const double target = 10.0, k_bed = 1e4, vmax = 1.0, dt = 1e-3;
  ServoController c;
  double x = -1e-3, pv = -k_bed * x;  // the bed pushes the wall away: e = -10 - 10 = -20
  double e = -target - pv;
  for (int step = 0; step < 30; ++step) {
    const double u = c.update_adaptive(pv, -target, k_bed, 0.0, 0.0, vmax, dt);
    CHECK(c.state.error == e);
    CHECK(u == doctest::Approx(-0.3 * e / (k_bed * dt)));
    CHECK(std::fabs(u) <= vmax);
    x += u * dt;
    pv = -k_bed * x;
    const double next = -target - pv;
    CHECK(next == doctest::Approx(0.7 * e));
    e = next;
  }
  CHECK(-pv == doctest::Approx(target).epsilon(1e-4));
}

TEST_CASE("adaptive mode: the damping term, the clamp, free flight and what it stores") {
  const double s = -10.0, vmax = 0.5, dt = 1e-3;
  SUBCASE("u = (gamma velocity - 0.3 e)/(K dt + gamma)") {
    ServoController c;
    // e = s - pv = -10 - (-8) = -2; K dt = 20, gamma = 5, velocity 0.2.
    const double u = c.update_adaptive(-8.0, s, 2e4, 5.0, 0.2, vmax, dt);
    CHECK(u == doctest::Approx((5.0 * 0.2 + 0.3 * 2.0) / 25.0));
    CHECK(c.state.output == u);
    CHECK(c.state.error == -2.0);
    CHECK(c.state.pv_prev == -8.0);
    CHECK(c.state.has_pv_prev);
  }
  SUBCASE("the step is clamped to out_max") {
    ServoController c;
    CHECK(c.update_adaptive(-1000.0, s, 10.0, 0.0, 0.0, vmax, dt) == -vmax);
    CHECK(c.update_adaptive(1000.0, s, 10.0, 0.0, 0.0, vmax, dt) == vmax);
  }
  SUBCASE("without contacts it cruises at out_max times the clamped relative error") {
    ServoController c;
    CHECK(c.update_adaptive(0.0, s, 0.0, 0.0, 0.3, vmax, dt) == doctest::Approx(0.5));
    CHECK(c.update_adaptive(-5.0, s, 0.0, 0.0, 0.3, vmax, dt) == doctest::Approx(0.25));
    CHECK(c.update_adaptive(-30.0, s, 0.0, 0.0, 0.3, vmax, dt) == -vmax);
    CHECK(c.update_adaptive(0.0, 10.0, 0.0, 0.0, 0.3, vmax, dt) == doctest::Approx(-0.5));
  }
  SUBCASE("the integral and the saturation flag are left alone") {
    ServoController c(ServoGains{1.0, 1.0, 0.0});
    c.update_pid(0.0, s, vmax, dt);  // saturates, winds the integral back
    const ServoControllerState before = c.state;
    REQUIRE(before.saturated);
    c.update_adaptive(-9.0, s, 1e4, 1.0, 0.0, vmax, dt);
    CHECK(c.state.integral == before.integral);
    CHECK(c.state.saturated == before.saturated);
    CHECK(c.gains.kp == 1.0);
  }
}

namespace {

// The P controller closed on a linear spring-damper bed, pv' = pv − K·u·dt − γ·(u − u_old),
// for `steps` steps from pv = 0: the largest |e| over the last 20 steps over |s|, and whether
// the wall ended reversing at ±out_max on every one of them (chatter).
struct LoopRun {
  double late_error = 0;
  bool chatter = true;
};
LoopRun close_loop(double kp, double out_max, double K, double gamma, double dt, double s) {
  ServoController c = pid(kp, 0, 0);
  double pv = 0, u_old = 0;
  LoopRun r;
  for (int step = 0; step < 400; ++step) {
    const double u = c.update_pid(pv, s, out_max, dt);
    if (step >= 380) {
      r.late_error = std::max(r.late_error, std::abs(s - pv) / std::abs(s));
      r.chatter = r.chatter && u * u_old < 0 && std::abs(u) >= 0.99 * out_max;
    }
    pv += -K * u * dt - gamma * (u - u_old);
    u_old = u;
  }
  return r;
}

}  // namespace

TEST_CASE("the servo loop index a + 2b < 2 separates settling from chatter") {
  // A bed of K = 2e5 N/m, γ = 1 kg/s under a 20 N target with vel_max 0.5 m/s, dt 2e-5 s.
  const double K = 2e5, gamma = 1.0, dt = 2e-5, s = 20.0, out_max = 0.5;
  const ServoLoopGain unit = servo_loop_gain(1.0, out_max, K, gamma, dt, s);
  CHECK(unit.stiffness_term == doctest::Approx(0.1));  // kp·vmax·K·dt/|s|
  CHECK(unit.damping_term == doctest::Approx(0.025));  // kp·vmax·γ/|s|
  const double kp_limit = 2.0 / unit.index();          // index 2
  for (double f : {0.5, 0.9}) {
    CAPTURE(f);
    const LoopRun r = close_loop(f * kp_limit, out_max, K, gamma, dt, s);
    CHECK(r.late_error < 1e-6);
    CHECK_FALSE(r.chatter);
  }
  for (double f : {1.1, 2.0}) {
    CAPTURE(f);
    const LoopRun r = close_loop(f * kp_limit, out_max, K, gamma, dt, s);
    CHECK(r.chatter);
  }
  // Without damping the old rule a < 1 is the monotone bound and a < 2 the stable one; the
  // damping term is what makes a bed with a = 0.33 chatter.
  const ServoLoopGain damped = servo_loop_gain(1.0, out_max, K, 3.0 * gamma * 20, dt, s);
  CHECK(damped.stiffness_term < 1.0);
  CHECK(damped.index() > 2.0);
  CHECK(close_loop(1.0, out_max, K, 3.0 * gamma * 20, dt, s).chatter);
}
