// Every servo error that servo.md lists, pinned by its exact text: script errors at the word
// (exit 2), run-start setup errors at the fix line (exit 3), errors during a run (exit 4).
// Torque mode's "all mesh nodes on the axis" check cannot be reached from a script: such a
// mesh has only degenerate triangles, which the mesh reader refuses first.
#include <doctest/doctest.h>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// One sphere under a plate (tests/data/mesh_plate.stl, at z = 0.029 m) in a fixed box; each
// case appends its servo lines.
const std::string scene = R"X(units si
atom_style granular
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
create_atoms 1 single 0 0 0.005
set group all diameter 0.009 density 2500
neighbor 0.002 bin
)X" + scenes::contact_block() +
                          R"X(timestep 2.e-5
fix integr all nve/sphere
)X";

struct Case {
  const char* what;  ///< the rule of servo.md
  const char* tail;  ///< script lines after the scene
  int exit_code;
  const char* message;  ///< standard error, exactly
};

const Case cases[] = {
    {"unknown keyword, near name",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kpp 1
)X",
     2,
     R"X(in.bad:17:124: error: unknown keyword 'kpp' for fix mesh/surface/stress/servo, did you mean 'kp'?
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kpp 1
                                                                                                                           ^~~
)X"},
    {"a missing value",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max
)X",
     2,
     R"X(in.bad:17:119: error: expected a maximum wall speed after 'vel_max', got end of line
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max
                                                                                                                      ^
)X"},
    {"a value that is not a number",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max fast
)X",
     2,
     R"X(in.bad:17:120: error: expected a maximum wall speed after 'vel_max', got 'fast'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max fast
                                                                                                                       ^~~~
)X"},
    {"missing com",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:11: error: fix s mesh/surface/stress/servo: missing 'com' (the wall centre, e.g. 'com 0 0 0.04')
fix s all mesh/surface/stress/servo file plate.stl type 1 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
          ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"},
    {"missing ctrlPV",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 axis 0 0 1 target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:11: error: fix s mesh/surface/stress/servo: missing 'ctrlPV' ('ctrlPV force' or 'ctrlPV torque')
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 axis 0 0 1 target_val -20 vel_max 0.5
          ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"},
    {"missing axis",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:11: error: fix s mesh/surface/stress/servo: missing 'axis' (e.g. 'axis 0 0 1')
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force target_val -20 vel_max 0.5
          ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"},
    {"missing vel_max",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20
)X",
     2,
     R"X(in.bad:17:11: error: fix s mesh/surface/stress/servo: missing 'vel_max' (the largest wall speed, e.g. 'vel_max 0.5')
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20
          ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"},
    {"dim is gone",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force dim z target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:86: error: the servo keyword 'dim' was replaced by 'axis' in LIGGGHTS 3.0; write 'axis x y z'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force dim z target_val -20 vel_max 0.5
                                                                                     ^~~
)X"},
    {"axis of zero length",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 0 target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:86: error: the servo 'axis' has zero length
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 0 target_val -20 vel_max 0.5
                                                                                     ^~~~
)X"},
    {"target_val 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val 0 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:108: error: 'target_val' (desired force/torque) has to be != 0.0
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val 0 vel_max 0.5
                                                                                                           ^
)X"},
    {"vel_max 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0
)X",
     2,
     R"X(in.bad:17:120: error: vel_max > 0 required
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0
                                                                                                                       ^
)X"},
    {"vel_max < 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max -1
)X",
     2,
     R"X(in.bad:17:120: error: vel_max > 0 required
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max -1
                                                                                                                       ^~
)X"},
    {"a negative gain",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp 0.3 kd -1e-5
)X",
     2,
     R"X(in.bad:17:134: error: 'kd' must be >= 0, got -1e-05
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp 0.3 kd -1e-5
                                                                                                                                     ^~~~~
)X"},
    {"all gains 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp 0 ki 0 kd 0
)X",
     2,
     R"X(in.bad:17:137: error: kp, ki and kd are all zero: the wall would never move
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp 0 ki 0 kd 0
                                                                                                                                        ^
)X"},
    {"mode auto without ratio",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto
)X",
     2,
     R"X(in.bad:17:124: error: 'mode auto' needs 'ratio R' (the in-contact step as a fraction of the smallest radius)
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto
                                                                                                                           ^~~~
)X"},
    {"ratio <= 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto ratio 0
)X",
     2,
     R"X(in.bad:17:140: error: 'ratio' must be > 0
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto ratio 0
                                                                                                                                           ^
)X"},
    {"an unknown mode",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode manual
)X",
     2,
     R"X(in.bad:17:129: error: expected a servo mode after 'mode', got 'manual'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode manual
                                                                                                                                ^~~~~~
note: allowed: auto, adaptive
)X"},
    {"an unknown ctrlPV",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV stress axis 0 0 1 target_val -20 vel_max 0.5
)X",
     2,
     R"X(in.bad:17:80: error: expected the controlled quantity after 'ctrlPV', got 'stress'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV stress axis 0 0 1 target_val -20 vel_max 0.5
                                                                               ^~~~~~
note: allowed: force, torque
)X"},
    {"run start: vel_max at the bound skin/(2 dt)",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 50
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
run 10
)X",
     3,
     R"X(in.bad:17:120: error: fix s mesh/surface/stress/servo: vel_max = 50 must be below skin/(2*dt) = 50 (skin 0.002, dt 2e-05), so the mesh moves less than half the skin per step
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 50
                                                                                                                       ^~
)X"},
    {"run start: auto in-contact cap at the bound",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto ratio 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
run 10
)X",
     3,
     R"X(in.bad:17:140: error: fix s mesh/surface/stress/servo: the in-contact speed ratio*r_min/dt = 112.5 must be below skin/(2*dt) = 50 (ratio 0.5, r_min 0.0045, dt 2e-05)
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 mode auto ratio 0.5
                                                                                                                                           ^~~
)X"},
    {"run start: the mesh is not used by a wall/gran",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
run 10
)X",
     3,
     R"X(in.bad:17:1: error: fix s mesh/surface/stress/servo: the servo wall needs a contact model; use the mesh in a 'fix … wall/gran … mesh n_meshes 1 meshes s'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
