#pragma once
// A tiny two-body DEM integrator for the contact-law tests: velocity Verlet exactly as
// LIGGGHTS' fix nve/sphere (half kick with the old force, drift, new force, half kick).
// Body b is either a second sphere or, for wall laws, the plane z = 0 (particle above it).

#include <algorithm>
#include <array>

#include "contact/contact_law.h"

namespace servodem::contact::test {

struct Sphere {
  Vec3 x, v, w;    // position [m], velocity [m/s], angular velocity [rad/s]
  Vec3 f, t;       // force [N], torque [N m]
  double r = 0.0;  // radius [m]
  double m = 0.0;  // mass [kg]
};

inline Sphere make_sphere(double radius, double density, Vec3 x, Vec3 v) {
  Sphere s;
  s.r = radius;
  s.m = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
  s.x = x;
  s.v = v;
  return s;
}

struct ImpactLog {
  double peak_fn = 0.0;       // largest normal force kn·δn - γn·vn (no cohesion) [N]
  double peak_overlap = 0.0;  // [m]
  double t_start = -1.0;      // first time with δn > 0, interpolated [s]
  double t_end = -1.0;        // first time after the contact with δn ≤ 0, interpolated [s]
  int contact_steps = 0;
  bool separated = false;
};

// Geometry of a or (a,b) at the current state; returns false when not touching.
template <class Law>
bool contact_geometry(const Sphere& a, const Sphere& b, ContactGeometry& g, double& overlap) {
  if constexpr (Law::is_wall) {
    const double dist = a.x.z;
    overlap = a.r - dist;
    g.n = Vec3{0.0, 0.0, 1.0};
    g.delta_n = overlap;
    g.r_eff = a.r;
    g.m_eff = a.m;
    g.mi = a.m;
    g.mj = 0.0;
    g.ci = a.r - 0.5 * overlap;
    g.cj = 0.0;
    g.ri = a.r;
    g.rj = 0.0;
    g.dist = dist;
    g.v_rel = a.v;
    g.omega_i = a.w;
    g.omega_j = Vec3{};
  } else {
    const Vec3 d = a.x - b.x;
    const double dist = norm(d);
    overlap = a.r + b.r - dist;
    g.n = d / dist;
    g.delta_n = overlap;
    g.r_eff = a.r * b.r / (a.r + b.r);
    g.m_eff = a.m * b.m / (a.m + b.m);
    g.mi = a.m;
    g.mj = b.m;
    g.ci = a.r - 0.5 * overlap;
    g.cj = b.r - 0.5 * overlap;
    g.ri = a.r;
    g.rj = b.r;
    g.dist = dist;
    g.v_rel = a.v - b.v;
    g.omega_i = a.w;
    g.omega_j = b.w;
  }
  return overlap > 0.0;
}

// Runs a collision until the bodies separate (or max_steps). Spheres are updated in place.
template <class Law>
ImpactLog run_impact(const ModelSettings& s, const PairCoeffs& p, Sphere& a, Sphere& b, double dt,
                     int max_steps) {
  ImpactLog log;
  std::array<double, 6> history{};
  double* hist = Law::history_size > 0 ? history.data() : nullptr;
  const double dtf = 0.5 * dt;
  auto compute = [&](double& overlap) {
    a.f = a.t = b.f = b.t = Vec3{};
    ContactGeometry g;
    const bool touching = contact_geometry<Law>(a, b, g, overlap);
    if (!touching) {
      history.fill(0.0);
      return false;
    }
    ContactResult out;
    Law::evaluate(s, p, g, dt, hist, true, out);
    a.f = out.force_i;
    a.t = out.torque_i;
    b.f = -out.force_i;
    b.t = out.torque_j;
    log.peak_fn = std::max(log.peak_fn, out.fn);
    log.peak_overlap = std::max(log.peak_overlap, overlap);
    return true;
  };
  auto kick = [&](Sphere& q) {
    q.v += (dtf / q.m) * q.f;
    q.w += (dtf / (0.4 * q.r * q.r * q.m)) * q.t;
  };
  double overlap_prev = 0.0;
  compute(overlap_prev);
  for (int step = 1; step <= max_steps; ++step) {
    kick(a);
    a.x += dt * a.v;
    if constexpr (!Law::is_wall) {
      kick(b);
      b.x += dt * b.v;
    }
    double overlap = 0.0;
    const bool touching = compute(overlap);
    kick(a);
    if constexpr (!Law::is_wall) kick(b);
    const double t = step * dt;
    if (touching) {
      ++log.contact_steps;
      if (log.t_start < 0.0) log.t_start = t - dt * overlap / (overlap - overlap_prev);
    } else if (log.t_start >= 0.0) {
      log.t_end = t - dt * overlap / (overlap - overlap_prev);
      log.separated = true;
      return log;
    }
    overlap_prev = overlap;
  }
  return log;
}

}  // namespace servodem::contact::test
