#include "fix/mesh_surface_stress_servo.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

const std::vector<std::string>& servo_keyword_names() {
  static const std::vector<std::string> names{"com", "ctrlPV", "axis", "target_val", "vel_max",
                                              "kp",  "ki",     "kd",   "mode",       "ratio"};
  return names;
}

namespace {

// A gain (kp, ki or kd) as the next word; `what` names it in the "expected …" error. Checked
// as it is read, so the caret points at the negative one.
double read_gain(script::ArgReader& args, std::string_view name, std::string_view what) {
  const double k = args.number(what);
  if (k < 0) args.fail(args.previous(), fmt::format("'{}' must be >= 0, got {}", name, k));
  return k;
}

// PID mode needs a gain that is not zero; `where` is the last gain written.
void check_gains(ServoMode mode, const contact::ServoGains& g, const SourceSpan& where) {
  if (mode == ServoMode::pid && g.kp == 0 && g.ki == 0 && g.kd == 0)
    script_error(where, "kp, ki and kd are all zero: the wall would never move");
}

// Consumes the setting `keyword` at the reader (the word there may carry fix_modify's
// `servo/` prefix) and its values into `s`, with the checks of servo.md "Errors"; false if
// `keyword` names no setting. The fix line and fix_modify both read settings here.
bool parse_servo_setting(script::ArgReader& args, std::string_view keyword, ServoSettings& s) {
  const script::Word& w = args.peek();
  if (keyword == "com") {
    args.next("com");
    s.com_span = w.span;
    s.com = args.vec3("a com coordinate");
    s.has_com = true;
  } else if (keyword == "ctrlPV") {
    args.next("ctrlPV");
    s.quantity = args.choice("the controlled quantity", {"force", "torque"}) == "torque"
                     ? ServoQuantity::torque
                     : ServoQuantity::force;
    s.has_ctrl = true;
  } else if (keyword == "axis") {
    args.next("axis");
    s.axis_span = w.span;
    for (auto& c : s.axis) c = args.number_or_variable("an axis component (a number or v_name)");
    s.has_axis = true;
  } else if (keyword == "target_val") {
    args.next("target_val");
    s.target = args.number_or_variable("a target value (a number or v_name)");
    s.target_span = s.target.span;
    if (!s.target.is_variable() && s.target.value == 0.0)
      args.fail(args.previous(), "'target_val' (desired force/torque) has to be != 0.0");
    s.has_target = true;
  } else if (keyword == "vel_max") {
    args.next("vel_max");
    s.vel_max = args.number("a maximum wall speed");
    s.vel_max_span = args.previous().span;
    if (!(s.vel_max > 0)) args.fail(args.previous(), "vel_max > 0 required");
    s.has_vel_max = true;
  } else if (keyword == "mode") {
    args.next("mode");
    s.mode_span = w.span;
    // `adaptive` is servodem's own (LIGGGHTS 3.8 aborts on it); the fix notes it once.
    s.mode = args.choice("a servo mode", {"auto", "adaptive"}) == "auto" ? ServoMode::automatic
                                                                         : ServoMode::adaptive;
  } else if (keyword == "ratio") {
    args.next("ratio");
    s.ratio = args.number("a ratio");
    s.ratio_span = args.previous().span;
    if (!(s.ratio > 0)) args.fail(args.previous(), "'ratio' must be > 0");
    s.has_ratio = true;
  } else {
    return false;
  }
  return true;
}

}  // namespace

bool parse_servo_keyword(script::ArgReader& args, ServoParams& p) {
  if (args.done()) return false;
  const script::Word& w = args.peek();
  const std::string word = w.text;
  if (word == "kp" || word == "ki" || word == "kd") {
    args.next(word);
    (word == "kp" ? p.gains.kp : (word == "ki" ? p.gains.ki : p.gains.kd)) =
        read_gain(args, word, "a number");
    p.gain_span = args.previous().span;
    return true;
  }
  if (word == "dim")
    args.fail(w,
              "the servo keyword 'dim' was replaced by 'axis' in LIGGGHTS 3.0; write 'axis x y z'");
  return parse_servo_setting(args, word, p.settings);
}

