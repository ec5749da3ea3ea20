// create_atoms, delete_atoms and velocity: what LIGGGHTS 3.8 rejects is rejected at the
// word, and deleting particles (with compress renumbering the rest) leaves the contact
// history of the survivors intact.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const char* box = R"(units si
atom_style granular
boundary f f f
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single 0 0 0
)";

std::string error_of(const std::string& line) {
  e2e::TempDir dir;
  dir.write("in.x", std::string(box) + line + "\n");
  const auto r = e2e::run(dir, {"-in", "in.x", "-log", "none", "-screen", "none"});
  CHECK(r.exit_code == 2);
  return r.err;
}

// Two spheres pressed together and sheared (tangential history builds up), a third far away;
// `extra` runs between the two halves of the run.
std::string sheared_pair(const std::string& extra) {
  return std::string(R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single -0.008 -0.008 -0.008
create_atoms 1 single 0 0 0
create_atoms 1 single 0.00195 0 0
set group all diameter 0.002 density 2500
group far id 1
group pair id 2 3
velocity pair ramp vy 0.2 -0.2 x 0 0.00195
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
neighbor 0.0002 bin
neigh_modify delay 0
timestep 1e-7
fix integr all nve/sphere
compute er pair erotate/sphere
variable vy equal vcm(pair,y)
variable x equal xcm(pair,x)
thermo_style custom step c_er v_vy v_x
thermo_modify format float %.15g
thermo 100
run 400
)") + extra +
         "run 400\n";
}

}  // namespace

TEST_CASE("create_atoms random takes N as LIGGGHTS 3.8's seed, and has no lattice styles") {
  CHECK(error_of("create_atoms 1 random 20 10007 NULL")
            .find("in.x:7:23: error: Random number generation: It is required that the random "
                  "seed value is > 10000 and a prime number") == 0);
  CHECK(error_of("create_atoms 1 random 20 10007 NULL").find("uses N as the seed") !=
        std::string::npos);
  CHECK(error_of("create_atoms 1 box").find("in.x:7:16: error: create_atoms box fills a lattice") ==
        0);
  CHECK(error_of("create_atoms 1 random 10007 1 nowhere")
            .find("create_atoms: region 'nowhere' does not exist") != std::string::npos);
}

TEST_CASE("velocity and delete_atoms reject what LIGGGHTS 3.8 does not have") {
  CHECK(error_of("velocity all create 1.0 12345")
            .find("in.x:7:14: error: velocity create is not in LIGGGHTS 3.8") == 0);
  CHECK(error_of("velocity all set 1 0 0 units lattice").find("units lattice needs a lattice") !=
        std::string::npos);
  CHECK(error_of("velocity all set 1 0 0 rigid nofix")
            .find("fix ID 'nofix' for velocity does not exist") != std::string::npos);
  CHECK(error_of("delete_atoms porosity box 0.5 12345").find("Marsaglia") != std::string::npos);
  CHECK(error_of("delete_atoms overlap 0.001 all all").find("needs a pair style") !=
        std::string::npos);
  CHECK(error_of("delete_atoms region box mol yes").find("molecule ids") != std::string::npos);
}

TEST_CASE("delete_atoms with compress keeps the contact history of the particles that stay") {
  // Deleting the far particle moves the last one into its slot and renumbers both survivors
  // (3 -> 1, 2 -> 2): the sheared pair must go on exactly as if nothing had happened.
  e2e::TempDir dir;
  dir.write("in.keep", sheared_pair(""));
  dir.write("in.delete", sheared_pair("delete_atoms group far\n"));
  const auto keep = e2e::run(dir, {"-in", "in.keep"});
  const auto del = e2e::run(dir, {"-in", "in.delete"});
  REQUIRE(keep.exit_code == 0);
  REQUIRE(del.exit_code == 0);
  CHECK(del.log.find("Deleted 1 atoms, new total = 2") != std::string::npos);
  const auto a = e2e::thermo_blocks(keep.log);
  const auto b = e2e::thermo_blocks(del.log);
  REQUIRE(a.size() == 2);
  REQUIRE(b.size() == 2);
  REQUIRE(a[1].rows.size() == b[1].rows.size());
  // The pair spins up under the tangential spring: a lost history would show at once.
  CHECK(a[1].rows.back()[1] > 0);
  for (std::size_t k = 0; k < a[1].rows.size(); ++k)
    for (std::size_t col = 1; col < 4; ++col)
      CHECK(b[1].rows[k][col] == doctest::Approx(a[1].rows[k][col]).epsilon(1e-12));
}

