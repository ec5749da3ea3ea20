// `shell cd` and `shell mkdir` run without a program, and every later relative path follows
// `shell cd`: include, log, dumps, write_data/read_data, write_restart/read_restart. Other
// shell uses and failures stop at the word. compute_modify takes LIGGGHTS 3.8's keywords.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

const std::string bodies = R"X(units si
atom_style granular
atom_modify map array
boundary f f f
region box block -0.02 0.02 -0.02 0.02 0 0.06 units box
create_box 1 box
create_atoms 1 single 0.0 0.0 0.01
create_atoms 1 single 0.001 0.0 0.02
set group all diameter 0.004 density 2500
)X";

const std::string physics = scenes::contact_block() + R"X(timestep 1e-5
fix grav all gravity 9.81 vector 0 0 -1
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
)X";

}  // namespace

TEST_CASE("shell mkdir and shell cd: later relative paths resolve in the new folder") {
  e2e::TempDir dir;
  dir.write("in.first", "shell mkdir out out/dumps\nshell mkdir out\nshell cd out\n" +
                            std::string("log run.log\ninclude ../in.part\n") + bodies + physics +
                            R"X(dump d all custom 10 dumps/d.*.txt id z
thermo 10
run 20
write_data state.data
write_restart state.rst
shell cd ..
print "back" file back.txt
)X");
  dir.write("in.part", "print \"included from the parent\" file included.txt\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.first", "-log", "none"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(std::filesystem::is_directory(dir.path() / "out" / "dumps"));
  CHECK(dir.read("out/included.txt") == "included from the parent\n");
  CHECK(dir.read("out/run.log").find("Loop time of") != std::string::npos);
  CHECK(dir.exists("out/dumps/d.0.txt"));
  CHECK(dir.exists("out/dumps/d.20.txt"));
  CHECK(dir.exists("out/state.data"));
  CHECK(dir.exists("out/state.rst"));
  CHECK(dir.read("back.txt") == "back\n");  // cd .. came back
  CHECK(!dir.exists("run.log"));
  CHECK(!dir.exists("state.data"));

  // read_restart and read_data read from the folder cd moved to.
  dir.write("in.restart",
            "shell cd out\nread_restart state.rst\n" + physics + "thermo 10\nrun 10\n");
  const e2e::RunResult rr = e2e::run(dir, {"-in", "in.restart", "-log", "none"});
  CAPTURE(rr.err);
  CHECK(rr.exit_code == 0);
  dir.write("in.data",
            "units si\natom_style granular\natom_modify map array\nboundary f f f\n"
            "shell cd out\nread_data state.data\n" +
                physics + "run 10\n");
  const e2e::RunResult rd = e2e::run(dir, {"-in", "in.data", "-log", "none"});
  CAPTURE(rd.err);
  CHECK(rd.exit_code == 0);
}

TEST_CASE("shell: failures and other uses stop at the word, and nothing runs") {
  e2e::TempDir dir;
  dir.write("afile", "");
  auto error_of = [&](const std::string& script) {
    dir.write("in.x", script);
    const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-log", "none"});
    CHECK(r.exit_code == 2);
    return r.err;
  };
  CHECK(
      error_of("shell cd nothere\n")
          .find("in.x:1:10: error: shell cd: cannot change to directory 'nothere': No such file or "
                "directory\nshell cd nothere\n         ^~~~~~~\n") != std::string::npos);
  CHECK(error_of("shell mkdir a/b/c\n")
            .find("in.x:1:13: error: shell mkdir: cannot create directory 'a/b/c': No such file or "
                  "directory\n") != std::string::npos);
  CHECK(
      error_of("shell mkdir ok afile\n")
          .find(
              "in.x:1:16: error: shell mkdir: cannot create directory 'afile': a file of that name "
              "exists\n") != std::string::npos);
  CHECK(std::filesystem::is_directory(dir.path() / "ok"));  // made before the failure
  CHECK(error_of("shell cd\n").find("in.x:1:") != std::string::npos);
  CHECK(error_of("shell cd a b\n").find("in.x:1:12:") != std::string::npos);
  CHECK(error_of("shell mkdir\n").find("a directory after 'shell mkdir'") != std::string::npos);
  CHECK(error_of("shell touch pwned\n").find("in.x:1:7: error: 'shell touch' is not supported") !=
        std::string::npos);
  CHECK(!dir.exists("pwned"));
}

TEST_CASE("compute_modify: extra and dynamic as LIGGGHTS 3.8, thermo_temp with its warning") {
  e2e::TempDir dir;
  dir.write("in.ok", bodies + R"X(compute k all ke
compute_modify thermo_temp dynamic yes
compute_modify k extra 3 dynamic no
compute_modify thermo_temp dynamic/dof yes
)X");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.ok", "-log", "none"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string all = r.out + r.err;
  CHECK(all.find("WARNING: in.ok:11:16: thermo_temp, the temperature compute of LIGGGHTS' thermo "
                 "output, is deprecated there") != std::string::npos);
  CHECK(all.find("LIGGGHTS 3.8 rejects 'dynamic/dof'") != std::string::npos);

  auto error_of = [&](const std::string& line) {
    dir.write("in.x", bodies + "compute k all ke\n" + line);
    const e2e::RunResult e = e2e::run(dir, {"-in", "in.x", "-log", "none"});
    CHECK(e.exit_code == 2);
    return e.err;
  };
  CHECK(error_of("compute_modify kk dynamic yes\n")
            .find("in.x:11:16: error: could not find compute ID 'kk' to modify, did you mean "
                  "'k'?") != std::string::npos);
  CHECK(error_of("compute_modify k dynamic maybe\n").find("in.x:11:26:") != std::string::npos);
  CHECK(error_of("compute_modify k bogus 3\n")
            .find("in.x:11:18: error: unknown compute_modify keyword 'bogus'") !=
        std::string::npos);
  CHECK(error_of("compute_modify k\n").find("in.x:11:") != std::string::npos);
}
