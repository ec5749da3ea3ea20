// Contact output (issue 18): compute contact/atom, pair/gran/local, wall/gran/local, dump local
// and dump local/gran/vtk on scenes small enough to check by hand: a Hertz contact at rest
// against its formula, the coordination numbers of a row of spheres, the errors LIGGGHTS
// gives, and that writing the contacts leaves the run's digits alone.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// Three spheres of radius 2 mm in a row along x, 3.8 mm apart (overlap 0.2 mm), at rest and
// without gravity, 0.5 mm above a floor mesh; then the caller's lines.
std::string row_scene(const std::string& tail) {
  return R"(atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region domain block -0.05 0.05 -0.05 0.05 0.0 0.05 units box
create_box 1 domain
neighbor 0.001 bin
neigh_modify delay 0
)" + scenes::contact_block() +
         R"(timestep 1.e-6
create_atoms 1 single 0.0 0.0 0.0025 units box
create_atoms 1 single 0.0038 0.0 0.0025 units box
create_atoms 1 single 0.0076 0.0 0.0025 units box
set atom * diameter 0.004 density 2500
fix integr all nve/sphere
fix floor all mesh/surface file floor.stl type 1
fix fw all wall/gran model hertz tangential history mesh n_meshes 1 meshes floor
)" + tail;
}

const char* floor_stl = R"(solid floor
facet normal 0 0 1
 outer loop
  vertex -0.05 -0.05 0
  vertex 0.05 -0.05 0
  vertex 0.05 0.05 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex -0.05 -0.05 0
  vertex 0.05 0.05 0
  vertex -0.05 0.05 0
 endloop
endfacet
endsolid floor
)";

std::vector<std::vector<double>> entries(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<double>> rows;
  bool body = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ENTRIES", 0) == 0) {
      body = true;
      continue;
    }
    if (!body) continue;
    std::istringstream words(line);
    std::vector<double> row;
    double v;
    while (words >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("pair/gran/local at rest gives the Hertz force of the overlap, contact/atom 1 2 1") {
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  dir.write("in.row", row_scene(R"(compute ca all contact/atom
compute nc all reduce sum c_ca
compute pl all pair/gran/local id force_normal force_tangential contactArea delta
dump dl all local 1 pairs.txt index c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] c_pl[7] c_pl[8] c_pl[9] c_pl[10] c_pl[11]
dump dc all custom 1 atoms.txt id c_ca
dump_modify dc sort id
thermo_style custom step atoms c_nc
run 0
)"));
  const auto r = e2e::run(dir, {"-in", "in.row"});
  REQUIRE(r.exit_code == 0);
  const std::string text = dir.read("pairs.txt");
  CHECK(text.find("ITEM: NUMBER OF ENTRIES\n2\n") != std::string::npos);
  CHECK(text.find("ITEM: ENTRIES index c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] c_pl[7] "
                  "c_pl[8] c_pl[9] c_pl[10] c_pl[11] \n") != std::string::npos);
  const auto rows = entries(text);
  REQUIRE(rows.size() == 2);
  // Hertz at rest: F = 4/3 Y* sqrt(R* δ) δ with Y* = Y/(2(1-ν²)), R* = R/2.
  const double y_eff = 5e6 / (2.0 * (1.0 - 0.45 * 0.45)), r_eff = 0.001, delta = 0.0002;
  const double hertz = 4.0 / 3.0 * y_eff * std::sqrt(r_eff * delta) * delta;
  const double dist = 0.0038, rad = 0.002;
  const double area =
      -std::numbers::pi / 4.0 * ((dist - 2 * rad) * dist * dist * (dist + 2 * rad)) / (dist * dist);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    REQUIRE(row.size() == 12);
    CHECK(row[0] == doctest::Approx(static_cast<double>(k + 1)));
    CHECK(row[3] == 0.0);  // not across a periodic boundary
    CHECK(std::abs(row[1] - row[2]) == doctest::Approx(1.0));
    // The force on i points away from j, along x.
    const double sign = row[1] < row[2] ? -1.0 : 1.0;
    CHECK(row[4] == doctest::Approx(sign * hertz).epsilon(1e-5));
    CHECK(std::abs(row[5]) + std::abs(row[6]) < 1e-12);
    CHECK(std::abs(row[7]) + std::abs(row[8]) + std::abs(row[9]) < 1e-12);
    CHECK(row[10] == doctest::Approx(area).epsilon(1e-5));
    CHECK(row[11] == doctest::Approx(delta).epsilon(1e-5));
  }
  const auto atoms = dir.read("atoms.txt");
  CHECK(atoms.find("ITEM: ATOMS id c_ca \n1 1 \n2 2 \n3 1 \n") != std::string::npos);
  const auto blocks = e2e::thermo_blocks(r.log);
  REQUIRE(!blocks.empty());
  CHECK(blocks[0].rows.at(0).at(blocks[0].column("c_nc")) == doctest::Approx(4.0));
}