void check_servo_params(const FixArgs& a, const ServoParams& params) {
  const ServoSettings& p = params.settings;
  const auto missing = [&](const char* what, const char* example) {
    a.args.fail(a.style, fmt::format("fix {} mesh/surface/stress/servo: missing '{}' ({})", a.id,
                                     what, example));
  };
  if (!p.has_com) missing("com", "the wall centre, e.g. 'com 0 0 0.04'");
  if (!p.has_ctrl) missing("ctrlPV", "'ctrlPV force' or 'ctrlPV torque'");
  if (!p.has_axis) missing("axis", "e.g. 'axis 0 0 1'");
  if (!p.has_vel_max) missing("vel_max", "the largest wall speed, e.g. 'vel_max 0.5'");
  bool all_numbers = true;
  double len2 = 0;
  for (const auto& c : p.axis) {
    all_numbers = all_numbers && !c.is_variable();
    len2 += c.value * c.value;
  }
  if (all_numbers && len2 == 0.0) script_error(p.axis_span, "the servo 'axis' has zero length");
  if (p.mode == ServoMode::automatic && !p.has_ratio)
    script_error(
        p.mode_span,
        "'mode auto' needs 'ratio R' (the in-contact step as a fraction of the smallest radius)");
  check_gains(p.mode, params.gains, params.gain_span.valid() ? params.gain_span : a.style.span);
}

MeshSurfaceStressServo::MeshSurfaceStressServo(FixArgs& a, MeshParams mesh_params,
                                               StressParams stress_params, ServoParams servo)
    : MeshSurface(a, std::move(mesh_params), stress_params, "mesh/surface/stress/servo"),
      servo_(std::move(servo.settings)),
      controller_(servo.gains) {
  state_.centre = servo_.com;
  state_.centre_origin = servo_.com;
  reference_point_ = servo_.com;  // torque is always taken about the wall centre
  if (!servo_.axis[0].is_variable() && !servo_.axis[1].is_variable() &&
      !servo_.axis[2].is_variable()) {
    state_.axis = Vec3{servo_.axis[0].value, servo_.axis[1].value, servo_.axis[2].value};
    state_.axis /= norm(state_.axis);
  }
  // LIGGGHTS 3.8 accepts a servo without a target: its controller output stays 0, so the wall
  // stands still and measures. Users rely on that; accept it and say what it means.
  if (!servo_.has_target)
    a.sim.warn(located_text(
        a.style.span,
        fmt::format("fix {} mesh/surface/stress/servo has no 'target_val': this wall never moves "
                    "(as in LIGGGHTS 3.8); f_{}[1..6] still report the force and torque on it. "
                    "Add 'target_val V' (or 'fix_modify {} target_val V') to servo it",
                    id, id, id)));
  warn_far_com(a.sim);
  if (servo_.mode == ServoMode::adaptive)
    a.sim.console.extension_note("mode adaptive", servo_.mode_span);
  if (params_.verbose && !params_.transforms.empty())
    a.sim.console.warning(
        fmt::format("fix {}: 'com' refers to the mesh after scale/move/rotate", id));
}

Vec3 MeshSurfaceStressServo::evaluate_axis(core::Simulation& sim) const {
  Vec3 a;
  for (int k = 0; k < 3; ++k) {
    const auto& c = servo_.axis[static_cast<std::size_t>(k)];
    a[k] = c.is_variable() ? sim.variables->evaluate_equal(c.variable) : c.value;
  }
  const double len = norm(a);
  if (!(len > 0) || !std::isfinite(len))
    runtime_error(fmt::format(
        "fix {}: the servo axis evaluated to ({}, {}, {}) at step {}; it must be finite and "
        "non-zero",
        id, a.x, a.y, a.z, sim.step));
  return a / len;
}

double MeshSurfaceStressServo::evaluate_target(core::Simulation& sim) const {
  if (!servo_.has_target) return 0.0;  // a measuring wall
  if (!servo_.target.is_variable()) return servo_.target.value;
  const double t = sim.variables->evaluate_equal(servo_.target.variable);
  if (t == 0.0 || !std::isfinite(t))
    runtime_error(fmt::format(
        "fix {}: target_val variable '{}' evaluated to {} at step {}; it must be finite and "
        "!= 0",
        id, servo_.target.variable, t, sim.step));
  return t;
}

