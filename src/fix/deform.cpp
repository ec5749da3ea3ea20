#include "fix/deform.h"

#include <fmt/format.h>
#include <cmath>

#include "util/error.h"

namespace servodem::fix {

namespace {

constexpr double two_pi = 2.0 * M_PI;

bool has_length(DeformStyle s) { return s != DeformStyle::none && s != DeformStyle::volume; }

// LAMMPS' links of a `volume` dimension to the others (set once from the styles).
void link_volume(DeformParams& p) {
  for (int i = 0; i < 3; ++i) {
    DeformDim& d = p.dims[static_cast<std::size_t>(i)];
    if (d.style != DeformStyle::volume) continue;
    const int o1 = (i + 1) % 3, o2 = (i + 2) % 3;
    const DeformStyle s1 = p.dims[static_cast<std::size_t>(o1)].style;
    const DeformStyle s2 = p.dims[static_cast<std::size_t>(o2)].style;
    const auto invalid = [&] {
      script_error(d.span,
                   "fix deform volume setting is invalid: 'volume' keeps the volume while another "
                   "dimension is set by final, delta, scale, vel, erate, trate, wiggle or "
                   "variable");
    };
    if (s1 == DeformStyle::none) {
      if (!has_length(s2)) invalid();
      d.volume_kind = DeformDim::VolumeKind::one_from_one;
      d.fixed = o1;
      d.dynamic1 = o2;
    } else if (s2 == DeformStyle::none) {
      if (!has_length(s1)) invalid();
      d.volume_kind = DeformDim::VolumeKind::one_from_one;
      d.fixed = o2;
      d.dynamic1 = o1;
    } else if (s1 == DeformStyle::volume) {
      if (!has_length(s2)) invalid();
      d.volume_kind = DeformDim::VolumeKind::two_from_one;
      d.fixed = o1;
      d.dynamic1 = o2;
    } else if (s2 == DeformStyle::volume) {
      if (!has_length(s1)) invalid();
      d.volume_kind = DeformDim::VolumeKind::two_from_one;
      d.fixed = o2;
      d.dynamic1 = o1;
    } else {
      d.volume_kind = DeformDim::VolumeKind::one_from_two;
      d.dynamic1 = o1;
      d.dynamic2 = o2;
    }
  }
}

std::string variable_name(script::ArgReader& args, std::string_view what) {
  const script::Word& w = args.next(what);
  if (w.text.rfind("v_", 0) != 0 || w.text.size() == 2)
    args.fail(w, fmt::format("expected {}, got '{}'", what, w.text));
  return w.text.substr(2);
}

}  // namespace

DeformParams parse_deform(FixArgs& a, const core::Box& box) {
  script::ArgReader& args = a.args;
  DeformParams p;
  p.every = args.integer("N, the steps between box changes");
  if (p.every <= 0) args.fail(args.previous(), "fix deform: N must be a positive number of steps");
  bool any = false;
  while (!args.done()) {
    const std::string& word = args.peek().text;
    if (word == "xy" || word == "xz" || word == "yz")
      args.fail(args.peek(),
                fmt::format("fix deform tilt factors require triclinic box: servodem's boxes are "
                            "orthogonal, so '{}' cannot change",
                            word));
    if (word != "x" && word != "y" && word != "z") break;
    const script::Word& dim_word = args.next("a dimension");
    DeformDim& d = p.dims[static_cast<std::size_t>(word[0] - 'x')];
    d = DeformDim{};
    d.span = dim_word.span;
    const std::string style = args.choice(
        "a deform style",
        {"final", "delta", "scale", "vel", "erate", "trate", "volume", "wiggle", "variable"});
    if (style == "final") {
      d.style = DeformStyle::final;
      d.a = args.number("the final lo bound [m]");
      d.b = args.number("the final hi bound [m]");
    } else if (style == "delta") {
      d.style = DeformStyle::delta;
      d.a = args.number("the change of the lo bound [m]");
      d.b = args.number("the change of the hi bound [m]");
    } else if (style == "scale") {
      d.style = DeformStyle::scale;
      d.a = args.number("the scale factor");
    } else if (style == "vel") {
      d.style = DeformStyle::vel;
      d.a = args.number("the velocity of the box length [m/s]");
    } else if (style == "erate") {
      d.style = DeformStyle::erate;
      d.a = args.number("the engineering strain rate [1/s]");
    } else if (style == "trate") {
      d.style = DeformStyle::trate;
      d.a = args.number("the true strain rate [1/s]");
    } else if (style == "volume") {
      d.style = DeformStyle::volume;
    } else if (style == "wiggle") {
      d.style = DeformStyle::wiggle;
      d.a = args.number("the amplitude [m]");
      d.b = args.number("the period [s]");
      if (d.b <= 0.0) args.fail(args.previous(), "fix deform wiggle: the period must be > 0");
    } else {
      d.style = DeformStyle::variable;
      d.length_variable = variable_name(args, "v_name of the length change [m]");
      d.rate_variable = variable_name(args, "v_name of its rate [m/s]");
    }
    any = true;
  }
  if (!any) args.fail_expected("a dimension to deform (x, y or z)");
  while (!args.done()) {
    const std::string key = args.choice("a fix deform keyword", {"remap", "units", "flip"});
    if (key == "remap") {
      const std::string r = args.choice("'x', 'v' or 'none'", {"x", "v", "none"});
      p.remap = r == "x" ? DeformRemap::x : (r == "v" ? DeformRemap::v : DeformRemap::none);
      if (p.remap == DeformRemap::v)
        args.fail(args.previous(),
                  "fix deform remap v is not supported by servodem (it changes the velocities "
                  "of particles crossing a periodic boundary); use remap x or remap none");
    } else if (key == "units") {
      const std::string u = args.choice("'box' or 'lattice'", {"box", "lattice"});
      if (u == "lattice")
        args.fail(args.previous(), "servodem has no lattice: use 'units box' (the default)");
    } else {
      p.flip = args.yes_no();
    }
  }
  for (int i = 0; i < 3; ++i) {
    const DeformDim& d = p.dims[static_cast<std::size_t>(i)];
    if (d.style != DeformStyle::none && (box.shrink_wrapped(i, 0) || box.shrink_wrapped(i, 1)))
      script_error(d.span,
                   fmt::format("cannot use fix deform on a shrink-wrapped boundary ({} is {})",
                               char('x' + i), box.boundary_text()));
  }
  link_volume(p);
  return p;
}

void plan_deform(const DeformParams& p, DeformRamp& r) {
  // The whole ramp's duration [s] (LAMMPS: endstep − beginstep).
  const double delt = static_cast<double>(r.end - r.begin) * r.dt;
  for (int i = 0; i < 3; ++i) {
    const DeformDim& d = p.dims[static_cast<std::size_t>(i)];
    const double lo = r.lo_start[i], hi = r.hi_start[i];
    double& lo_stop = r.lo_stop[i];
    double& hi_stop = r.hi_stop[i];
    lo_stop = lo;
    hi_stop = hi;
    switch (d.style) {
      case DeformStyle::final:
        lo_stop = d.a;
        hi_stop = d.b;
        break;
      case DeformStyle::delta:
        lo_stop = lo + d.a;
        hi_stop = hi + d.b;
        break;
      case DeformStyle::scale:
        lo_stop = 0.5 * (lo + hi) - 0.5 * d.a * (hi - lo);
        hi_stop = 0.5 * (lo + hi) + 0.5 * d.a * (hi - lo);
        break;
      case DeformStyle::vel:
        lo_stop = lo - 0.5 * delt * d.a;
        hi_stop = hi + 0.5 * delt * d.a;
        break;
      case DeformStyle::erate:
        lo_stop = lo - 0.5 * delt * d.a * (hi - lo);
        hi_stop = hi + 0.5 * delt * d.a * (hi - lo);
        if (hi_stop <= lo_stop)
          setup_error(fmt::format("final box dimension due to fix deform is < 0.0: {} erate {} "
                                  "1/s over {} s shrinks the side below zero",
                                  char('x' + i), d.a, delt),
                      d.span);
        break;
      case DeformStyle::trate:
        lo_stop = 0.5 * (lo + hi) - 0.5 * ((hi - lo) * std::exp(d.a * delt));
        hi_stop = 0.5 * (lo + hi) + 0.5 * ((hi - lo) * std::exp(d.a * delt));
        break;
      case DeformStyle::wiggle:
        lo_stop = lo - 0.5 * d.a * std::sin(two_pi * delt / d.b);
        hi_stop = hi + 0.5 * d.a * std::sin(two_pi * delt / d.b);
        break;
      default:
        break;
    }
  }
}

void deform_targets(const DeformParams& p, const DeformRamp& r, std::int64_t step,
                    const std::array<double, 3>& length_change, Vec3& lo, Vec3& hi) {
  // Fraction of the ramp done (0 for a run of no steps), then the time since its start [s].
  double delta = static_cast<double>(step - r.begin);
  if (delta != 0.0) delta /= static_cast<double>(r.end - r.begin);
  const double delt = static_cast<double>(step - r.begin) * r.dt;
  for (int i = 0; i < 3; ++i) {
    const DeformDim& d = p.dims[static_cast<std::size_t>(i)];
    const double lo0 = r.lo_start[i], hi0 = r.hi_start[i];
    switch (d.style) {
      case DeformStyle::none:
      case DeformStyle::volume:
        break;
      case DeformStyle::trate:
        lo[i] = 0.5 * (lo0 + hi0) - 0.5 * ((hi0 - lo0) * std::exp(d.a * delt));
        hi[i] = 0.5 * (lo0 + hi0) + 0.5 * ((hi0 - lo0) * std::exp(d.a * delt));
        break;
      case DeformStyle::wiggle:
        lo[i] = lo0 - 0.5 * d.a * std::sin(two_pi * delt / d.b);
        hi[i] = hi0 + 0.5 * d.a * std::sin(two_pi * delt / d.b);
        break;
      case DeformStyle::variable:
        lo[i] = lo0 - 0.5 * length_change[static_cast<std::size_t>(i)];
        hi[i] = hi0 + 0.5 * length_change[static_cast<std::size_t>(i)];
        break;
      default:
        lo[i] = lo0 + delta * (r.lo_stop[i] - lo0);
        hi[i] = hi0 + delta * (r.hi_stop[i] - hi0);
        break;
    }
  }
  // Volume-keeping sides, from the targets just set (in LAMMPS' arithmetic order).
  for (int i = 0; i < 3; ++i) {
    const DeformDim& d = p.dims[static_cast<std::size_t>(i)];
    if (d.style != DeformStyle::volume) continue;
    const double mid = 0.5 * (r.lo_start[i] + r.hi_start[i]);
    const double len1 = hi[d.dynamic1] - lo[d.dynamic1];
    double half = 0;
    switch (d.volume_kind) {
      case DeformDim::VolumeKind::one_from_one:
        half = 0.5 * (r.vol_start / len1 / (r.hi_start[d.fixed] - r.lo_start[d.fixed]));
        break;
      case DeformDim::VolumeKind::one_from_two:
        half = 0.5 * (r.vol_start / len1 / (hi[d.dynamic2] - lo[d.dynamic2]));
        break;
      case DeformDim::VolumeKind::two_from_one:
        half = 0.5 * std::sqrt(r.vol_start / len1 / (r.hi_start[d.fixed] - r.lo_start[d.fixed]) *
                               (r.hi_start[i] - r.lo_start[i]));
        break;
    }
    lo[i] = mid - half;
    hi[i] = mid + half;
  }
}

Deform::Deform(std::string fix_id, std::uint32_t group_bit, DeformParams params,
               const core::Box& box)
    : core::Fix(std::move(fix_id), "deform", group_bit), params_(std::move(params)) {
  lo_initial_ = box.lo;
  hi_initial_ = box.hi;
  vol_initial_ = box.volume();
}

void Deform::init(core::Simulation& sim) {
  int count = 0;
  for (const auto& f : sim.fixes) count += f->style == "deform";
  if (count > 1) setup_error("more than one fix deform", defined_at);
  for (const DeformDim& d : params_.dims) {
    if (d.style != DeformStyle::variable) continue;
    for (const std::string* name : {&d.length_variable, &d.rate_variable})
      if (!sim.variables || !sim.variables->is_equal_style(*name))
        setup_error(fmt::format("fix {} deform: variable '{}' does not exist or is not "
                                "equal-style",
                                id, *name),
                    d.span);
  }
  planned_ = true;
  if (restored_) {
    restored_ = false;
    // A file written before its ramp ended (inside a run, or between the chunks of `run …
    // every`): the ramp goes on, so the continued run is the uninterrupted one. A finished
    // ramp is followed by one of the next run's own, as in one script.
    if (sim.step >= restored_ramp_.begin && sim.step < restored_ramp_.end) {
      ramp_ = restored_ramp_;
      ramp_.dt = sim.dt;
      return;
    }
  }
  // A run of its own starts from the current box; a `run … start S` after the first from
  // the box when the fix was defined (LAMMPS).
  ramp_.begin = sim.ramp_begin;
  ramp_.end = sim.ramp_end;
  ramp_.dt = sim.dt;
  if (sim.run_first_step == sim.ramp_begin) {
    ramp_.lo_start = sim.box.lo;
    ramp_.hi_start = sim.box.hi;
    ramp_.vol_start = sim.box.volume();
  } else {
    ramp_.lo_start = lo_initial_;
    ramp_.hi_start = hi_initial_;
    ramp_.vol_start = vol_initial_;
  }
  plan_deform(params_, ramp_);
}

void Deform::end_of_step(core::Simulation& sim) {
  if (sim.step % params_.every != 0) return;
  std::array<double, 3> length_change{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    if (params_.dims[static_cast<std::size_t>(i)].style == DeformStyle::variable)
      length_change[static_cast<std::size_t>(i)] =
          sim.variables->evaluate_equal(params_.dims[static_cast<std::size_t>(i)].length_variable);
  core::Box& box = sim.box;
  Vec3 lo = box.lo, hi = box.hi;
  deform_targets(params_, ramp_, sim.step, length_change, lo, hi);
  if (params_.remap == DeformRemap::x) {
    // Affine map of the group into the new box, through fractional coordinates as LAMMPS'
    // x2lamda / lamda2x compute them.
    const Vec3 old_lo = box.lo;
    const Vec3 inv{1.0 / box.length(0), 1.0 / box.length(1), 1.0 / box.length(2)};
    const Vec3 len = hi - lo;
    core::Particles& p = sim.particles;
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (!(p.mask[k] & groupbit)) continue;
      Vec3& x = p.x[k];
      for (int d = 0; d < 3; ++d) {
        if (params_.dims[static_cast<std::size_t>(d)].style == DeformStyle::none) continue;
        x[d] = len[d] * (inv[d] * (x[d] - old_lo[d])) + lo[d];
      }
    }
  }
  for (int d = 0; d < 3; ++d) {
    if (params_.dims[static_cast<std::size_t>(d)].style == DeformStyle::none) continue;
    box.lo[d] = lo[d];
    box.hi[d] = hi[d];
  }
}

void Deform::write_restart(core::StateWriter& out) const {
  out.put_bool(planned_);
  out.put_vec3(ramp_.lo_start);
  out.put_vec3(ramp_.hi_start);
  out.put_double(ramp_.vol_start);
  out.put_vec3(ramp_.lo_stop);
  out.put_vec3(ramp_.hi_stop);
  out.put_i64(ramp_.begin);
  out.put_i64(ramp_.end);
  out.put_vec3(lo_initial_);
  out.put_vec3(hi_initial_);
  out.put_double(vol_initial_);
}

void Deform::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: deform section version {} is newer than this servodem reads (1)",
                         in.what(), version));
  const bool planned = in.get_bool();
  DeformRamp r;
  r.lo_start = in.get_vec3();
  r.hi_start = in.get_vec3();
  r.vol_start = in.get_double();
  r.lo_stop = in.get_vec3();
  r.hi_stop = in.get_vec3();
  r.begin = in.get_i64();
  r.end = in.get_i64();
  const Vec3 lo_initial = in.get_vec3(), hi_initial = in.get_vec3();
  const double vol_initial = in.get_double();
  const auto finite = [](const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(r.lo_start) || !finite(r.hi_start) || !finite(r.lo_stop) || !finite(r.hi_stop) ||
      !finite(lo_initial) || !finite(hi_initial) || !std::isfinite(r.vol_start) ||
      !std::isfinite(vol_initial) || r.end < r.begin)
    io_error(fmt::format("{}: fix {} holds a non-finite box or an impossible ramp", in.what(), id));
  lo_initial_ = lo_initial;
  hi_initial_ = hi_initial;
  vol_initial_ = vol_initial;
  restored_ = planned;
  restored_ramp_ = r;
}

std::unique_ptr<core::Fix> make_deform(FixArgs& a) {
  return std::make_unique<Deform>(a.id, a.groupbit, parse_deform(a, a.sim.box), a.sim.box);
}

}  // namespace servodem::fix
