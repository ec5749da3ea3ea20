#include "fix/move.h"

#include <fmt/format.h>
#include <cmath>

#include "fix/integrated_once.h"
#include "util/error.h"

namespace servodem::fix {

namespace {

bool read_null(script::ArgReader& args) {
  if (!args.done() && args.peek().text == "NULL") {
    args.next("NULL");
    return true;
  }
  return false;
}

ForceComponent read_variable_or_null(script::ArgReader& args, std::string_view what) {
  ForceComponent c;
  if (read_null(args)) {
    c.kind = ForceComponent::Kind::none;
    c.span = args.previous().span;
    return c;
  }
  const script::Word& w = args.next(what);
  if (w.text.size() <= 2 || w.text.compare(0, 2, "v_") != 0)
    args.fail(w, fmt::format("expected {} after '{}', got '{}'", what,
                             args.words()[args.position() - 2].text, w.text));
  c.variable = w.text.substr(2);
  c.span = w.span;
  return c;
}

// Unwrapped position [m].
Vec3 unwrapped(const core::Simulation& sim, std::size_t i) {
  const core::Particles& p = sim.particles;
  Vec3 u;
  for (int d = 0; d < 3; ++d) u[d] = p.x[i][d] + p.image[i][d] * sim.box.length(d);
  return u;
}

}  // namespace

MoveParams parse_move(FixArgs& a) {
  script::ArgReader& args = a.args;
  MoveParams p;
  const std::string style = args.choice("a move style", {"linear", "wiggle", "rotate", "variable"});
  const char* axes[3] = {"x", "y", "z"};
  if (style == "linear" || style == "wiggle") {
    p.style = style == "linear" ? MoveParams::Style::linear : MoveParams::Style::wiggle;
    Vec3& target = style == "linear" ? p.velocity : p.amplitude;
    for (int d = 0; d < 3; ++d) {
      p.prescribed[static_cast<std::size_t>(d)] = !read_null(args);
      if (p.prescribed[static_cast<std::size_t>(d)])
        target[d] = args.number(fmt::format("{} {} in {} or NULL",
                                            style == "linear" ? "the velocity" : "the amplitude",
                                            axes[d], style == "linear" ? "m/s" : "m"));
    }
    if (style == "wiggle") p.period = args.number("the period in s");
  } else if (style == "rotate") {
    p.style = MoveParams::Style::rotate;
    p.point = args.vec3("a point of the axis in m");
    p.axis = args.vec3("an axis component");
    p.period = args.number("the period in s");
    const double len = norm(p.axis);
    if (len == 0.0) args.fail(args.previous(), "Zero length rotation vector with fix move");
    p.axis = Vec3{p.axis.x / len, p.axis.y / len, p.axis.z / len};
  } else {
    p.style = MoveParams::Style::variable;
    for (int d = 0; d < 3; ++d)
      p.displacement[static_cast<std::size_t>(d)] = read_variable_or_null(
          args, fmt::format("v_name of the displacement {} or NULL", axes[d]));
    for (int d = 0; d < 3; ++d)
      p.speed[static_cast<std::size_t>(d)] =
          read_variable_or_null(args, fmt::format("v_name of the velocity {} or NULL", axes[d]));
  }
  while (!args.done()) {
    args.choice("a move keyword", {"units"});
    if (args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
      args.fail(args.previous(),
                "units lattice needs a lattice, which granular scripts do not define; use units "
                "box (the default)");
  }
  return p;
}

Move::Move(std::string fix_id, std::uint32_t group_bit, MoveParams params, core::Simulation& sim)
    : core::Fix(std::move(fix_id), "move", group_bit), params_(std::move(params)) {
  if (params_.style == MoveParams::Style::wiggle || params_.style == MoveParams::Style::rotate)
    omega_ = 2.0 * M_PI / params_.period;
  time_origin_ = sim.step;
  const core::Particles& p = sim.particles;
  origin_.assign(p.size(), Vec3{});
  ids_ = p.id;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) origin_[i] = unwrapped(sim, i);
}

void Move::init(core::Simulation& sim) {
  warn_if_integrated_twice(sim, *this);
  if (params_.style == MoveParams::Style::variable) {
    resolve_force_components(sim, "move", params_.displacement.data(), 3);
    resolve_force_components(sim, "move", params_.speed.data(), 3);
  }
  sync(sim);
}

Vec3 Move::backed_up_origin(const core::Simulation& sim, std::size_t i) const {
  const core::Particles& p = sim.particles;
  Vec3 x0 = unwrapped(sim, i);
  if (sim.step == time_origin_) return x0;
  if (params_.style == MoveParams::Style::variable)
    runtime_error(
        fmt::format("Cannot add atoms to fix move variable (fix {}, particle {})", id, p.id[i]));
  const double delta = static_cast<double>(sim.step - time_origin_) * sim.dt;
  switch (params_.style) {
    case MoveParams::Style::linear:
      for (int d = 0; d < 3; ++d)
        if (params_.prescribed[static_cast<std::size_t>(d)]) x0[d] -= params_.velocity[d] * delta;
      break;
    case MoveParams::Style::wiggle: {
      const double sine = std::sin(omega_ * delta);
      for (int d = 0; d < 3; ++d)
        if (params_.prescribed[static_cast<std::size_t>(d)]) x0[d] -= params_.amplitude[d] * sine;
      break;
    }
    default: {
      // Turned back by -ω t about the axis; LIGGGHTS takes the wrapped position here.
      const double arg = -omega_ * delta;
      const double sine = std::sin(arg), cosine = std::cos(arg);
      const Vec3& r = params_.axis;
      const Vec3 d = p.x[i] - params_.point;
      const double ddotr = d.x * r.x + d.y * r.y + d.z * r.z;
      const Vec3 c{ddotr * r.x, ddotr * r.y, ddotr * r.z};
      const Vec3 a{d.x - c.x, d.y - c.y, d.z - c.z};
      const Vec3 b{r.y * a.z - r.z * a.y, r.z * a.x - r.x * a.z, r.x * a.y - r.y * a.x};
      for (int k = 0; k < 3; ++k) x0[k] = params_.point[k] + c[k] + (a[k] * cosine + b[k] * sine);
      break;
    }
  }
  return x0;
}

void Move::sync(core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  if (restored_.empty() && ids_ == p.id) return;
  std::unordered_map<core::ParticleId, Vec3> known;
  for (std::size_t k = 0; k < ids_.size(); ++k) known.emplace(ids_[k], origin_[k]);
  for (const auto& entry : restored_) known[entry.first] = entry.second;
  restored_.clear();
  origin_.assign(p.size(), Vec3{});
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const auto it = known.find(p.id[i]);
    origin_[i] = it != known.end() ? it->second : backed_up_origin(sim, i);
  }
  ids_ = p.id;
}

