// What the LIGGGHTS 3.8 tutorials need from servodem, checked on small scripts of our own:
// the dump custom header and rows exactly as a LIGGGHTS 3.x dump of the same fields prints
// them, insert/stream without insert_every, insert/pack's ntry_mc, and atom-style variables
// that read per-particle computes (fix adapt growing particles, as the packing tutorial does).

#include <doctest/doctest.h>

#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

// A cylinder of falling spheres in a shrink-wrapped box, materials as in LIGGGHTS' examples.
const std::string falling_bed = R"(atom_style granular
atom_modify map array
boundary m m m
newton off
communicate single vel yes
units si
region box block -0.05 0.05 -0.05 0.05 0. 0.15 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
)" + scenes::contact_block({.restitution = "0.95", .friction = "0.05"}) +
                                R"(timestep 0.00001
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix side all wall/gran model hertz tangential history primitive type 1 zcylinder 0.05 0. 0.
region fill cylinder z 0. 0. 0.045 0.00 0.15 units box
fix t1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0025
fix d1 all particledistribution/discrete 15485867 1 t1 1.0
fix ins all insert/pack seed 32452843 distributiontemplate d1 vel constant 0. 0. -0.5 &
    insert_every once overlapcheck yes all_in yes particles_in_region 1800 region fill
fix integr all nve/sphere
)";

// A square insertion face 0.2 m wide at z = 0.5 (normal +z).
const char* face_stl = R"(solid face
facet normal 0 0 1
outer loop
vertex -0.1 -0.1 0.5
vertex 0.1 -0.1 0.5
vertex 0.1 0.1 0.5
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.1 -0.1 0.5
vertex 0.1 0.1 0.5
vertex -0.1 0.1 0.5
endloop
endfacet
endsolid face
)";

std::string stream_script(const std::string& velocity) {
  return std::string(R"(atom_style granular
boundary f f f
units si
region box block -0.5 0.5 -0.5 0.5 -0.5 1.0 units box
create_box 1 box
)" + scenes::contact_block({.restitution = "0.5"}) +
                     R"(timestep 0.0001
fix t1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.005
fix d1 all particledistribution/discrete 15485867 1 t1 1.0
fix face all mesh/surface file face.stl type 1
fix ins all insert/stream seed 32452843 distributiontemplate d1 nparticles 1000 particlerate 1000 &
    vel constant 0. 0. )") +
         velocity + R"( overlapcheck yes insertion_face face extrude_length 0.06
fix integr all nve/sphere
thermo_style custom step atoms
thermo 100
run 650
)";
}

}  // namespace

