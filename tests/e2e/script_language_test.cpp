// The script-language example prints exactly what its README says, and a run's log has the
// layout that lammps-logfile and pizza.py's log.py rely on (shared/spec/output.md).
#include <doctest/doctest.h>
#include <sstream>

#include "e2e_support.h"

TEST_CASE("the script-language example prints what its README shows") {
  e2e::TempDir dir;
  dir.copy_from_repo("examples/script_language/in.loops");
  dir.copy_from_repo("examples/script_language/settings.inc");
  const auto r = e2e::run(dir, {"-in", "in.loops", "-log", "none"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out ==
        "servodem 0.1.0 (LIGGGHTS 3.8 input language)\n"
        "included settings.inc (scale 2.5)\n"
        "step 1: 1 is small\n"
        "step 2: 4 is four\n"
        "step 3: 9 is large\n"
        "immediate: 7.85398163397448279 and servo/hello\n"
        "single quotes keep \"double\" ones\n"
        "Total wall time: 0:00:00\n");
}

namespace {
const char* two_runs = R"(units si
atom_style granular
boundary f f f
region box block 0 1 0 1 0 1 units box
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
set atom 1 diameter 0.01 density 1000
fix grav all gravity 9.81 vector 0 0 -1
fix integ all nve/sphere
timestep 1e-4
thermo 10
thermo_style custom step atoms ke v_h
variable h equal z[1]
run 25
print "between runs"
run 20
)";
}

TEST_CASE("the log parses as lammps-logfile and pizza.py expect") {
  e2e::TempDir dir;
  dir.write("in.log", two_runs);
  const auto r = e2e::run(dir, {"-in", "in.log"});
  REQUIRE(r.exit_code == 0);
  std::istringstream in(r.log);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  int blocks = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].rfind("Memory usage per processor = ", 0) != 0) continue;
    ++blocks;
    REQUIRE(k + 1 < lines.size());
    // The header follows the memory line directly and names the columns as LIGGGHTS does.
    std::istringstream h(lines[k + 1]);
    std::vector<std::string> names;
    for (std::string w; h >> w;) names.push_back(w);
    CHECK(names == std::vector<std::string>{"Step", "Atoms", "KinEng", "h"});
    // Rows are numbers only, up to the "Loop time" line.
    std::size_t j = k + 2;
    int rows = 0;
    for (; j < lines.size() && lines[j].rfind("Loop time of ", 0) != 0; ++j) {
      std::istringstream row(lines[j]);
      double v;
      int count = 0;
      while (row >> v) ++count;
      CHECK_MESSAGE(count == 4, lines[j]);
      CHECK(row.eof());
      ++rows;
    }
    REQUIRE(j < lines.size());
    CHECK(lines[j].find(" on 1 procs for ") != std::string::npos);
    CHECK(rows == 4);  // 0 10 20 25, then 25 30 40 45 (multiples of N, first and last)
  }
  CHECK(blocks == 2);
  const auto b = e2e::thermo_blocks(r.log);
  REQUIRE(b.size() == 2);
  CHECK(b[0].rows.back()[0] == 25);
  CHECK(b[1].rows.front()[0] == 25);
  CHECK(b[1].rows.back()[0] == 45);
}

TEST_CASE("the same script gives the same digits twice") {
  e2e::TempDir a, b;
  a.write("in.log", two_runs);
  b.write("in.log", two_runs);
  const auto ra = e2e::run(a, {"-in", "in.log"});
  const auto rb = e2e::run(b, {"-in", "in.log"});
  REQUIRE(ra.exit_code == 0);
  CHECK(e2e::thermo_row_lines(ra.log) == e2e::thermo_row_lines(rb.log));
}

