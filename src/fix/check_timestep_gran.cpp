#include "fix/check_timestep_gran.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fix/mesh_surface.h"
#include "util/error.h"

namespace servodem::fix {

namespace {

// Per-type Young's modulus and Poisson ratio from fix property/global, or false.
bool per_type_materials(const core::Simulation& sim, std::vector<double>& y,
                        std::vector<double>& nu) {
  const core::GlobalProperty* py = sim.find_property("youngsModulus");
  const core::GlobalProperty* pn = sim.find_property("poissonsRatio");
  if (!py || !pn) return false;
  y = py->values;
  nu = pn->values;
  return !y.empty() && !nu.empty();
}

}  // namespace

TimestepEstimate estimate_timestep(const core::Simulation& sim, std::uint32_t groupbit,
                                   double vmax_floor) {
  TimestepEstimate e;
  std::vector<double> y, nu;
  e.have_materials = per_type_materials(sim, y, nu);
  const core::Particles& p = sim.particles;
  double v2max = 0;
  e.rayleigh = std::numeric_limits<double>::infinity();
  e.r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    e.have_particles = true;
    v2max = std::max(v2max, norm2(p.v[i]));
    e.r_min = std::min(e.r_min, p.radius[i]);
  }
  if (!e.have_particles) return e;
  e.v_particle = std::sqrt(v2max);
  for (const auto& f : sim.fixes)
    if (const auto* m = dynamic_cast<const MeshSurface*>(f.get())) {
      const mesh::TriMesh& mesh = m->mesh();
      for (int t = 0; t < mesh.size(); ++t)
        for (int k = 0; k < 3; ++k) e.v_mesh = std::max(e.v_mesh, norm(mesh.node_velocity(t, k)));
    }
  e.v_rel = std::max({2.0 * e.v_particle, e.v_particle + e.v_mesh, vmax_floor});
  if (!e.have_materials) return e;
  double hertz = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    const std::size_t t = static_cast<std::size_t>(p.type[i] - 1);
    if (t >= y.size() || t >= nu.size()) continue;
    const double r = p.radius[i], rho = p.density[i], yt = y[t], nut = nu[t];
    const double g = yt / (2.0 * (1.0 + nut));
    e.rayleigh =
        std::min(e.rayleigh, std::numbers::pi * r * std::sqrt(rho / g) / (0.1631 * nut + 0.8766));
    if (e.v_rel > 0) {
      // Self-collision estimate as LIGGGHTS makes it: full mass, R* = r/2, Y* = Y/(2(1-ν²)).
      const double y_eff = yt / (2.0 * (1.0 - nut * nut));
      const double m = p.mass[i];
      hertz = std::min(hertz, 2.87 * std::pow(m * m / (0.5 * r * y_eff * y_eff * e.v_rel), 0.2));
    }
  }
  e.hertz = std::isfinite(hertz) ? hertz : 0.0;
  return e;
}

std::string timestep_report_line(const core::Simulation& sim, const TimestepEstimate& e) {
  if (!e.have_particles || !e.have_materials || !std::isfinite(e.rayleigh)) return {};
  std::string line =
      fmt::format("Time step: dt = {:.4g} s is {:.3g} % of the Rayleigh time ({:.4g} s)", sim.dt,
                  100.0 * sim.dt / e.rayleigh, e.rayleigh);
  if (e.hertz > 0)
    line +=
        fmt::format(" and {:.3g} % of the Hertz time ({:.4g} s at a relative speed of {:.4g} m/s)",
                    100.0 * sim.dt / e.hertz, e.hertz, e.v_rel);
  else
    line += "; Hertz time not defined (no particle moves)";
  return line;
}

void report_timestep_at_run_start(core::Simulation& sim) {
  const TimestepEstimate e = estimate_timestep(sim);
  const std::string line = timestep_report_line(sim, e);
  if (line.empty()) return;
  sim.console.to_both(line + "\n");
  const double fr = sim.dt / e.rayleigh;
  if (fr > 0.2)
    sim.console.warning(
        fmt::format("time step {:.4g} s is {:.3g} % of the Rayleigh time {:.4g} s (more than 20 "
                    "%); contacts may be "
                    "unresolved. Lower the time step or see fix check/timestep/gran",
                    sim.dt, 100.0 * fr, e.rayleigh));
  if (e.hertz > 0 && sim.dt / e.hertz > 0.1)
    sim.console.warning(
        fmt::format("time step {:.4g} s is {:.3g} % of the Hertz time {:.4g} s (more than 10 %); "
                    "contacts may be "
                    "unresolved. Lower the time step or see fix check/timestep/gran",
                    sim.dt, 100.0 * sim.dt / e.hertz, e.hertz));
}

