// The servo fix built from fix lines without a script run: who moves the mesh, fix_modify
// through the fix line's reader, the named output columns, and a restart round trip.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "fix/mesh_surface.h"
#include "fix/mesh_surface_stress_servo.h"
#include "fix/move_mesh.h"
#include "script/lexer.h"
#include "util/console.h"
#include "util/error.h"

using namespace servodem;
using fix::MeshSurfaceStressServo;
using fix::ServoColumn;

namespace {

const std::string plate = std::string(SERVODEM_TEST_DATA) + "/mesh_plate.stl";
const std::string servo_line =
    "fix s all mesh/surface/stress/servo file " + plate +
    " type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp 0.3";

// The words of one line; they must outlive the reader over them.
struct Line {
  std::vector<script::Word> words;
  script::ArgReader args;
  explicit Line(const std::string& text)
      : words(lex(text)), args(words.at(0), {words.begin() + 1, words.end()}) {}
  static std::vector<script::Word> lex(const std::string& text) {
    auto file = SourceFile::from_text("in.test", text + "\n");
    script::LineReader reader(file);
    script::LogicalLine line;
    REQUIRE(reader.next(line));
    return script::words_of(line, nullptr);
  }
};

struct Scene {
  Console console;
  core::Simulation sim{console};
  Scene() {
    console.set_screen(nullptr);
    sim.box.defined = true;
    sim.box.lo = {-0.02, -0.02, 0.0};
    sim.box.hi = {0.02, 0.02, 0.06};
    sim.ntypes = 1;
  }
  // Runs `make` on the fix line `text` and adds the fix.
  template <class Make>
  core::Fix& add(const std::string& text, Make make) {
    Line l(text);
    const script::Word& id = l.args.next("an ID");
    const script::Word& group = l.args.next("a group");
    const script::Word& style = l.args.next("a style");
    fix::FixArgs a{sim, id.text, group.text, 1u, style, l.args, l.words.at(0).span, {}};
    sim.fixes.push_back(make(a));
    return *sim.fixes.back();
  }
  MeshSurfaceStressServo& add_servo(const std::string& id = "s") {
    std::string text = servo_line;
    text.replace(4, 1, id);
    return dynamic_cast<MeshSurfaceStressServo&>(add(text, fix::make_mesh_surface_stress_servo));
  }
  void remove(const std::string& id) {
    std::erase_if(sim.fixes, [&](const auto& f) { return f->id == id; });
  }
};

// The message of the error `f` throws, or "no error".
template <class F>
std::string error_message(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.message();
  }
  return "no error";
}

// Applies every option of a `fix_modify s …` line.
void modify(MeshSurfaceStressServo& servo, const std::string& options) {
  Line l("fix_modify s " + options);
  l.args.next("an ID");
  while (!l.args.done()) {
    const bool known = servo.modify_option(l.args);  // errors propagate to the caller
    REQUIRE(known);
  }
}

}  // namespace

TEST_CASE("servo fix: the mover count is taken in one place, from the fixes that exist") {
  Scene scene;
  auto& mesh = dynamic_cast<fix::MeshSurface&>(
      scene.add("fix m all mesh/surface file " + plate + " type 1", fix::make_mesh_surface));
  auto& servo = scene.add_servo();
  scene.add("fix mv all move/mesh mesh s linear 0 0 -0.1", fix::make_move_mesh);
  scene.add("fix mw all move/mesh mesh m linear 0 0 0.1", fix::make_move_mesh);
  // Nothing is counted until a run start counts.
  CHECK(servo.mover_count() == 0);
  CHECK(mesh.mover_count() == 0);
  servo.count_movers(scene.sim);
  mesh.count_movers(scene.sim);
  CHECK(servo.mover_count() == 2);  // itself and mv
  CHECK(mesh.mover_count() == 1);
  CHECK(mesh.moving());
  // After unfix, the next count forgets the mover: no stale superposition error.
  scene.remove("mv");
  scene.remove("mw");
  servo.count_movers(scene.sim);
  mesh.count_movers(scene.sim);
  CHECK(servo.mover_count() == 1);
  CHECK(servo.moving());
  CHECK(mesh.mover_count() == 0);
  CHECK_FALSE(mesh.moving());
}