void Move::initial_integrate(core::Simulation& sim) {
  if (ids_.size() != sim.particles.size()) sync(sim);
  core::Particles& p = sim.particles;
  const double dt = sim.dt;
  const double dtf = 0.5 * dt;
  const double delta = static_cast<double>(sim.step - time_origin_) * dt;  // [s]
  const Vec3 length = sim.box.lengths();
  // Velocity Verlet for a component the motion leaves free.
  const auto kick_drift = [&](std::size_t i, int d) {
    const double dtfm = dtf / p.mass[i];
    p.v[i][d] += dtfm * p.f[i][d];
    p.x[i][d] += dt * p.v[i][d];
  };
  // Prescribed position, kept in the particle's current periodic image.
  const auto place = [&](std::size_t i, int d, double unwrapped_position) {
    p.x[i][d] = unwrapped_position - p.image[i][d] * length[d];
  };
  const std::size_t n = p.size();
  switch (params_.style) {
    case MoveParams::Style::linear:
      for (std::size_t i = 0; i < n; ++i) {
        if (!(p.mask[i] & groupbit)) continue;
        for (int d = 0; d < 3; ++d) {
          if (params_.prescribed[static_cast<std::size_t>(d)]) {
            p.v[i][d] = params_.velocity[d];
            place(i, d, origin_[i][d] + params_.velocity[d] * delta);
          } else {
            kick_drift(i, d);
          }
        }
      }
      break;
    case MoveParams::Style::wiggle: {
      const double arg = omega_ * delta;
      const double sine = std::sin(arg), cosine = std::cos(arg);
      for (std::size_t i = 0; i < n; ++i) {
        if (!(p.mask[i] & groupbit)) continue;
        for (int d = 0; d < 3; ++d) {
          if (params_.prescribed[static_cast<std::size_t>(d)]) {
            p.v[i][d] = params_.amplitude[d] * omega_ * cosine;
            place(i, d, origin_[i][d] + params_.amplitude[d] * sine);
          } else {
            kick_drift(i, d);
          }
        }
      }
      break;
    }
    case MoveParams::Style::rotate: {
      // x = P + C + A cos(ωt) + B sin(ωt): C the origin's projection on the axis, A the rest,
      // B = R × A; v = ω R × (A cos + B sin).
      const double arg = omega_ * delta;
      const double sine = std::sin(arg), cosine = std::cos(arg);
      const Vec3& r = params_.axis;
      const Vec3& pt = params_.point;
      for (std::size_t i = 0; i < n; ++i) {
        if (!(p.mask[i] & groupbit)) continue;
        const Vec3 d{origin_[i].x - pt.x, origin_[i].y - pt.y, origin_[i].z - pt.z};
        const double ddotr = d.x * r.x + d.y * r.y + d.z * r.z;
        const Vec3 c{ddotr * r.x, ddotr * r.y, ddotr * r.z};
        const Vec3 a{d.x - c.x, d.y - c.y, d.z - c.z};
        const Vec3 b{r.y * a.z - r.z * a.y, r.z * a.x - r.x * a.z, r.x * a.y - r.y * a.x};
        const Vec3 disp{a.x * cosine + b.x * sine, a.y * cosine + b.y * sine,
                        a.z * cosine + b.z * sine};
        for (int k = 0; k < 3; ++k) place(i, k, pt[k] + c[k] + disp[k]);
        p.v[i] =
            Vec3{omega_ * (r.y * disp.z - r.z * disp.y), omega_ * (r.z * disp.x - r.x * disp.z),
                 omega_ * (r.x * disp.y - r.y * disp.x)};
        p.omega[i] = Vec3{omega_ * r.x, omega_ * r.y, omega_ * r.z};
      }
      break;
    }
    case MoveParams::Style::variable: {
      evaluate_force_components(sim, params_.displacement.data(), 3);
      evaluate_force_components(sim, params_.speed.data(), 3);
      using Kind = ForceComponent::Kind;
      for (std::size_t i = 0; i < n; ++i) {
        if (!(p.mask[i] & groupbit)) continue;
        for (int d = 0; d < 3; ++d) {
          const ForceComponent& dx = params_.displacement[static_cast<std::size_t>(d)];
          const ForceComponent& vx = params_.speed[static_cast<std::size_t>(d)];
          if (vx.kind != Kind::none) p.v[i][d] = vx.at(i);
          if (dx.kind != Kind::none)
            place(i, d, origin_[i][d] + dx.at(i));
          else if (vx.kind != Kind::none)
            p.x[i][d] += dt * p.v[i][d];
          else
            kick_drift(i, d);
        }
      }
      break;
    }
  }
}