TEST_CASE("group delete frees the group's bit, a group in use stays") {
  e2e::TempDir dir;
  const std::string head = R"(units si
atom_style granular
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
create_atoms 1 single 0.2 0.5 0.5
group one id 1
group two id 2
group one delete
)";
  // 'three' takes the freed bit; the particles of 'one' are no longer in any group but all.
  dir.write("in.ok", head + R"(group three id 1 2
group one id 2
set group one diameter 0.2
write_restart g.rst
)");
  const auto ok = e2e::run(dir, {"-in", "in.ok", "-log", "none", "-echo", "none"});
  REQUIRE_MESSAGE(ok.exit_code == 0, ok.err);
  CHECK(ok.out.find("2 atoms in group three") != std::string::npos);
  CHECK(ok.out.find("1 atoms in group one") != std::string::npos);
  const auto info = e2e::run(dir, {"restart-info", "g.rst"});
  CHECK(info.out.find("groups         all three two one") != std::string::npos);

  // Read back: the freed-and-reused bits keep their groups.
  dir.write("in.read", R"(read_restart g.rst
group one delete
group two delete
write_restart h.rst
)");
  const auto rd = e2e::run(dir, {"-in", "in.read", "-log", "none", "-echo", "none"});
  REQUIRE_MESSAGE(rd.exit_code == 0, rd.err);
  const auto info2 = e2e::run(dir, {"restart-info", "h.rst"});
  CHECK(info2.out.find("groups         all three\n") != std::string::npos);

  dir.write("in.used", head + "fix g two gravity 9.81 vector 0 0 -1\ngroup two delete\n");
  const auto used = e2e::run(dir, {"-in", "in.used", "-log", "none", "-echo", "none"});
  CHECK(used.exit_code == 2);
  CHECK(used.err.find("in.used:11:7: error: group 'two' cannot be deleted: fix g (gravity) uses "
                      "it") != std::string::npos);
  dir.write("in.all", head + "group all delete\n");
  CHECK(e2e::run(dir, {"-in", "in.all", "-log", "none"})
            .err.find("the group 'all' cannot be deleted") != std::string::npos);
  dir.write("in.typo", head + "group tow delete\n");
  const auto typo = e2e::run(dir, {"-in", "in.typo", "-log", "none", "-echo", "none"});
  CHECK(typo.exit_code == 2);
  CHECK(typo.err.find("did you mean 'two'") != std::string::npos);
}

TEST_CASE("group functions: count, mass, xcm, bound, ke, with a region, and bad arguments named") {
  e2e::TempDir dir;
  dir.write("in.gf", R"(units si
atom_style granular
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
create_atoms 1 single 0.2 0.4 0.7
set atom 2 diameter 0.2 density 1000
velocity all set 1 0 0
region top block 0 1 0 1 0.6 1
group two id 2
group none id 3
variable n equal count(all)
variable nt equal count(all,top)
variable m equal mass(two)
variable zc equal xcm(all,z)
variable vx equal vcm(two,x)
variable zmax equal bound(all,zmax)
variable empty equal bound(none,xmin)
variable k equal ke(all)
print "n ${n} nt ${nt} m ${m} zc ${zc} vx ${vx} zmax ${zmax} empty ${empty} ke ${k}"
)");
  const auto r = e2e::run(dir, {"-in", "in.gf", "-log", "none", "-echo", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  // m2 = 4/3 π 0.1³ 1000; m1 = 4/3 π 0.5³ (create_atoms: diameter 1, density 1).
  CHECK(r.out.find("n 2 nt 1 m 4.18879020478639 zc 0.677777777777778 vx 1 zmax 0.7 empty 1e+20 "
                   "ke 2.35619449019235") != std::string::npos);
  dir.write("in.bad",
            "region box block 0 1 0 1 0 1\ncreate_box 1 box\n"
            "variable z equal xcm(al,z)\nprint ${z}\n");
  const auto bad = e2e::run(dir, {"-in", "in.bad", "-log", "none", "-echo", "none"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("unknown group 'al' in xcm(), did you mean 'all'?") != std::string::npos);
  dir.write("in.gyr", "variable g equal gyration(all)\n");
  const auto gyr = e2e::run(dir, {"-in", "in.gyr", "-log", "none", "-echo", "none"});
  CHECK(gyr.err.find("in.gyr:1:18: error: the group function 'gyration()' is not supported") !=
        std::string::npos);
}
