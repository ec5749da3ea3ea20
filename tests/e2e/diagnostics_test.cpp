// Diagnostics of the simulation commands: bad input → the exact message (file:line:col,
// the line, a caret under the word, notes) and exit code. Script errors exit 2, I/O 5.
#include <doctest/doctest.h>

#include "e2e_support.h"

namespace {
struct Case {
  const char* script;
  int exit_code;
  const char* message;
};
const Case cases[] = {
    {R"X(units metal
)X",
     2,
     R"X(in.0:1:7: error: units metal is not consistent with granular models; use si or cgs
units metal
      ^~~~~
)X"},
    {R"X(units si
atom_style granular
boundary f f x
)X",
     2,
     R"X(in.1:3:14: error: unknown boundary style 'x'; expected p, f, s or m
boundary f f x
             ^
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 2 boxx
)X",
     2,
     R"X(in.2:2:14: error: create_box: region 'boxx' does not exist, did you mean 'box'?
create_box 2 boxx
             ^~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 3 single 0.5 0.5 0.5
)X",
     2,
     R"X(in.3:3:14: error: atom type 3 is outside 1..1
create_atoms 3 single 0.5 0.5 0.5
             ^
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix g all gravty 9.81 vector 0 0 -1
)X",
     2,
     R"X(in.4:3:11: error: unknown fix style 'gravty', did you mean 'gravity'?
fix g all gravty 9.81 vector 0 0 -1
          ^~~~~~
note: allowed: adapt, addforce, ave/time, check/timestep/gran, deform, freeze, gravity, insert/pack, insert/rate/region, insert/stream, massflow/mesh, mesh/surface, mesh/surface/planar, mesh/surface/stress, mesh/surface/stress/servo, move, move/mesh, nve, nve/limit, nve/sphere, particledistribution/discrete, particledistribution/discrete/numberbased, particletemplate/sphere, print, property/atom, property/global, setforce, viscous, wall/gran
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix g all gravity 9.81 vector 0 0 0
)X",
     2,
     R"X(in.5:3:35: error: gravity direction vector = 0
fix g all gravity 9.81 vector 0 0 0
                                  ^
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix g nobody gravity 9.81 vector 0 0 -1
)X",
     2,
     R"X(in.6:3:7: error: unknown group 'nobody'
fix g nobody gravity 9.81 vector 0 0 -1
      ^~~~~~
)X"},
    {R"X(timestep -1
)X",
     2,
     R"X(in.7:1:10: error: the time step must be > 0
timestep -1
         ^~
)X"},
    {R"X(neighbor 0.001 bins
)X",
     2,
     R"X(in.8:1:16: error: expected a neighbor style after '0.001', got 'bins', did you mean 'bin'?
neighbor 0.001 bins
               ^~~~
note: allowed: bin, nsq, multi
)X"},
    {R"X(thermo_style custom step atoms kineng
)X",
     2,
     R"X(in.9:1:32: error: unknown thermo keyword 'kineng'
thermo_style custom step atoms kineng
                               ^~~~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
run 10.5
)X",
     2,
     R"X(in.10:3:5: error: expected the number of steps after 'run', got '10.5'
run 10.5
    ^~~~
)X"},
    {R"X(unfix nothing
)X",
     2,
     R"X(in.11:1:7: error: could not find fix ID 'nothing' to delete
unfix nothing
      ^~~~~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
set atom 1 diameter -1
)X",
     2,
     R"X(in.12:3:21: error: invalid diameter in set command (must be >= 0)
set atom 1 diameter -1
                    ^~
)X"},
    {R"X(pair_style gran model hertzz
)X",
     2,
     R"X(in.13:1:23: error: expected a normal model after 'model', got 'hertzz', did you mean 'hertz'?
pair_style gran model hertzz
                      ^~~~~~
note: allowed: hertz, hooke, hertz/stiffness, hooke/stiffness
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix w all wall/gran model hertz tangential history primitive type 2 zplane 0
)X",
     2,
     R"X(in.14:3:67: error: 1 <= type <= max type as defined in create_box (1) required, got 2
fix w all wall/gran model hertz tangential history primitive type 2 zplane 0
                                                                  ^
)X"},
    {R"X(run 10
)X",
     2,
     R"X(in.15:1:1: error: run: no simulation box yet; define one with create_box or read_data first
run 10
^~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
run 10
run 5
create_box 1 box
)X",
     2,
     R"X(in.16:5:1: error: cannot create_box after the simulation box is defined
create_box 1 box
^~~~~~~~~~
)X"},
    {R"X(region box block 1 0 0 1 0 1
)X",
     2,
     R"X(in.17:1:20: error: illegal region block: xlo > xhi