void Move::final_integrate(core::Simulation& sim) {
  std::array<bool, 3> free{};
  for (std::size_t d = 0; d < 3; ++d) {
    switch (params_.style) {
      case MoveParams::Style::linear:
      case MoveParams::Style::wiggle:
        free[d] = !params_.prescribed[d];
        break;
      case MoveParams::Style::rotate:
        free[d] = false;
        break;
      case MoveParams::Style::variable:
        free[d] = params_.displacement[d].kind == ForceComponent::Kind::none &&
                  params_.speed[d].kind == ForceComponent::Kind::none;
        break;
    }
  }
  if (!free[0] && !free[1] && !free[2]) return;
  core::Particles& p = sim.particles;
  const double dtf = 0.5 * sim.dt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const double dtfm = dtf / p.mass[i];
    for (int d = 0; d < 3; ++d)
      if (free[static_cast<std::size_t>(d)]) p.v[i][d] += dtfm * p.f[i][d];
  }
}

void Move::write_restart(core::StateWriter& w) const {
  w.put_i64(time_origin_);
  w.put_u64(ids_.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    w.put_i64(ids_[k]);
    w.put_vec3(origin_[k]);
  }
}

void Move::read_restart(core::StateReader& r, int /*version*/) {
  time_origin_ = r.get_i64();
  const std::uint64_t count = r.get_u64();
  restored_.clear();
  for (std::uint64_t k = 0; k < count; ++k) {
    const core::ParticleId pid = r.get_i64();
    restored_[pid] = r.get_vec3();
  }
  ids_.clear();  // the next sync takes the restored origins
}

std::unique_ptr<core::Fix> make_move(FixArgs& a) {
  return std::make_unique<Move>(a.id, a.groupbit, parse_move(a), a.sim);
}

}  // namespace servodem::fix