CheckTimestepParams parse_check_timestep_gran(FixArgs& a) {
  CheckTimestepParams p;
  script::ArgReader& args = a.args;
  const long long n = args.integer("a check interval N (steps)");
  if (n < 1) args.fail(args.previous(), fmt::format("check interval must be >= 1, got {}", n));
  p.every = n;
  p.fraction_rayleigh = args.number("the allowed fraction of the Rayleigh time");
  if (p.fraction_rayleigh <= 0)
    args.fail(args.previous(), "the fraction of the Rayleigh time must be > 0");
  p.fraction_hertz = args.number("the allowed fraction of the Hertz time");
  if (p.fraction_hertz <= 0)
    args.fail(args.previous(), "the fraction of the Hertz time must be > 0");
  while (!args.done()) {
    const std::string kw = args.choice("a check/timestep/gran keyword", {"warn", "error", "vmax"});
    if (kw == "warn") {
      p.warn = args.yes_no();
    } else if (kw == "error") {
      p.error = args.yes_no();
    } else {
      p.vmax = args.number("a velocity");
      if (p.vmax < 0) args.fail(args.previous(), "vmax must be >= 0");
    }
  }
  return p;
}

CheckTimestepGran::CheckTimestepGran(std::string fix_id, std::uint32_t group_bit,
                                     CheckTimestepParams p)
    : core::Fix(std::move(fix_id), "check/timestep/gran", group_bit), params_(p) {}

void CheckTimestepGran::init(core::Simulation& sim) {
  std::vector<double> y, nu;
  if (!per_type_materials(sim, y, nu))
    setup_error(fmt::format("fix {} check/timestep/gran needs youngsModulus and poissonsRatio "
                            "(fix property/global … peratomtype)",
                            id),
                defined_at);
}

void CheckTimestepGran::check(core::Simulation& sim) {
  const TimestepEstimate e = estimate_timestep(sim, groupbit, params_.vmax);
  if (!e.have_particles) return;
  const double dt = sim.dt;
  fractions_[0] = std::isfinite(e.rayleigh) ? dt / e.rayleigh : 0.0;
  fractions_[1] = e.hertz > 0 ? dt / e.hertz : 0.0;
  const double skin = sim.neighbor.settings.skin;
  fractions_[2] = skin > 0 ? e.v_rel * dt / skin : 0.0;
  if (!params_.warn && !params_.error) return;
  std::vector<std::string> problems;
  if (fractions_[0] > params_.fraction_rayleigh)
    problems.push_back(
        fmt::format("time-step is {:.4g} % of rayleigh time", 100.0 * fractions_[0]));
  if (fractions_[1] > params_.fraction_hertz)
    problems.push_back(fmt::format("time-step is {:.4g} % of hertz time", 100.0 * fractions_[1]));
  if (e.v_rel * dt > skin)
    problems.push_back(
        fmt::format("time step too large or skin too small - particles may travel a relative "
                    "distance of {:.4g} m per "
                    "time-step, but the skin is {:.4g} m",
                    e.v_rel * dt, skin));
  if (e.v_rel * dt > e.r_min)
    problems.push_back(
        fmt::format("time step way too large - particles move further than the minimum radius "
                    "({:.4g} m) in one step",
                    e.r_min));
  for (const std::string& msg : problems) {
    const std::string text =
        fmt::format("fix {} check/timestep/gran at step {}: {}", id, sim.step, msg);
    if (params_.error) runtime_error(text);
    sim.warn(text);
  }
}

std::unique_ptr<core::Fix> make_check_timestep_gran(FixArgs& a) {
  return std::make_unique<CheckTimestepGran>(a.id, a.groupbit, parse_check_timestep_gran(a));
}

}  // namespace servodem::fix