region box block 1 0 0 1 0 1
                   ^
)X"},
    {R"X(read_data missing.data
)X",
     5,
     R"X(in.18:1:11: error: cannot open data file 'missing.data': No such file or directory
read_data missing.data
          ^~~~~~~~~~~~
)X"},
    {R"X(thermo_modify lost sometimes
)X",
     2,
     R"X(in.19:1:20: error: expected a lost policy after 'lost', got 'sometimes'
thermo_modify lost sometimes
                   ^~~~~~~~~
note: allowed: ignore, warn, error
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix_modify nofix integrate stop
)X",
     2,
     R"X(in.20:3:12: error: could not find fix_modify ID 'nofix'
fix_modify nofix integrate stop
           ^~~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
compute c all reduce max zz
)X",
     2,
     R"X(in.21:3:26: error: expected a per-particle field, c_ID, f_ID or v_name, got 'zz', did you mean 'z'?
compute c all reduce max zz
                         ^~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp fast
)X",
     2,
     R"X(in.22:3:126: error: expected a number after 'kp', got 'fast'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val -20 vel_max 0.5 kp fast
                                                                                                                             ^~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val -20
)X",
     2,
     R"X(in.23:3:11: error: fix s mesh/surface/stress/servo: missing 'vel_max' (the largest wall speed, e.g. 'vel_max 0.5')
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val -20
          ^~~~~~~~~~~~~~~~~~~~~~~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 0 target_val 5 vel_max 0.5
)X",
     2,
     R"X(in.24:3:85: error: the servo 'axis' has zero length
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 0 target_val 5 vel_max 0.5
                                                                                    ^~~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force dim z target_val 5 vel_max 0.5
)X",
     2,
     R"X(in.25:3:85: error: the servo keyword 'dim' was replaced by 'axis' in LIGGGHTS 3.0; write 'axis x y z'
fix s all mesh/surface/stress/servo file plate.stl type 1 com 0 0 0.04 ctrlPV force dim z target_val 5 vel_max 0.5
                                                                                    ^~~
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all mesh/surface/stress/servo file nothere.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val 5 vel_max 0.5
)X",
     5,
     R"X(in.26:3:42: error: fix s: mesh file 'nothere.stl' not found
fix s all mesh/surface/stress/servo file nothere.stl type 1 com 0 0 0.04 ctrlPV force axis 0 0 1 target_val 5 vel_max 0.5
                                         ^~~~~~~~~~~
)X"},
    {R"X(variable mode string yes
if "${mode} == yes" then "print yes"
)X",
     2,
     R"X(in.27:2:5: error: unknown thermo keyword 'yes' in formula
if "${mode} == yes" then "print yes"
    ^~~~~~~
note: expanded from '${mode}'; variable 'mode' defined at in.27:1:10
note: if compares numbers, as in LIGGGHTS 3.8 (which has no string comparison): give the choice a number, e.g. `variable use_servo equal 1` and `if "${use_servo} == 1" then ...`
)X"},
    // Styles LIGGGHTS 3.8 has and servodem does not yet: said so, with the allowed list.
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix f all spring
)X",
     2,
     R"X(in.28:3:11: error: LIGGGHTS 3.8 has 'fix spring'; servodem does not yet
fix f all spring
          ^~~~~~
note: allowed: adapt, addforce, ave/time, check/timestep/gran, deform, freeze, gravity, insert/pack, insert/rate/region, insert/stream, massflow/mesh, mesh/surface, mesh/surface/planar, mesh/surface/stress, mesh/surface/stress/servo, move, move/mesh, nve, nve/limit, nve/sphere, particledistribution/discrete, particledistribution/discrete/numberbased, particletemplate/sphere, print, property/atom, property/global, setforce, viscous, wall/gran
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
compute c all msd
)X",
     2,
     R"X(in.29:3:15: error: LIGGGHTS 3.8 has 'compute msd'; servodem does not yet
compute c all msd
              ^~~
note: allowed: com, contact/atom, erotate/sphere, ke, pair/gran/local, pe, property/atom, reduce, reduce/region, stress/atom, temp, wall/gran/local
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
region r wedge z 0 0 1 0 0 1
)X",
     2,
     R"X(in.30:3:10: error: LIGGGHTS 3.8 has 'region wedge'; servodem does not yet
region r wedge z 0 0 1 0 0 1
         ^~~~~
note: allowed: block, cone, cylinder, intersect, plane, prism, sphere, union
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
dump d all custum 1 out.txt id
)X",
     2,
     R"X(in.31:3:12: error: expected a dump style after 'all', got 'custum', did you mean 'custom'?
dump d all custum 1 out.txt id
           ^~~~~~
