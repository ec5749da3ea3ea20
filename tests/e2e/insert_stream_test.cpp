// insert/stream through a planar mesh face: the rate gives the particles per insertion, the
// total stops the stream, particles start behind the face with the stream velocity, and the
// same script twice gives the same digits.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const std::string stream_script = R"(atom_style granular
atom_modify map array
boundary f f f
units si
region domain block 0 0.05 0 0.05 0 0.1 units box
create_box 1 domain
neighbor 0.001 bin
neigh_modify delay 0
)" + scenes::contact_block() + R"(timestep 1e-5
fix face all mesh/surface/planar file face.stl type 1
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 200 particlerate 20000 &
    insert_every 100 overlapcheck yes vel constant 0 0 -1 insertion_face face extrude_length 0.01
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo_modify format float %.17g
thermo 100
run 1000
write_data out.data
)";

}  // namespace

TEST_CASE("insert/stream inserts rate x period x dt particles per insertion up to the total") {
  std::vector<std::string> rows[2];
  for (int k = 0; k < 2; ++k) {
    e2e::TempDir dir;
    dir.write("face.stl", scenes::insertion_face_stl);
    dir.write("in.stream", stream_script);
    const auto r = e2e::run(dir, {"-in", "in.stream"});
    INFO(r.out, r.err);
    REQUIRE(r.exit_code == 0);
    const auto blocks = e2e::thermo_blocks(r.log);
    REQUIRE(blocks.size() == 1);
    const auto& b = blocks[0];
    // Insertions at steps 1, 101, …, 901: 20 each (20000/s × 100 × 1e-5 s).
    for (const auto& row : b.rows) {
      const auto step = static_cast<long long>(row[0]);
      const long long expected =
          step == 0 ? 0 : std::min<long long>(200, 20 * ((step - 1) / 100 + 1));
      CHECK(row[1] == expected);
    }
    CHECK(b.rows.back()[1] == 200);
    const auto f = scenes::parse_data(dir.read("out.data"));
    REQUIRE(f.atoms.size() == 200);
    rows[k] = e2e::thermo_row_lines(r.log);
  }
  CHECK(rows[0] == rows[1]);
}

TEST_CASE("insert/stream places new particles behind the face with the stream velocity") {
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  std::string script = stream_script;
  script.replace(script.find("run 1000"), 8, "run 1");
  dir.write("in.stream", script);
  const auto r = e2e::run(dir, {"-in", "in.stream"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto f = scenes::parse_data(dir.read("out.data"));
  REQUIRE(f.atoms.size() == 20);
  for (const auto& s : f.atoms) {
    CHECK(s.x[2] >= 0.08 - 1e-5);  // moved at most one step of 1 m/s towards the face
    CHECK(s.x[2] <= 0.09);
    CHECK(s.v[2] == doctest::Approx(-1.0).epsilon(1e-6));
  }
}

TEST_CASE("insert/stream needs a velocity through the face") {
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  std::string script = stream_script;
  script.replace(script.find("vel constant 0 0 -1"), 19, "vel constant 1 0 0");
  dir.write("in.stream", script);
  const auto r = e2e::run(dir, {"-in", "in.stream"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("the insertion velocity must have a non-zero component normal to face 'face'") !=
        std::string::npos);
}
