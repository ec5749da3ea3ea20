// Replacing files (issue 19): write_restart, periodic restart, write_data and restart2data
// write a temporary file with a unique name beside the target (never following a planted
// link), rename it over the target, and remove temporaries a killed run left behind; two runs
// writing the same name do not collide.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "e2e_support.h"

namespace fs = std::filesystem;

namespace {

std::string falling(const std::string& outputs, int steps = 20) {
  return R"(units si
atom_style granular
boundary f f f
region box block 0 1 0 1 0 1 units box
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
set group all diameter 0.01 density 2500
fix grav all gravity 9.81 vector 0 0 -1
fix integr all nve/sphere
timestep 1e-5
thermo 10
)" + outputs +
         "run " + std::to_string(steps) + "\n";
}

// A pid no process has (the largest the kernel would give, if free).
long dead_pid() {
  for (long pid = 4194000; pid > 1000; --pid)
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return pid;
  return -1;
}

}  // namespace

TEST_CASE("a link planted at TARGET.tmp is never followed") {
  e2e::TempDir dir;
  dir.write("victim.txt", "precious\n");
  for (const char* name : {"r.rst.tmp", "p.rst.tmp", "d.data.tmp", "x.data.tmp"})
    fs::create_symlink(dir.path() / "victim.txt", dir.path() / name);
  dir.write("in.x", falling("restart 10 p.rst\n") + "write_restart r.rst\nwrite_data d.data\n");
  const e2e::RunResult r = e2e::run(dir, {"-in", "in.x"});
  CHECK(r.exit_code == 0);
  const e2e::RunResult tool = e2e::run(dir, {"restart2data", "r.rst", "x.data"});
  CHECK(tool.exit_code == 0);
  CHECK(dir.read("victim.txt") == "precious\n");
  for (const char* name : {"r.rst", "p.rst", "d.data", "x.data"}) {
    CAPTURE(name);
    CHECK(fs::is_regular_file(fs::symlink_status(dir.path() / name)));
    // 0600 only while it is a temporary file: the result has the usual mode (umask 022 here).
    struct stat st {};
    REQUIRE(::stat((dir.path() / name).c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == (0666 & ~[] {
            const mode_t m = ::umask(0);
            ::umask(m);
            return m;
          }()));
  }
  CHECK(e2e::run(dir, {"restart-info", "p.rst"}).exit_code == 0);
}

TEST_CASE("temporaries a killed run left behind go at the next successful write") {
  e2e::TempDir dir;
  const long dead = dead_pid();
  REQUIRE(dead > 0);
  const std::string stale = "r.rst.tmp-" + std::to_string(dead) + "-0123abcd";
  const std::string live = "r.rst.tmp-" + std::to_string(::getpid()) + "-0123abcd";
  const std::string other = "r.rst.tmp-notours";
  for (const auto& name : {stale, live, other}) dir.write(name, "half a file");
  dir.write("in.x", falling("") + "write_restart r.rst\n");
  CHECK(e2e::run(dir, {"-in", "in.x"}).exit_code == 0);
  CHECK_FALSE(dir.exists(stale));
  CHECK(dir.exists(live));   // its writer may still be writing
  CHECK(dir.exists(other));  // not our naming pattern
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name != live && name != other) CHECK(name.find(".tmp") == std::string::npos);
  }
}

TEST_CASE("two runs writing the same restart file at once both succeed") {
  e2e::TempDir dir;
  dir.write("in.x", falling("restart 1 same.rst\n", 400));
  const std::string b = e2e::binary();
  const std::string cmd = "cd '" + dir.path().string() + "' && ('" + b +
                          "' -in in.x -log a.log -screen none; echo $? > a.status) & (cd '" +
                          dir.path().string() + "' && '" + b +
                          "' -in in.x -log b.log -screen none; echo $? > b.status) & wait";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(dir.read("a.status") == "0\n");
  CHECK(dir.read("b.status") == "0\n");
  CHECK(e2e::run(dir, {"restart-info", "same.rst"}).exit_code == 0);
}