void MeshSurfaceStressServo::init(core::Simulation& sim) {
  const std::string name = fmt::format("fix {} mesh/surface/stress/servo", id);
  count_movers(sim);
  if (used_by_wall.empty())
    setup_error(
        fmt::format(
            "{}: the servo wall needs a contact model; use the mesh in a 'fix … wall/gran … mesh "
            "n_meshes 1 meshes {}'",
            name, id),
        defined_at);
  if (mover_count() > 1)
    setup_error(fmt::format("{}: another fix (move/mesh) also moves this mesh; the servo does not "
                            "allow superposition "
                            "with moving mesh fixes",
                            name),
                defined_at);
  for (std::string& w : pending_warnings_) sim.warn(std::move(w));
  pending_warnings_.clear();
  check_placement(sim);
  run_updates_ = 0;
  run_touched_ = false;
  run_start_centre_ = state_.centre;
  run_start_angle_ = state_.angle;
  auto check_variable = [&](const script::NumberOrVariable& v) {
    if (v.is_variable() && (!sim.variables || !sim.variables->is_equal_style(v.variable)))
      setup_error(
          fmt::format("{}: variable '{}' does not exist or is not equal-style", name, v.variable),
          v.span);
  };
  check_variable(servo_.target);
  for (const auto& c : servo_.axis) check_variable(c);
  state_.axis = evaluate_axis(sim);
  // Largest distance of a node from the axis line through the centre [m].
  // From the original nodes and centre: the same at every run start, wherever the wall is.
  r_max_ = 0;
  for (int t = 0; t < mesh_.size(); ++t)
    for (int k = 0; k < 3; ++k)
      r_max_ =
          std::max(r_max_, norm(cross(state_.axis, mesh_.node_orig(t, k) - state_.centre_origin)));
  const double skin = sim.neighbor.settings.skin;
  const double bound = skin / (2.0 * sim.dt);
  if (servo_.quantity == ServoQuantity::torque && r_max_ == 0.0)
    setup_error(fmt::format("{}: all mesh nodes are located on the rotation axis", name),
                defined_at);
  if (!(servo_.vel_max < bound))
    setup_error(fmt::format("{}: vel_max = {} must be below skin/(2*dt) = {} (skin {}, dt {}), so "
                            "the mesh moves less "
                            "than half the skin per step",
                            name, servo_.vel_max, bound, skin, sim.dt),
                servo_.vel_max_span);
  out_max_ = servo_.quantity == ServoQuantity::torque ? servo_.vel_max / r_max_ : servo_.vel_max;
  set_motion_projection(servo_.quantity == ServoQuantity::force ? MotionProjection::translation
                                                                : MotionProjection::rotation,
                        state_.axis, state_.centre);
  // Smallest radius in the fix group; particles may not exist yet (insertion later).
  double r_min = 0;
  bool any = false;
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    if (sim.particles.mask[i] & groupbit) {
      r_min = any ? std::min(r_min, sim.particles.radius[i]) : sim.particles.radius[i];
      any = true;
    }
  if (servo_.mode == ServoMode::automatic) {
    const double v_min = any ? servo_.ratio * r_min / sim.dt : servo_.vel_max;
    if (any && !(v_min < bound))
      setup_error(fmt::format("{}: the in-contact speed ratio*r_min/dt = {:.6g} must be below "
                              "skin/(2*dt) = {} (ratio {}, "
                              "r_min {}, dt {})",
                              name, v_min, bound, servo_.ratio, r_min, sim.dt),
                  servo_.ratio_span);
    v_min_ = servo_.quantity == ServoQuantity::torque ? v_min / r_max_ : v_min;
  }
}

void MeshSurfaceStressServo::setup(core::Simulation& sim) {
  set_node_velocities();
  check_loop_gain(sim);
}

void MeshSurfaceStressServo::set_node_velocities() {
  mesh_.zero_velocities();
  if (!state_.integrating || state_.velocity == 0.0) return;
  if (servo_.quantity == ServoQuantity::force)
    mesh_.add_rigid_velocity(state_.velocity * state_.axis, Vec3{}, state_.centre);
  else
    mesh_.add_rigid_velocity(Vec3{}, state_.velocity * state_.axis, state_.centre);
}

