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
    // As LIGGGHTS: centres r..L+r behind the face (r 1 mm, L 10 mm), where they were placed.
    CHECK(s.x[2] >= 0.081 - 1e-12);
    CHECK(s.x[2] <= 0.091 + 1e-12);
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

TEST_CASE("insert/stream carries new particles at v_n through the prism, then releases them") {
  // As LIGGGHTS: with gravity on and vel (0.5, 0, -1), a particle behind the face moves at the
  // normal component (0, 0, -1) without spin; at the face it gets the full vel and falls.
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  std::string script = stream_script;
  script.replace(script.find("vel constant 0 0 -1"), 19, "vel constant 0.5 0 -1");
  script.replace(script.find("nparticles 200"), 14, "nparticles 20");
  script.replace(script.find("fix integr"), 0, "fix grav all gravity 9.81 vector 0 0 -1\n");
  script.replace(script.find("run 1000"), 8, "run 1\nwrite_data first.data\nrun 600");
  dir.write("in.stream", script);
  const auto r = e2e::run(dir, {"-in", "in.stream"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto first = scenes::parse_data(dir.read("first.data"));
  REQUIRE(first.atoms.size() == 20);
  for (const auto& s : first.atoms) {
    CHECK(s.v[0] == 0.0);
    CHECK(s.v[2] == -1.0);
  }
  const auto later = scenes::parse_data(dir.read("out.data"));
  REQUIRE(later.atoms.size() == 20);
  int flying = 0, released = 0;
  for (const auto& s : later.atoms) {
    if (s.x[2] > 0.08 + 1e-9) {
      ++flying;
      CHECK(s.v[0] == 0.0);
      CHECK(s.v[2] == -1.0);
    } else {
      ++released;
      CHECK(s.v[0] == doctest::Approx(0.5).epsilon(1e-3));
      CHECK(s.v[2] < -1.0);  // gravity acts after the release
    }
  }
  CHECK(flying > 0);
  CHECK(released > 0);
}

TEST_CASE("insert/stream goes on inserting after read_restart and reset_timestep") {
  // The tutorial in.insert_stream_reset_timestep in small: the schedule moves with the clock.
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  std::string first = stream_script;
  first.replace(first.find("run 1000"), 8, "run 450\nwrite_restart state.rst");
  dir.write("in.first", first);
  const auto a = e2e::run(dir, {"-in", "in.first"});
  INFO(a.out, a.err);
  REQUIRE(a.exit_code == 0);
  std::string second = stream_script;
  second = "atom_style granular\nread_restart state.rst\n" +
           second.substr(second.find("create_box 1 domain") + 20);
  second.replace(second.find("run 1000"), 8,
                 "reset_timestep 0\nreset_timestep 5000\nrun 300\nwrite_data second.data");
  dir.write("in.second", second);
  const auto b = e2e::run(dir, {"-in", "in.second"});
  INFO(b.out, b.err);
  REQUIRE(b.exit_code == 0);
  // 5 insertions of 20 (steps 1…401) before; the next, due at 501, comes at 5051, 5151, 5251.
  CHECK(b.out.find("ins: inserted 20 particle templates (mass 2.094395e-04) at step 5051") !=
        std::string::npos);
  CHECK(scenes::parse_data(dir.read("second.data")).atoms.size() == 160);
}

TEST_CASE("insert/stream all_in yes keeps the particles r inside the face's rim") {
  e2e::TempDir dir;
  dir.write("face.stl", scenes::insertion_face_stl);
  std::string script = stream_script;
  script.replace(script.find("overlapcheck yes"), 16, "overlapcheck yes all_in yes");
  script.replace(script.find("run 1000"), 8, "run 1");
  dir.write("in.stream", script);
  const auto r = e2e::run(dir, {"-in", "in.stream"});
  INFO(r.out, r.err);
  REQUIRE(r.exit_code == 0);
  const auto f = scenes::parse_data(dir.read("out.data"));
  REQUIRE(f.atoms.size() == 20);
  for (const auto& s : f.atoms)
    for (int d = 0; d < 2; ++d) {  // the face is the square 0..0.05 m; r 1 mm
      CHECK(s.x[d] >= 0.001);
      CHECK(s.x[d] <= 0.049);
    }
}
