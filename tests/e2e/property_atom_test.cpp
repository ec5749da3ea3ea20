// fix property/atom: per-particle values stay with their particle through sorting, the
// removal of lost particles, insertion and restart files; set property/atom and its errors.
// The same values as LIGGGHTS: the property_atom_values case (tests/liggghts/cases_property.py).
#include <doctest/doctest.h>

#include <map>
#include <sstream>
#include <string>

#include "e2e_support.h"

namespace {

// Eight spheres thrown in different directions in a box with fixed walls: two leave through
// the top (lost), the others cross each other's sorting bins. Each carries tracer = 10 id.
const char* const scene = R"X(units si
atom_style granular
atom_modify map array sort 5 0.001
boundary f f f
region box block 0 0.02 0 0.02 0 0.02 units box
create_box 1 box
neighbor 0.0005 bin
variable k loop 8
label make
create_atoms 1 single $(0.002+0.002*v_k) $(0.018-0.002*v_k) 0.01
next k
jump SELF make
set group all diameter 0.001 density 2500
velocity all set 0.1 -0.1 0
set atom 3 vz 5
set atom 6 vz 5
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8
fix m4 all property/global coefficientFriction peratomtypepair 1 0.4
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-5
fix integr all nve/sphere
fix tracer all property/atom tracer scalar yes no no -1
fix pos all property/atom start vector yes no no 0 0
variable j loop 8
label tag
set atom ${j} property/atom tracer $(10*v_j) property/atom start $(0.002+0.002*v_j) $(0.018-0.002*v_j)
next j
jump SELF tag
thermo_modify lost ignore
)X";

// id → the rest of its dump line, from the last snapshot of a dump file.
std::map<long long, std::string> last_snapshot(const std::string& text) {
  std::map<long long, std::string> out;
  std::istringstream in(text);
  bool atoms = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) out.clear();
    if (line.rfind("ITEM:", 0) == 0) {
      atoms = line.rfind("ITEM: ATOMS", 0) == 0;
      continue;
    }
    if (!atoms) continue;
    std::istringstream w(line);
    long long id = 0;
    w >> id;
    std::string rest;
    std::getline(w, rest);
    out[id] = rest;
  }
  return out;
}

}  // namespace

TEST_CASE("property/atom values travel with their particles through sorting and removal") {
  e2e::TempDir dir;
  dir.write("in.p", std::string(scene) +
                        "create_atoms 1 single 0.01 0.01 0.002\n"
                        "set atom 9 diameter 0.001 density 2500\n"
                        "dump d all custom 500 out.dump id f_tracer f_pos[1] f_pos[2] x\n"
                        "run 1000\n");
  const auto r = e2e::run(dir, {"-in", "in.p"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto last = last_snapshot(dir.read("out.dump"));
  // 3 and 6 left through the top; 9, created after the fix, has its initial values.
  CHECK(last.size() == 7);
  CHECK(last.count(3) == 0);
  CHECK(last.count(6) == 0);
  REQUIRE(last.count(9) == 1);
  CHECK(last.at(9).rfind(" -1 0 0 ", 0) == 0);
  for (long long id : {1, 2, 4, 5, 7, 8}) {
    CAPTURE(id);
    REQUIRE(last.count(id) == 1);
    std::istringstream w(last.at(id));
    double tracer = 0, x0 = 0, y0 = 0, x = 0;
    w >> tracer >> x0 >> y0 >> x;
    CHECK(tracer == 10.0 * static_cast<double>(id));
    CHECK(x0 == doctest::Approx(0.002 + 0.002 * static_cast<double>(id)));
    CHECK(y0 == doctest::Approx(0.018 - 0.002 * static_cast<double>(id)));
    CHECK(x != doctest::Approx(x0));  // it moved: the values followed it, not its slot
  }
}

TEST_CASE("property/atom values continue from a restart file when the fix is defined again") {
  e2e::TempDir dir;
  dir.write("in.first", std::string(scene) + "run 300\nwrite_restart state.*\n");
  dir.write("in.second",
            "atom_style granular\nread_restart state.300\n"
            "fix tracer all property/atom tracer scalar yes no no -1\n"
            "fix pos all property/atom start vector no no no 0 0\n"
            "fix integr all nve/sphere\n"
            "pair_style gran model hertz tangential history\npair_coeff * *\n"
            "fix m1 all property/global youngsModulus peratomtype 5e6\n"
            "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
            "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.8\n"
            "fix m4 all property/global coefficientFriction peratomtypepair 1 0.4\n"
            "timestep 1e-5\n"
            "dump d all custom 100 out.dump id f_tracer f_pos[1]\nrun 100\n");
  const auto first = e2e::run(dir, {"-in", "in.first", "-log", "log.first"});
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  const auto second = e2e::run(dir, {"-in", "in.second", "-log", "log.second"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  const auto last = last_snapshot(dir.read("out.dump"));
  REQUIRE(last.size() == 6);  // 3 and 6 left the box before the restart
  for (const auto& row : last) {
    CAPTURE(row.first);
    std::istringstream w(row.second);
    double tracer = 0, x0 = 1;
    w >> tracer >> x0;
    CHECK(tracer == 10.0 * static_cast<double>(row.first));  // restart yes: kept
    CHECK(x0 == 0);                                          // restart no: the fix's value
  }
}

TEST_CASE("set property/atom and fix property/atom errors point at the word") {
  struct Bad {
    const char* line;
    const char* message;
  };
  const Bad cases[] = {
      {"set atom 1 property/atom tracr 2",
       "in.p:33:26: error: there is no fix property/atom named 'tracr', did you mean 'tracer'?"},
      {"set atom 1 property/atom start 2",
       "in.p:33:33: error: expected value 2 of property/atom 'start' (2 in all)"},
      {"fix bad all property/atom other scalar yes no no 1 2",
       "in.p:33:52: error: a scalar property/atom takes one value, got 2"},
      {"fix bad all property/atom tracer scalar yes no no 1",
       "in.p:33:27: error: property/atom 'tracer' is already defined by fix tracer"},
      {"dump d all custom 1 out.dump id f_pos",
       "in.p:33:33: error: dump custom fix 'pos' has 2 per-particle column(s); no index is out "
       "of range"},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.line);
    e2e::TempDir dir;
    dir.write("in.p", std::string(scene) + c.line + "\n");
    const auto r = e2e::run(dir, {"-in", "in.p", "-log", "none"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(c.message, 0) == 0);
    if (r.err.rfind(c.message, 0) != 0) MESSAGE(r.err);
  }
}