void MeshSurfaceStressServo::initial_integrate(core::Simulation& sim) {
  if (!state_.integrating) return;
  if (servo_.quantity == ServoQuantity::force) {
    state_.centre += sim.dt * state_.velocity * state_.axis;
    // Place the nodes from their origin by the total displacement: no round-off creep.
    mesh_.place_translated(state_.centre - state_.centre_origin);
  } else {
    state_.angle += sim.dt * state_.velocity;
    mesh_.place_rotated(state_.axis, state_.centre, state_.angle);
  }
  reference_point_ = state_.centre;
  set_motion_projection(servo_.quantity == ServoQuantity::force ? MotionProjection::translation
                                                                : MotionProjection::rotation,
                        state_.axis, state_.centre);
  // A wall driven out of the box has passed through the bed: the target was out of reach.
  check_inside_box(sim, [this, &sim] { return out_of_box_consequence(sim); });
}

void MeshSurfaceStressServo::final_integrate(core::Simulation& sim) {
  if (!state_.integrating || !servo_.has_target) {
    state_.velocity = 0;
    set_node_velocities();
    return;
  }
  const Vec3 axis_now =
      (servo_.axis[0].is_variable() || servo_.axis[1].is_variable() || servo_.axis[2].is_variable())
          ? evaluate_axis(sim)
          : state_.axis;
  ++run_updates_;
  run_touched_ = run_touched_ || contact_count() > 0;
  const double set_point = -evaluate_target(sim);
  const double pv =
      dot(servo_.quantity == ServoQuantity::force ? total_force_ : total_torque_, axis_now);
  if (!std::isfinite(pv))
    runtime_error(fmt::format("fix {}: the wall force became non-finite at step {}", id, sim.step));
  double u = 0;
  switch (servo_.mode) {
    case ServoMode::pid:
      u = controller_.update_pid(pv, set_point, out_max_, sim.dt);
      break;
    case ServoMode::automatic:
      // "Particles in reach" from this step's geometry (within one skin of the mesh), not from
      // the neighbour list: the list's build step must not change the wall's motion.
      u = controller_.update_auto(pv, set_point, v_min_, out_max_, in_reach_count() > 0, sim.dt);
      break;
    case ServoMode::adaptive:
      u = controller_.update_adaptive(pv, set_point, stiffness_sum(), damping_sum(),
                                      state_.velocity, out_max_, sim.dt);
      break;
  }
  state_.axis = axis_now;
  watch_chatter(sim);
  state_.velocity = u;
  state_.last_pv = pv;
  set_node_velocities();
}

double MeshSurfaceStressServo::vector(core::Simulation& sim, int i) {
  using C = ServoColumn;
  switch (static_cast<C>(i)) {
    case C::force_x:
    case C::force_y:
    case C::force_z:
    case C::torque_x:
    case C::torque_y:
    case C::torque_z:
      return MeshSurface::vector(sim, i);  // the reference point is the wall centre
    case C::centre_x:
    case C::centre_y:
    case C::centre_z:
      return state_.centre[i - static_cast<int>(C::centre_x)];
    case C::centre_again_x:
    case C::centre_again_y:
    case C::centre_again_z:
      return state_.centre[i - static_cast<int>(C::centre_again_x)];
    case C::velocity:
      return state_.velocity;
    case C::angle:
      return state_.angle;
    case C::error:
      return controller_.state.error;
    case C::integrating:
      break;
  }
  return state_.integrating ? 1.0 : 0.0;
}

std::vector<std::string> MeshSurfaceStressServo::modify_option_names() const {
  return {"integrate", "target_val", "ctrlParam", "vel_max", "ratio"};
}