TEST_CASE("servo fix: fix_modify sets the settings and the controller's gains") {
  Scene scene;
  auto& servo = scene.add_servo();
  CHECK(servo.controller().gains.kp == 0.3);
  modify(servo, "target_val -5 servo/ctrlParam 0.1 0.2 0.3 servo/vel_max 0.25 ratio 0.5");
  CHECK(servo.settings().target.value == -5.0);
  CHECK(servo.controller().gains.kp == 0.1);
  CHECK(servo.controller().gains.ki == 0.2);
  CHECK(servo.controller().gains.kd == 0.3);
  CHECK(servo.settings().vel_max == 0.25);
  CHECK(servo.settings().ratio == 0.5);
  modify(servo, "integrate stop");
  CHECK_FALSE(servo.state().integrating);
}

TEST_CASE("servo fix: a value fix_modify refuses changes nothing") {
  Scene scene;
  auto& servo = scene.add_servo();
  CHECK(error_message([&] { modify(servo, "vel_max 0"); }) == "vel_max > 0 required");
  CHECK(servo.settings().vel_max == 0.5);
  CHECK(error_message([&] { modify(servo, "target_val 0"); }) ==
        "'target_val' (desired force/torque) has to be != 0.0");
  CHECK(servo.settings().target.value == -20.0);
  CHECK(error_message([&] { modify(servo, "ratio -1"); }) == "'ratio' must be > 0");
  CHECK(error_message([&] { modify(servo, "ctrlParam 1 -1 0"); }) == "'ki' must be >= 0, got -1");
  CHECK(error_message([&] { modify(servo, "ctrlParam 0 0 0"); }) ==
        "kp, ki and kd are all zero: the wall would never move");
  CHECK(servo.controller().gains.kp == 0.3);
  CHECK(servo.controller().gains.ki == 0.0);
}

TEST_CASE("servo fix: the named output columns") {
  Scene scene;
  auto& servo = scene.add_servo();
  CHECK(servo.vector_size() == 16);
  const auto column = [&](ServoColumn c) { return servo.vector(scene.sim, static_cast<int>(c)); };
  CHECK(static_cast<int>(ServoColumn::centre_x) == 6);        // f_s[7]
  CHECK(static_cast<int>(ServoColumn::centre_again_x) == 9);  // f_s[10]
  CHECK(static_cast<int>(ServoColumn::integrating) == 15);    // f_s[16]
  CHECK(column(ServoColumn::centre_z) == 0.029);
  CHECK(column(ServoColumn::centre_again_z) == 0.029);
  CHECK(column(ServoColumn::force_z) == 0.0);
  CHECK(column(ServoColumn::velocity) == 0.0);
  CHECK(column(ServoColumn::integrating) == 1.0);
  modify(servo, "integrate stop");
  CHECK(column(ServoColumn::integrating) == 0.0);
  // LIGGGHTS 3.8 numbers 12 columns; [13..16] are servodem's.
  for (int i = 0; i < 16; ++i) CHECK(servo.is_extension_column(i) == (i >= 12));
}

TEST_CASE("servo fix: what write_restart writes, read_restart restores and writes again") {
  Scene scene;
  auto& first = scene.add_servo("s");
  modify(first, "integrate stop");
  core::StateWriter out;
  first.write_restart(out);
  auto& second = scene.add_servo("t");
  CHECK(second.state().integrating);
  core::StateReader in(out.bytes().data(), out.bytes().size(), "test.rst");
  second.read_restart(in, 1);
  CHECK(in.remaining() == 0);
  CHECK_FALSE(second.state().integrating);
  core::StateWriter again;
  second.write_restart(again);
  CHECK(again.bytes() == out.bytes());
  core::StateReader newer(out.bytes().data(), out.bytes().size(), "test.rst");
  CHECK(error_message([&] { second.read_restart(newer, 2); }) ==
        "test.rst: servo section version 2 is newer than this servodem reads (1)");
}

TEST_CASE("a plain mesh/surface says why it has no force output; a stress mesh says nothing") {
  Scene scene;
  auto& plain =
      scene.add("fix floor all mesh/surface file " + plate + " type 1", fix::make_mesh_surface);
  CHECK(plain.vector_size() == 0);
  CHECK(plain.vector_hint() ==
        "fix floor (mesh/surface) computes no force: its f_floor[1..9] (force, torque, reference "
        "point) need 'fix floor … mesh/surface/stress' (or 'stress on')");
  auto& stress = scene.add("fix top all mesh/surface/stress file " + plate + " type 1",
                           fix::make_mesh_surface);
  CHECK(stress.vector_size() == 9);
  CHECK(stress.vector_hint().empty());
}