TEST_CASE("dump custom: header and rows as LIGGGHTS 3.x prints the same fields") {
  e2e::TempDir dir;
  dir.write("in.bed", std::string(falling_bed) +
                          "dump d all custom 800 post/dump*.bed id type x y z ix iy iz vx vy vz "
                          "fx fy fz omegax omegay omegaz radius\nrun 800\n");
  const auto r = e2e::run(dir, {"-in", "in.bed", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string dump = dir.read("post/dump800.bed");
  // Byte for byte the header of LIGGGHTS 3.x's contactModels tutorial dump at step 800
  // (same box, boundary m m m, 1800 particles, same fields).
  const std::string liggghts_header =
      "ITEM: TIMESTEP\n800\nITEM: NUMBER OF ATOMS\n1800\nITEM: BOX BOUNDS mm mm mm\n"
      "-0.05 0.05\n-0.05 0.05\n0 0.15\n"
      "ITEM: ATOMS id type x y z ix iy iz vx vy vz fx fy fz omegax omegay omegaz radius \n";
  CHECK(dump.substr(0, liggghts_header.size()) == liggghts_header);
  // A sphere still falling freely prints, from ix on, what LIGGGHTS prints for one:
  // "0 0 0 0 0 -0.578431 0 0 -0.00160516 0 0 0 0.0025 " (inserted at step 1 at -0.5 m/s).
  const auto lines = lines_of(dump);
  REQUIRE(lines.size() == 9 + 1800);
  int free_fall = 0;
  for (std::size_t k = 9; k < lines.size(); ++k) {
    const auto v = numbers(lines[k]);
    REQUIRE(v.size() == 18);
    if (v[10] != -0.578431) continue;
    ++free_fall;
    const std::string& l = lines[k];
    std::size_t pos = 0;
    for (int field = 0; field < 5; ++field) pos = l.find(' ', pos) + 1;
    CHECK(l.substr(pos) == "0 0 0 0 0 -0.578431 0 0 -0.00160516 0 0 0 0.0025 ");
  }
  CHECK(free_fall > 1000);
}

TEST_CASE("insert/stream without insert_every inserts each time the stream crosses the prism") {
  e2e::TempDir dir;
  dir.write("face.stl", face_stl);
  // 0.06 m at 2 m/s and dt 1e-4 s: every 300 steps, 1000/s · 300 · 1e-4 s = 30 particles.
  dir.write("in.stream", stream_script("-2."));
  const auto r = e2e::run(dir, {"-in", "in.stream", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto blocks = e2e::thermo_blocks(r.out);
  REQUIRE(blocks.size() == 1);
  const auto& b = blocks[0];
  const int step = b.column("Step"), atoms = b.column("Atoms");
  REQUIRE(b.rows.size() == 8);  // 0, 100, …, 600, 650
  for (const auto& row : b.rows) {
    const double expected = row[static_cast<std::size_t>(step)] < 1     ? 0
                            : row[static_cast<std::size_t>(step)] < 301 ? 30
                            : row[static_cast<std::size_t>(step)] < 601 ? 60
                                                                        : 90;
    CHECK(row[static_cast<std::size_t>(atoms)] == expected);
  }
  // Too fast for the prism: not even one step fits.
  dir.write("in.fast", stream_script("-1000."));
  const auto fast = e2e::run(dir, {"-in", "in.fast", "-log", "none"});
  CHECK(fast.exit_code == 3);
  CHECK(fast.err.find("fix ins insert/stream: no insert_every given, and the insertion velocity is "
                      "too high or extrude_length too short") != std::string::npos);
}

TEST_CASE("insert/pack takes ntry_mc (LIGGGHTS' Monte Carlo count) and checks it") {
  e2e::TempDir dir;
  const std::string base = falling_bed;
  auto script = [&](const std::string& n) {
    std::string s = base;
    s.replace(s.find("particles_in_region 1800"), 24, "particles_in_region 200 ntry_mc " + n);
    return s + "thermo_style custom step atoms\nrun 1\n";
  };
  dir.write("in.ok", script("10000"));
  const auto ok = e2e::run(dir, {"-in", "in.ok", "-log", "none"});
  REQUIRE_MESSAGE(ok.exit_code == 0, ok.err);
  const auto blocks = e2e::thermo_blocks(ok.out);
  REQUIRE(blocks.size() == 1);
  CHECK(blocks[0].rows.back()[1] == 200);
  dir.write("in.bad", script("0"));
  const auto bad = e2e::run(dir, {"-in", "in.bad", "-log", "none"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("in.bad:25:83: error: ntry_mc must be from 1000 to 2147483647 (as LIGGGHTS "
                     "3.8), got 0\n") != std::string::npos);
  CHECK(bad.err.find("\n    insert_every once overlapcheck yes all_in yes particles_in_region 200 "
                     "ntry_mc 0 region fill\n") != std::string::npos);
}

TEST_CASE("atom variables read per-particle computes, also beside a nested atom variable") {
  e2e::TempDir dir;
  // The packing tutorial's growth step: d_new = rate · 2 · c_rad with compute property/atom.
  const std::string tail = R"(run 1
unfix ins
compute rad all property/atom radius
variable two atom 2*c_rad
variable dgrown atom (c_rad/c_rad)*1.01*v_two
fix grow all adapt 10 atom diameter v_dgrown
dump d all custom 10 post/r*.txt id radius
dump_modify d first yes
thermo_style custom step atoms
run 10
)";
  std::string s = falling_bed;
  s.replace(s.find("particles_in_region 1800"), 24, "particles_in_region 50");
  dir.write("in.grow", s + tail);
  const auto r = e2e::run(dir, {"-in", "in.grow", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  for (const auto& [file, radius] :
       // Grown at the run's set-up (as LIGGGHTS' setup_pre_force), then at step 10.
       {std::pair{"post/r1.txt", 0.0025 * 1.01}, std::pair{"post/r10.txt", 0.0025 * 1.01 * 1.01}}) {
    const auto lines = lines_of(dir.read(file));
    REQUIRE(lines.size() == 9 + 50);
    for (std::size_t k = 9; k < lines.size(); ++k)
      CHECK(numbers(lines[k])[1] == doctest::Approx(radius).epsilon(1e-6));
  }
}