bool MeshSurfaceStressServo::modify_option(script::ArgReader& args) {
  if (args.done()) return false;
  std::string option = args.peek().text;
  const SourceSpan option_span = args.peek().span;
  if (option.rfind("servo/", 0) == 0) option = option.substr(6);
  if (option == "integrate") {
    args.next("integrate");
    state_.integrating = args.choice("'start' or 'stop'", {"start", "stop"}) == "start";
    if (!state_.integrating) {
      state_.velocity = 0;
      set_node_velocities();  // a wall that does not move does not damp as if it did
    }
  } else if (option == "ctrlParam") {
    args.next("ctrlParam");
    contact::ServoGains g;
    g.kp = read_gain(args, "kp", "kp");
    g.ki = read_gain(args, "ki", "ki");
    g.kd = read_gain(args, "kd", "kd");
    check_gains(servo_.mode, g, args.previous().span);
    controller_.gains = g;
    note_integral_reset("ctrlParam", option_span);
    controller_.reset_integral();
  } else if (option == "target_val" || option == "vel_max" || option == "ratio") {
    // The fix line's reader and checks; the settings change only once the value passed them.
    ServoSettings changed = servo_;
    parse_servo_setting(args, option, changed);
    servo_ = std::move(changed);
    if (option == "target_val") {
      note_integral_reset("target_val", option_span);
      controller_.reset_integral();
    }
  } else {
    return false;
  }
  return true;
}

namespace {

// The servo section's fields in file order: the one list that write and read both walk.
template <class Io, class Section>
void servo_section_fields(Io&& io, Section& s) {
  io(s.triangles);
  io(s.nodes_orig);
  io(s.servo.centre);
  io(s.servo.centre_origin);
  io(s.servo.velocity);
  io(s.servo.angle);
  io(s.servo.integrating);
  io(s.servo.axis);
  io(s.controller.integral);
  io(s.controller.pv_prev);
  io(s.controller.has_pv_prev);
  io(s.controller.output);
  io(s.controller.error);
  io(s.controller.saturated);
  io(s.total_force);
  io(s.total_torque);
  io(s.stiffness_sum);
  io(s.damping_sum);
  io(s.contacts);
  io(s.candidates);
  io(s.triangle_forces);
  io(s.servo.last_pv);
  io(s.servo.reversal_run);
  io(s.servo.chatter_warned);
}

template <class T>
[[maybe_unused]] inline constexpr bool no_encoding = false;  // used in discarded branches only

}  // namespace

void write_servo_section(core::StateWriter& out, const ServoSection& s) {
  servo_section_fields(
      [&out](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          out.put_bool(v);
        else if constexpr (std::is_same_v<T, std::int32_t>)
          out.put_i32(v);
        else if constexpr (std::is_same_v<T, std::int64_t>)
          out.put_i64(v);
        else if constexpr (std::is_same_v<T, double>)
          out.put_double(v);
        else if constexpr (std::is_same_v<T, Vec3>)
          out.put_vec3(v);
        else if constexpr (std::is_same_v<T, std::vector<Vec3>>)
          out.put_vec3s(v);
        else
          static_assert(no_encoding<T>, "a servo section field of a type with no encoding");
      },
      s);
}

ServoSection read_servo_section(core::StateReader& in) {
  ServoSection s;
  servo_section_fields(
      [&in](auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          v = in.get_bool();
        else if constexpr (std::is_same_v<T, std::int32_t>)
          v = in.get_i32();
        else if constexpr (std::is_same_v<T, std::int64_t>)
          v = in.get_i64();
        else if constexpr (std::is_same_v<T, double>)
          v = in.get_double();
        else if constexpr (std::is_same_v<T, Vec3>)
          v = in.get_vec3();
        else if constexpr (std::is_same_v<T, std::vector<Vec3>>)
          v = in.get_vec3s();
        else
          static_assert(no_encoding<T>, "a servo section field of a type with no encoding");
      },
      s);
  return s;
}

void MeshSurfaceStressServo::write_restart(core::StateWriter& out) const {
  ServoSection s;
  s.triangles = mesh_.size();
  s.nodes_orig.reserve(static_cast<std::size_t>(mesh_.size()) * 3);
  for (int t = 0; t < mesh_.size(); ++t)
    for (int k = 0; k < 3; ++k) s.nodes_orig.push_back(mesh_.node_orig(t, k));
  s.servo = state_;
  s.controller = controller_.state;
  s.total_force = total_force_;
  s.total_torque = total_torque_;
  s.stiffness_sum = stiffness_sum_;
  s.damping_sum = damping_sum_;
  s.contacts = contacts_;
  s.candidates = candidate_count;
  s.triangle_forces = triangle_force_;
  write_servo_section(out, s);
}