note: allowed: custom, custom/vtk, local, local/gran/vtk, mesh/stl, mesh/vtk, stl, xyz
)X"},
    {R"X(displace_atoms all move 0 0 1
)X",
     2,
     R"X(in.32:1:1: error: LIGGGHTS 3.8 has 'displace_atoms'; servodem does not yet
displace_atoms all move 0 0 1
^~~~~~~~~~~~~~
note: allowed: atom_modify, atom_style, boundary, change_box, comm_modify, communicate, compute, compute_modify, create_atoms, create_box, delete_atoms, dump, dump_modify, echo, fix, fix_modify, group, hard_particles, if, include, jump, label, log, neigh_modify, neighbor, newton, next, pair_coeff, pair_style, print, processors, quit, read_data, read_restart, region, reset_timestep, restart, run, set, shell, soft_particles, thermo, thermo_log, thermo_modify, thermo_style, timestep, uncompute, undump, unfix, units, variable, velocity, write_data, write_restart
)X"},
    // The constraining fixes and integrators: LIGGGHTS 3.8's syntax, errors at the word.
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix l all nve/limit 0.001
)X",
     2,
     R"X(in.33:3:21: error: expected 'absolute' or 'radius_ratio' after 'nve/limit', got '0.001'
fix l all nve/limit 0.001
                    ^~~~~
note: allowed: absolute, radius_ratio
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix a all addforce 1 0 0 every 5
)X",
     2,
     R"X(in.34:3:26: error: expected an addforce keyword after '0', got 'every'
fix a all addforce 1 0 0 every 5
                         ^~~~~
note: allowed: region, energy
)X"},
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
fix s all setforce NULL 0 x
)X",
     2,
     R"X(in.35:3:27: error: expected the force fz, NULL or v_name after '0', got 'x'
fix s all setforce NULL 0 x
                          ^
)X"},
    // A command split over two lines without its '&': the next line's first word is no command.
    {"region box block 0 1 0 1 0 1\ncreate_box 1 box\nfix g all gravity 9.81\n\tvector 0 0 -1\n", 2,
     R"X(in.36:3:23: error: expected a gravity style after '9.81', got end of line
fix g all gravity 9.81
                      ^
note: line 4 starts with 'vector', which is no command: a missing '&' at the end of line 3?
)X"},
    // mesh/vtk writes .vtk and .vtp only (LIGGGHTS 3.8 refuses other names too).
    {R"X(region box block 0 1 0 1 0 1
create_box 1 box
dump d all mesh/vtk 5 m_*.txt stress
)X",
     2,
     R"X(in.37:3:23: error: dump mesh/vtk writes legacy VTK to '.vtk' and VTK XML PolyData to '.vtp' files; name the file accordingly
dump d all mesh/vtk 5 m_*.txt stress
                      ^~~~~~~
)X"},
    // A lost particle under 'thermo_modify lost error': which one, where, and why.
    {R"X(units si
atom_style granular
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2.e-5
create_atoms 1 single 0.01 0 0.005
set group all diameter 0.009 density 2500
velocity all set 0 0 5
fix integr all nve/sphere
thermo_modify lost error
run 1000
)X",
     4,
     R"X(error: lost particle 1 at step 550: it left the box through the zhi face (z = 0.06 m) at (0.01, 0, 0.06) m, moving at (0, 0, 5) m/s. Likely cause: no wall stands across z there: a wall missing (e.g. 'fix ID all wall/gran ... primitive type 1 zplane 0.06')? Or particles created overlapping (create_atoms, read_data, 'overlapcheck no') flew apart (thermo_modify lost error; 1 particle(s) lost at this step)
)X"},
    // The run-time guard (issue 20): a contact beyond velocity Verlet's stability limit stops
    // the run at set-up with the figures, whether or not a "Time step:" line was printed.
    {R"X(units si
atom_style granular
atom_modify map array
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single 0 0 0.002
create_atoms 1 single 0 0 -0.0016
set group all diameter 0.004 density 2500
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 5e-4
fix integr all nve/sphere
run 10
)X",
     4,
     R"X(error: the contact of particles 1 and 2 is unstable at step 0: its normal stiffness kn = 2643 N/m on the reduced mass m* = 4.189e-05 kg (overlap 0.0004 m = 20 % of the radius 0.002 m, normal speed 0 m/s) oscillates with period 0.0007909 s, and the time step 0.0005 s is beyond velocity Verlet's stability limit 2·sqrt(m*/kn) = 0.0002518 s, so the contact gains energy every step. Lower the time step (to about 7.91e-05 s, a tenth of that period, for an accurate contact), or use a softer material or slower particles
)X"},
};
}  // namespace