TEST_CASE("writing the contacts every step leaves the run's digits as they are") {
  // The re-evaluation must not touch forces or history: thermo rows with and without the
  // local dumps agree to the last digit.
  e2e::TempDir dir;
  dir.write("floor.stl", floor_stl);
  const std::string moving = R"(velocity all set 0.01 0.0 -0.3 units box
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
thermo_style custom step ke
thermo_modify format float %.15g
thermo 100
)";
  dir.write("in.plain", row_scene(moving + "run 3000\n"));
  dir.write("in.dumped", row_scene(moving + R"(compute pl all pair/gran/local
compute wl all wall/gran/local
dump dl all local 10 pairs.txt c_pl[13] c_pl[14] c_pl[15] c_pl[22] c_pl[23] c_pl[24]
dump dw all local 7 walls.txt c_wl[16] c_wl[17] c_wl[18] c_wl[22]
dump dv all local/gran/vtk 50 post/w_*.vtk wl
run 3000
)"));
  const auto a = e2e::run(dir, {"-in", "in.plain", "-log", "log.plain"});
  const auto b = e2e::run(dir, {"-in", "in.dumped", "-log", "log.dumped"});
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto rows_a = e2e::thermo_row_lines(dir.read("log.plain"));
  const auto rows_b = e2e::thermo_row_lines(dir.read("log.dumped"));
  REQUIRE(rows_a.size() == 31);
  CHECK(rows_a == rows_b);
  // The spheres reach the floor: the wall rows are there, once per sphere.
  CHECK(dir.read("walls.txt").find("ITEM: NUMBER OF ENTRIES\n3\n") != std::string::npos);
  CHECK(dir.exists("post/w_3000.vtk"));
}

TEST_CASE("local computes and dumps reject what LIGGGHTS rejects, at the word") {
  struct Bad {
    const char* tail;
    const char* message;
  };
  const Bad cases[] = {
      {"compute a all pair/gran/local\ncompute b all pair/gran/local\n",
       "error: pair gran allows only one compute pair/gran/local ('a' is one)"},
      {"compute a all wall/gran/local\ncompute b all wall/gran/local\n",
       "error: fix fw wall/gran allows only one compute wall/gran/local ('a' is one)"},
      {"compute a all pair/gran/local pos heatFlux\n",
       "error: compute pair/gran/local heatFlux needs fix heat/gran/conduction"},
      {"compute a all pair/gran/local pos forces\n",
       "error: expected a compute pair/gran/local keyword after 'pos', got 'forces', did you "
       "mean 'force'?"},
      {"compute a all pair/gran/local pos\ndump d all local 1 x.txt c_a[7]\n",
       "error: dump local compute vector is accessed out-of-range: 'a' has 6 column(s)"},
      {"compute a all pair/gran/local id\ndump d all local/gran/vtk 1 x.vtk a\n",
       "error: dump local/gran/vtk requires a compute that writes the positions"},
      {"compute a all contact/atom\ndump d all local 1 x.txt c_a\n",
       "error: dump local compute 'a' does not compute local values"},
      // LIGGGHTS 3.8 refuses both once the step is past 0 ("define this compute before first
      // run"): a servodem script that defines one later would not run there.
      {"run 5\ncompute a all pair/gran/local\n",
       "error: compute pair/gran/local must be defined before the first run (at step 0; this "
       "is step 5)"},
      {"run 5\ncompute a all wall/gran/local\n",
       "error: compute wall/gran/local must be defined before the first run"},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.tail);
    e2e::TempDir dir;
    dir.write("floor.stl", floor_stl);
    dir.write("in.bad", row_scene(c.tail));
    const auto r = e2e::run(dir, {"-in", "in.bad"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
}

TEST_CASE("pair/gran/local evaluates epsd rolling with the masses, and a frozen partner's m*") {
  // Sphere 1 spins against sphere 2, which is frozen: its only contact's torque is the
  // particle's torque. epsd's rolling damping reads both masses (the report had none and
  // printed NaN torques; LIGGGHTS 3.8 prints -3.30683e-05 2.06677e-05 for y and z here). The
  // report evaluates at output time, with the step's final velocities, so it is within a
  // fraction of a percent of the force pass's torque, not equal to it.
  e2e::TempDir dir;
  dir.write("in.x", R"(atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region domain block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 domain
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.3
fix m6 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.4
pair_style gran model hertz tangential history rolling_friction epsd
pair_coeff * *
timestep 1.e-6
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single 0.0038 0.0 0.0 units box
set atom * diameter 0.004 density 2500
set atom 1 omegay 40 omegaz -25
group two id 2
fix fr two freeze
fix integr all nve/sphere
compute pl all pair/gran/local id torque
dump dl all local 7 contacts.dump c_pl[1] c_pl[2] c_pl[4] c_pl[5] c_pl[6]
compute tq all property/atom tqx tqy tqz
dump da all custom 7 atoms.dump id c_tq[1] c_tq[2] c_tq[3]
dump_modify da sort id
run 7
)");
  const auto r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  // (c_pl[3] is the periodic flag.) The last snapshot of each (both at the dumps' default %g):
  // contact "1 2 tx ty tz", atom "1 tx ty tz".
  auto last_line_starting = [](const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::string line, found;
    while (std::getline(in, line))
      if (line.rfind(prefix, 0) == 0) found = line;
    return found;
  };
  const std::string contact = last_line_starting(dir.read("contacts.dump"), "1 2 ");
  const std::string atom = last_line_starting(dir.read("atoms.dump"), "1 ");
  REQUIRE(!contact.empty());
  REQUIRE(!atom.empty());
  std::istringstream c(contact), a(atom);
  double id1, id2, cx, cy, cz, aid, ax, ay, az;
  c >> id1 >> id2 >> cx >> cy >> cz;
  a >> aid >> ax >> ay >> az;
  CHECK(std::isfinite(cx));
  CHECK(cy == doctest::Approx(-3.30683e-05).epsilon(1e-5));
  CHECK(cz == doctest::Approx(2.06677e-05).epsilon(1e-5));
  CHECK(cy == doctest::Approx(ay).epsilon(0.01));
  CHECK(cz == doctest::Approx(az).epsilon(0.01));
}