TEST_CASE("delete_atoms with compress: insert/stream flights follow the new ids") {
  // A resting particle (id 1) is deleted while streamed particles are between the
  // insertion prism and the face: renumbered, they must still fly and be released as if
  // nothing had happened (the resting one has no energy).
  const auto script = [](const std::string& extra) {
    return R"(atom_style granular
atom_modify map array
boundary f f f
units si
region domain block 0 0.05 0 0.05 0 0.1 units box
create_box 1 domain
neighbor 0.001 bin
neigh_modify delay 0
create_atoms 1 single 0.002 0.002 0.002
set atom 1 diameter 0.002 density 2500
group far id 1
)" + scenes::contact_block() +
           R"(timestep 1e-5
fix face all mesh/surface/planar file face.stl type 1
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 200 particlerate 20000 &
    insert_every 100 overlapcheck yes vel constant 0 0 -1 insertion_face face extrude_length 0.01
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo_modify format float %.17g
thermo 50
run 450
)" + extra +
           "run 900\n";
  };
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  dir.write("in.keep", script("group far delete\n"));
  dir.write("in.delete", script("delete_atoms group far\ngroup far delete\n"));
  const auto keep = e2e::run(dir, {"-in", "in.keep"});
  const auto del = e2e::run(dir, {"-in", "in.delete"});
  INFO(keep.err, del.err);
  REQUIRE(keep.exit_code == 0);
  REQUIRE(del.exit_code == 0);
  const auto a = e2e::thermo_blocks(keep.log);
  const auto b = e2e::thermo_blocks(del.log);
  REQUIRE(a.size() == 2);
  REQUIRE(b.size() == 2);
  REQUIRE(a[1].rows.size() == b[1].rows.size());
  for (std::size_t k = 0; k < a[1].rows.size(); ++k) {
    CHECK(b[1].rows[k][1] == a[1].rows[k][1] - 1);                              // atoms
    CHECK(b[1].rows[k][2] == doctest::Approx(a[1].rows[k][2]).epsilon(1e-12));  // ke
  }
}

TEST_CASE("group id|type: a star range is an error that says how LIGGGHTS reads it") {
  const std::string err = error_of("group g id 1*3");
  CHECK(err.find("in.x:7:12: error: expected an integer, a range A:B or A:B:C, or one of < <= > "
                 ">= == != <>, got '1*3' (LIGGGHTS 3.8 reads 'A*B' in a group as A alone; a "
                 "range is A:B)\ngroup g id 1*3\n           ^~~\n") != std::string::npos);
  CHECK(
      error_of("group g id 1:9:0").find("in.x:7:12: error: the stride of A:B:C must be positive") !=
      std::string::npos);
  CHECK(error_of("group g type <> 1").find("expected the upper end of the range") !=
        std::string::npos);
}

TEST_CASE("group id != N selects the particles equal to N, as LIGGGHTS 3.8, with a warning") {
  e2e::TempDir dir;
  dir.write("in.x", std::string(box) +
                        "create_atoms 1 single 0.005 0 0\ncreate_atoms 1 single 0 0.005 0\n"
                        "group g id != 2\ngroup h id <> 2 3\ngroup k id 1:3:2\n");
  const auto r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("1 atoms in group g\n") != std::string::npos);
  CHECK(r.out.find("2 atoms in group h\n") != std::string::npos);
  CHECK(r.out.find("2 atoms in group k\n") != std::string::npos);
  CHECK((r.out + r.err).find("LIGGGHTS 3.8 selects the atoms equal to the value with '!='") !=
        std::string::npos);
}