TEST_CASE("simulation commands report bad input at the word, with what was expected") {
  int index = 0;
  for (const Case& c : cases) {
    e2e::TempDir dir;
    dir.copy_from_repo("tests/data/mesh_plate.stl", "plate.stl");
    dir.write("in.bad", c.script);
    const auto r = e2e::run(dir, {"-in", "in.bad", "-log", "none", "-screen", "none"});
    std::string expected = c.message;
    // The cases were written with the script named in.N; the test names it in.bad.
    const std::string written = "in." + std::to_string(index) + ":";
    for (auto at = expected.find(written); at != std::string::npos;
         at = expected.find(written, at + 1))
      expected.replace(at, written.size(), "in.bad:");
    CAPTURE(index);
    CAPTURE(c.script);
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.err == expected);
    ++index;
  }
}

namespace {

// One sphere of 9 mm shot along +z at `speed` [m/s] in a fixed box 0..0.06 m high, after
// `extra` lines (walls, policies); two runs of `steps`.
std::string shot(const std::string& speed, const std::string& extra, const std::string& steps) {
  return R"X(units si
atom_style granular
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1.e-4
create_atoms 1 single 0 0 0.03
create_atoms 1 single 0.01 0 0.03
set group all diameter 0.009 density 2500
fix integr all nve/sphere
)X" + extra +
         "velocity all set 0 0 " + speed + "\nrun " + steps + "\n" +
         "create_atoms 1 single 0 0 0.03\nset group all diameter 0.009 density 2500\n" +
         "velocity all set 0 0 " + speed + "\nrun " + steps + "\n";
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("lost particles: the first loss of each run is described once, with the likely cause") {
  const std::string tail =
      " 1 particle(s) lost at this step; lost particles are removed and counted in the run "
      "summary (thermo_modify lost ignore, LIGGGHTS 3.8's default: this warning comes "
      "once per run); 'thermo_modify lost error' stops at the first loss\n";
  {
    // No wall on top: the default policy removes them; one warning per run, after its block.
    e2e::TempDir dir;
    dir.write("in.s", shot("5", "", "100"));
    const auto r = e2e::run(dir, {"-in", "in.s", "-screen", "none"});
    REQUIRE(r.exit_code == 0);
    const std::string first =
        "WARNING: lost particle 1 at step 60: it left the box through the zhi face (z = 0.06 m) "
        "at (0, 0, 0.06) m, moving at (0, 0, 5) m/s. Likely cause: no wall stands across z "
        "there: a wall missing (e.g. 'fix ID all wall/gran ... primitive type 1 zplane 0.06')? "
        "Or particles created overlapping (create_atoms, read_data, 'overlapcheck no') flew "
        "apart.";
    CHECK(r.log.find(first) != std::string::npos);
    CHECK(count_of(r.log, "WARNING: lost particle") == 2);  // once in each run
    CHECK(r.log.find(first) > r.log.find("Loop time of"));
    CHECK(count_of(r.log, "stops at the first loss\n") == 2);
    CHECK(r.log.find("apart. 2 particle(s) lost at this step;") != std::string::npos);
    CHECK(r.log.find("WARNING: lost particle 3 at step 160:") != std::string::npos);
    CHECK(r.log.find("apart." + tail) != std::string::npos);
  }
  {
    // A wall on top, passed in one step (1 cm per step, radius 4.5 mm): it is named.
    e2e::TempDir dir;
    dir.write("in.s", shot("100",
                           "fix top all wall/gran model hertz tangential history primitive type 1 "
                           "zplane 0.055\n",
                           "10"));
    const auto r = e2e::run(dir, {"-in", "in.s", "-screen", "none"});
    CAPTURE(r.err);
    CHECK(r.log.find("Likely cause: fix top's wall stands across z there, so the particle went "
                     "through it: particles created overlapping (create_atoms, read_data, "
                     "'overlapcheck no') fly apart fast enough, a time step too large for the "
                     "contact stiffness lets them pass, or a moving wall pushed it through.") !=
          std::string::npos);
  }
  {
    // Particles inserted without an overlap check: the insertion is named first.
    e2e::TempDir dir;
    dir.write("in.s", shot("5",
                           "fix t1 all particletemplate/sphere 15485863 atom_type 1 density "
                           "constant 2500 radius constant 0.0025\n"
                           "fix d1 all particledistribution/discrete 15485867 1 t1 1.0\n"
                           "region fill block -0.01 0.01 -0.01 0.01 0.04 0.05 units box\n"
                           "fix ins all insert/pack seed 32452843 distributiontemplate d1 "
                           "insert_every once overlapcheck no all_in yes particles_in_region 3 "
                           "region fill\n",
                           "100"));
    const auto r = e2e::run(dir, {"-in", "in.s", "-screen", "none"});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    CHECK(r.log.find("Likely cause: fix ins inserts with 'overlapcheck no', and particles "
                     "inserted overlapping fly apart; no wall stands across z there") !=
          std::string::npos);
  }
}