^~~
)X"},
    {"run start: another fix moves the mesh",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
fix mv all move/mesh mesh s linear 0 0 -0.1
run 10
)X",
     3,
     R"X(in.bad:17:1: error: fix s mesh/surface/stress/servo: another fix (move/mesh) also moves this mesh; the servo does not allow superposition with moving mesh fixes
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
^~~
)X"},
    {"run start: a target variable that does not exist",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val v_nope vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
run 10
)X",
     3,
     R"X(in.bad:17:108: error: fix s mesh/surface/stress/servo: variable 'nope' does not exist or is not equal-style
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val v_nope vel_max 0.5
                                                                                                           ^~~~~~
)X"},
    {"run start: an axis variable that is not equal-style",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 v_az target_val -20 vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
variable az atom z
run 10
)X",
     3,
     R"X(in.bad:17:95: error: fix s mesh/surface/stress/servo: variable 'az' does not exist or is not equal-style
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 v_az target_val -20 vel_max 0.5
                                                                                              ^~~~
)X"},
    {"during a run: a target variable evaluates to 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val v_tt vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
variable tt equal (step<5)*(-20)
run 10
)X",
     4,
     R"X(error: fix s: target_val variable 'tt' evaluated to -0 at step 5; it must be finite and != 0
)X"},
    {"during a run: a target variable evaluates to infinity",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val v_tt vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
variable tt equal -20*exp(1000*(step>3))
run 10
)X",
     4,
     R"X(error: fix s: target_val variable 'tt' evaluated to -inf at step 4; it must be finite and != 0
)X"},
    {"during a run: an axis component makes a zero axis",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 v_az target_val -20 vel_max 0.5
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
variable az equal (step<5)
run 10
)X",
     4,
     R"X(error: fix s: the servo axis evaluated to (0, 0, 0) at step 5; it must be finite and non-zero
)X"},
    {"during a run: the wall leaves the box (target of the wrong sign)",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val 20 vel_max 0.5 kp 1
fix w all wall/gran model hertz tangential history mesh n_meshes 1 meshes s
run 10000
)X",
     4,
     R"X(error: fix s: triangle 1 of 'plate.stl' left the box through the fixed boundary zhi = 0.06 m at step 2001 (its centroid is at (0.0163333333, -0.0163333333, 0.06) m). No particle touches the servo wall, so it moved towards target_val 20 at up to vel_max; check the target's sign (a negative target moves the wall along -axis)
)X"},
    {"fix_modify: unknown option, listing the valid ones",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s bogus 1
)X",
     2,
     R"X(in.bad:18:14: error: unknown fix_modify option 'bogus' for fix s (mesh/surface/stress/servo); valid options: energy, integrate, target_val, ctrlParam, vel_max, ratio
fix_modify s bogus 1
             ^~~~~
)X"},
    {"fix_modify: integrate takes start or stop",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s integrate pause
)X",
     2,
     R"X(in.bad:18:24: error: expected 'start' or 'stop' after 'integrate', got 'pause'
fix_modify s integrate pause
                       ^~~~~
note: allowed: start, stop
)X"},
    {"fix_modify: target_val 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s target_val 0
)X",
     2,
     R"X(in.bad:18:25: error: 'target_val' (desired force/torque) has to be != 0.0
fix_modify s target_val 0
                        ^
)X"},
    {"fix_modify: servo/vel_max <= 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s servo/vel_max -1
)X",
     2,
     R"X(in.bad:18:28: error: vel_max > 0 required
fix_modify s servo/vel_max -1
                           ^~
)X"},
    {"fix_modify: ctrlParam with a negative gain",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s ctrlParam 1 -1 0
)X",
     2,
     R"X(in.bad:18:26: error: 'ki' must be >= 0, got -1
fix_modify s ctrlParam 1 -1 0
                         ^~
)X"},
    {"fix_modify: ctrlParam all zero",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s servo/ctrlParam 0 0 0
)X",
     2,
     R"X(in.bad:18:34: error: kp, ki and kd are all zero: the wall would never move
fix_modify s servo/ctrlParam 0 0 0
                                 ^
)X"},
    {"fix_modify: ratio <= 0",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s ratio 0
)X",
     2,
     R"X(in.bad:18:20: error: 'ratio' must be > 0
fix_modify s ratio 0
                   ^
)X"},
    {"fix_modify: a bad value after good options on one line",
     R"X(fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.029 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5
fix_modify s integrate stop target_val -5 servo/ctrlParam 0.1 0 0 vel_max 0
)X",
     2,
     R"X(in.bad:18:75: error: vel_max > 0 required
fix_modify s integrate stop target_val -5 servo/ctrlParam 0.1 0 0 vel_max 0
                                                                          ^
)X"},
};

}  // namespace

TEST_CASE("servo: every error of servo.md has its exact message and exit code") {
  for (const Case& c : cases) {
    e2e::TempDir dir;
    dir.copy_from_repo("tests/data/mesh_plate.stl", "plate.stl");
    dir.write("in.bad", std::string(scene) + c.tail);
    const auto r = e2e::run(dir, {"-in", "in.bad", "-log", "none", "-screen", "none"});
    CAPTURE(c.what);
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.err == c.message);
  }
}