void MeshSurfaceStressServo::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: servo section version {} is newer than this servodem reads (1)",
                         in.what(), version));
  ServoSection s = read_servo_section(in);
  if (s.triangles != mesh_.size())
    setup_error(
        fmt::format("fix {}: the restart file holds a mesh of {} triangle(s) but '{}' has {}", id,
                    s.triangles, params_.file, mesh_.size()),
        defined_at);
  if (s.nodes_orig.size() != static_cast<std::size_t>(s.triangles) * 3)
    io_error(fmt::format("{}: mesh node count mismatch", in.what()));
  // A damaged file must not reach the mesh topology (which bins nodes by position) or the
  // controller with NaN, infinity or absurd coordinates [m].
  const auto sane = [](double value) { return std::isfinite(value) && std::abs(value) < 1e15; };
  const auto sane3 = [&](const Vec3& a) { return sane(a.x) && sane(a.y) && sane(a.z); };
  for (const Vec3& node : s.nodes_orig)
    if (!sane3(node))
      io_error(fmt::format("{}: fix {} holds a non-finite or impossible mesh node ({}, {}, {})",
                           in.what(), id, node.x, node.y, node.z));
  note_replaced_placement(s);  // before the nodes move into the restored mesh
  mesh::TriMesh restored(std::move(s.nodes_orig), mesh_.precision(), mesh_.curvature_cos());
  const ServoState& st = s.servo;
  const contact::ServoControllerState& c = s.controller;
  if (!sane3(st.centre) || !sane3(st.centre_origin) || !sane(st.velocity) || !sane(st.angle) ||
      !sane3(st.axis) || !(norm(st.axis) > 0) || !sane(c.integral) || !sane(c.pv_prev) ||
      !sane(c.output) || !sane(c.error) || !sane3(s.total_force) || !sane3(s.total_torque) ||
      !sane(s.stiffness_sum) || !sane(s.damping_sum))
    io_error(fmt::format("{}: fix {} holds a non-finite or impossible servo state", in.what(), id));
  // Every check passed: only now does the fix take the state.
  restored_ = true;
  restored_integral_ = c.integral;
  restored_from_ = in.what();
  mesh_ = std::move(restored);
  state_ = st;
  controller_.state = c;
  total_force_ = s.total_force;
  total_torque_ = s.total_torque;
  stiffness_sum_ = s.stiffness_sum;
  damping_sum_ = s.damping_sum;
  contacts_ = s.contacts;
  candidate_count = s.candidates;
  if (servo_.quantity == ServoQuantity::force)
    mesh_.place_translated(state_.centre - state_.centre_origin);
  else
    mesh_.place_rotated(state_.axis, state_.centre, state_.angle);
  reference_point_ = state_.centre;
  if (s.triangle_forces.size() == triangle_force_.size()) {
    triangle_force_ = std::move(s.triangle_forces);
    forced_all_ = true;
  }
}

std::unique_ptr<core::Fix> make_mesh_surface_stress_servo(FixArgs& a) {
  MeshParams mp;
  StressParams sp;
  sp.stress = true;
  ServoParams servo;
  while (!a.args.done()) {
    if (parse_mesh_keyword(a.args, mp) || parse_stress_keyword(a.args, sp) ||
        parse_servo_keyword(a.args, servo))
      continue;
    const script::Word& w = a.args.peek();
    std::vector<std::string> known = mesh_keyword_names();
    known.insert(known.end(), stress_keyword_names().begin(), stress_keyword_names().end());
    known.insert(known.end(), servo_keyword_names().begin(), servo_keyword_names().end());
    a.args.fail(w, fmt::format("unknown keyword '{}' for fix mesh/surface/stress/servo{}", w.text,
                               did_you_mean(w.text, known)));
  }
  check_mesh_params(a, mp, a.style);
  if (!sp.stress)
    a.args.fail(a.style,
                fmt::format("fix {} mesh/surface/stress/servo: stress = 'on' required", a.id));
  check_servo_params(a, servo);
  return std::make_unique<MeshSurfaceStressServo>(a, std::move(mp), sp, std::move(servo));
}

}  // namespace servodem::fix
