// compute stress/atom on a confined bed: its column zz summed over the bed balances the servo
// plate's force times the bed's height (a virial identity), and its keywords and errors.
#include <doctest/doctest.h>
#include <cmath>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// 300 spheres (r 1.0 and 1.3 mm, half and half by mass) in a box periodic in x and y, settled
// on the floor zplane 0, then pressed by a servo plate (target 2 N) until it is still.
const std::string confined_bed = R"(atom_style granular
atom_modify map array
boundary p p f
newton off
communicate single vel yes
units si
region domain block -0.01 0.01 -0.01 0.01 0.0 0.04 units box
create_box 1 domain
neighbor 0.0005 bin
neigh_modify delay 0
)" + scenes::contact_block() + R"(timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.0013
fix pdd all particledistribution/discrete 32452843 2 pts1 0.5 pts2 0.5
region insreg block -0.01 0.01 -0.01 0.01 0.001 0.025 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd maxattempt 200 &
  insert_every once overlapcheck yes all_in yes vel constant 0. 0. 0. &
  region insreg particles_in_region 300
fix integr all nve/sphere
thermo 2000
run 1
unfix ins
run 6000
fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0. 0. 0.0092 &
  ctrlPV force axis 0. 0. 1. target_val -2.0 vel_max 0.05 kp 0.3
fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
compute s all stress/atom
compute szz all reduce sum c_s[3]
compute cm all com
variable m equal mass(all)
thermo_style custom step ke f_servo[3] f_servo[9] c_szz c_cm[3] v_m
thermo_modify format float %.12g
thermo 1000
run 16000
)";

// A square plate at z = 9.2 mm, wider than the periodic box so every particle sees it.
const char* const plate = R"(solid plate
 facet normal 0 0 1
  outer loop
   vertex -0.012 -0.012 0.0092
   vertex 0.012 -0.012 0.0092
   vertex 0.012 0.012 0.0092
  endloop
 endfacet
 facet normal 0 0 1
  outer loop
   vertex -0.012 -0.012 0.0092
   vertex 0.012 0.012 0.0092
   vertex -0.012 0.012 0.0092
  endloop
 endfacet
endsolid plate
)";

}  // namespace

TEST_CASE("stress/atom: the bed's summed zz stress balances the servo force times its height") {
  e2e::TempDir dir;
  dir.write("in.confined", confined_bed);
  dir.write("plate.stl", plate);
  const auto r = e2e::run(dir, {"-in", "in.confined"});
  REQUIRE(r.exit_code == 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 3);
  const auto& b = blocks[2];
  const auto& last = b.rows.back();
  const double ke = last[static_cast<std::size_t>(b.column("KinEng"))];           // [J]
  const double force = last[static_cast<std::size_t>(b.column("f_servo[3]"))];    // [N]
  const double plate_z = last[static_cast<std::size_t>(b.column("f_servo[9]"))];  // [m]
  const double sum_szz = last[static_cast<std::size_t>(b.column("c_szz"))];       // [N·m]
  const double z_cm = last[static_cast<std::size_t>(b.column("c_cm[3]"))];        // [m]
  const double weight = 9.81 * last[static_cast<std::size_t>(b.column("v_m"))];   // [N]
  REQUIRE(force > 1.9);  // the servo reached its target
  // Virial identity for a bed at rest, periodic in x and y (no side walls): summing
  // -Σ ½ d⊗F over the particles counts each contact once, and Σ_pairs d_z F_z = Σ_i z_i F_i,z
  // over the pair forces, which balance the external ones: the plate (-F at the top
  // particles' centres, z ≈ z_plate - r), the floor (F + W at z ≈ r) and gravity (-m g at
  // z_i). So Σ σ_zz V = -F h - W (z_cm - r) with h = z_plate - 2 r the height between the
  // wall-touching centres, when every wall contact is at the mean radius r = 1.15 mm.
  // What the identity neglects, as fractions of F h (h ≈ 5.5 mm, F = 2 N):
  //   radius: top and bottom contacts have r 1.0 or 1.3 mm, so h is uncertain by up to
  //     2 × 0.15 mm: 5.5 %;
  //   overlaps: Hertz at 2 N over the ~30 wall contacts (E 5 MPa) compresses each by
  //     ~0.06 mm: ~1 %;
  //   kinetic part m v_z² and the inertia Σ m z a: the bed is still (KE < 1e-9 J against
  //     F h = 0.011 J): negligible.
  // Hence 7 %. The weight term is kept (1 % here). A missing half, sign or pair term fails.
  REQUIRE(ke < 1e-9);
  const double r_mean = 0.00115;
  const double h = plate_z - 2 * r_mean;
  const double expected = -force * h - weight * (z_cm - r_mean);
  CHECK(sum_szz < 0);  // compressed
  CHECK(std::abs(sum_szz / expected - 1.0) < 0.07);
}

TEST_CASE("stress/atom: keywords select the terms, unknown ones are an error") {
  e2e::TempDir dir;
  dir.write("in.terms", R"(units si
atom_style granular
boundary f f f
region box block -1 1 -1 1 -1 1 units box
create_box 1 box
create_atoms 1 single 0 0 0
set atom 1 diameter 0.01 density 2000 vx 2.0 vy 1.0
fix integ all nve/sphere
compute all all stress/atom
compute ke all stress/atom ke
compute pair all stress/atom pair fix
compute sa all reduce sum c_all[1] c_all[4]
compute sk all reduce sum c_ke[2]
compute sp all reduce sum c_pair[1]
thermo_style custom step c_sa[1] c_sa[2] c_sk c_sp
thermo_modify format float %.12g
run 0
compute bad all stress/atom kinetic
)");
  const auto r = e2e::run(dir, {"-in", "in.terms"});
  CHECK(r.exit_code != 0);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(blocks.size() == 1);
  const auto& row = blocks[0].rows.at(0);
  const double m = 2000 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);  // [kg]
  CHECK(row[1] == doctest::Approx(-m * 4.0).epsilon(1e-12));      // -m vx vx, no contacts
  CHECK(row[2] == doctest::Approx(-m * 2.0).epsilon(1e-12));      // -m vx vy
  CHECK(row[3] == doctest::Approx(-m * 1.0).epsilon(1e-12));      // ke only: -m vy vy
  CHECK(row[4] == 0.0);                                           // pair only: no contacts
  CHECK(r.err.find("in.terms:18:29: error: expected a stress/atom term") != std::string::npos);
}
