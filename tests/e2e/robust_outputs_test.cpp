// Output streams that fail (issue 19): a full disk or /dev/full under the log, the thermo table,
// a fix print file or a dump ends the run with exit 5 and a message naming the file, the script
// line that opened it and the step; a closed stdout does not; a dump never stays half-written.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "e2e_support.h"

namespace {

// One falling particle: cheap, and as many steps as a test wants.
std::string falling(const std::string& outputs, int steps = 2000) {
  return R"(units si
atom_style granular
boundary f f f
region box block 0 1 0 1 0 1 units box
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
set group all diameter 0.01 density 2500
fix integr all nve/sphere
timestep 1e-5
thermo 1
)" + outputs +
         "run " + std::to_string(steps) + "\n";
}

struct ShellRun {
  int exit_code = -1;
  std::string err;
};

// servodem under a file size limit of `blocks` 512-byte blocks: writes beyond it fail with
// EFBIG, as on a full disk (SIGXFSZ ignored, so the program sees the error).
ShellRun run_limited(const e2e::TempDir& dir, int blocks, const std::string& args) {
  const std::string cmd = "cd '" + dir.path().string() + "' && sh -c \"trap '' XFSZ; ulimit -f " +
                          std::to_string(blocks) + "; exec '" + e2e::binary() + "' " + args +
                          "\" > limit.out 2> limit.err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, dir.read("limit.err")};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("a log that cannot be written ends the run with exit 5, naming the file and step") {
  e2e::TempDir dir;
  dir.write("in.x", falling(""));
  const e2e::RunResult full = e2e::run(dir, {"-in", "in.x", "-log", "/dev/full"});
  CHECK(full.exit_code == 5);
  CHECK(has(full.err, "cannot write log file '/dev/full': No space left on device"));
  CHECK(has(full.err, "at step "));
  CHECK(has(full.err, "-log on the command line"));

  // A real file that stops growing half way (the 2 MB tmpfs of the report).
  const ShellRun cut = run_limited(dir, 16, "-in in.x -log run.log -screen none");
  CHECK(cut.exit_code == 5);
  CHECK(has(cut.err, "cannot write log file 'run.log': File too large"));
  CHECK(has(cut.err, "at step "));

  // `log FILE` in the script: the error points at that line.
  dir.write("in.log", "log /dev/full\n" + falling(""));
  const e2e::RunResult line = e2e::run(dir, {"-in", "in.log", "-log", "none"});
  CHECK(line.exit_code == 5);
  CHECK(has(line.err, "in.log:1:5: error: cannot write log file '/dev/full'"));
}

TEST_CASE("-thermo, thermo_log and fix print files that fail end the run with exit 5") {
  e2e::TempDir dir;
  dir.write("in.x", falling(""));
  const e2e::RunResult thermo =
      e2e::run(dir, {"-in", "in.x", "-log", "none", "-thermo", "/dev/full"});
  CHECK(thermo.exit_code == 5);
  CHECK(has(thermo.err, "cannot write thermo log '/dev/full': No space left on device"));
  CHECK(has(thermo.err, "at step "));

  dir.write("in.tl", falling("thermo_log table.csv\n"));
  const ShellRun tl = run_limited(dir, 16, "-in in.tl -log none -screen none");
  CHECK(tl.exit_code == 5);
  CHECK(has(tl.err, "in.tl:11:12: error: cannot write thermo log 'table.csv': File too large"));
  CHECK(has(tl.err, "at step "));

  dir.write("in.pr", falling("thermo 0\nfix pr all print 1 \"step $(step) z $(z[1])\" file pr.txt "
                             "screen no\n"));
  const ShellRun pr = run_limited(dir, 16, "-in in.pr -log none -screen none");
  CHECK(pr.exit_code == 5);
  CHECK_MESSAGE(has(pr.err, "in.pr:12:"), pr.err);
  CHECK(has(pr.err, "cannot write fix pr print file 'pr.txt': File too large"));
  CHECK(has(pr.err, "at step "));
}

TEST_CASE("a dump on a full disk names its line and step and leaves no half-written file") {
  e2e::TempDir dir;
  // Per-step files: each is complete or absent, and no temporary file stays behind.
  dir.write("in.multi", falling("thermo 0\ndump d all custom 1 snap/d.*.txt id x y z vx vy vz\n"
                                "dump_modify d label " +
                                    std::string(3000, 'x') + "\n",
                                200));
  const ShellRun multi = run_limited(dir, 4, "-in in.multi -log none -screen none");
  CHECK(multi.exit_code == 5);
  CHECK_MESSAGE(has(multi.err, "in.multi:12:"), multi.err);
  CHECK(has(multi.err, "dump d: cannot write dump file 'snap/d.0.txt'"));
  CHECK(has(multi.err, "(snapshot of step 0)"));
  for (const auto& name : names_in(dir.path() / "snap")) CHECK_MESSAGE(false, name);

  // One file: cut back to its last whole snapshot.
  dir.write("in.single", falling("thermo 0\ndump d all custom 1 one.txt id x y z vx vy vz\n", 200));
  const ShellRun single = run_limited(dir, 8, "-in in.single -log none -screen none");
  CHECK(single.exit_code == 5);
  CHECK(has(single.err, "in.single:12:21: error: dump d: cannot write dump file 'one.txt'"));
  CHECK(has(single.err, "(snapshot of step "));
  const std::string text = dir.read("one.txt");
  REQUIRE(!text.empty());
  const std::string last = text.substr(text.rfind("ITEM: TIMESTEP"));
  CHECK(last.back() == '\n');
  CHECK(std::count(last.begin(), last.end(), '\n') == 10);  // 9 header lines and the atom
}

TEST_CASE("a closed stdout (| head) does not kill the run: the log is written to the end") {
  e2e::TempDir dir;
  dir.write("in.x", falling("", 3000));
  const std::string cmd = "cd '" + dir.path().string() + "' && bash -c \"'" + e2e::binary() +
                          "' -in in.x -log run.log 2> err.txt | head -n 2 > /dev/null; echo "
                          "\\${PIPESTATUS[0]} > status.txt\"";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(dir.read("status.txt") == "0\n");
  const std::string log = dir.read("run.log");
  CHECK(has(log, "WARNING: the screen output failed"));
  CHECK(has(log, "Loop time of"));
  CHECK(has(log, "Total wall time: "));
}

TEST_CASE("the print command's file and append fail with exit 5 at the file's word") {
  // Before, print wrote with an unchecked fprintf: a full disk lost the line and exited 0.
  e2e::TempDir dir;
  dir.write("in.f", "print \"kept on screen\" file /dev/full\nprint \"never reached\"\n");
  const e2e::RunResult file = e2e::run(dir, {"-in", "in.f", "-log", "none"});
  CHECK(file.exit_code == 5);
  CHECK(has(file.out, "kept on screen"));
  CHECK_FALSE(has(file.out, "never reached"));
  CHECK_MESSAGE(has(file.err,
                    "in.f:1:29: error: cannot write print file '/dev/full': No space "
                    "left on device"),
                file.err);
  dir.write("in.a", "print \"x\" append /dev/full\n");
  const e2e::RunResult app = e2e::run(dir, {"-in", "in.a", "-log", "none"});
  CHECK(app.exit_code == 5);
  CHECK(has(app.err, "in.a:1:18: error: cannot write print file '/dev/full'"));
  dir.write("in.ok", "print \"one\" file p.txt\nprint \"two\" append p.txt\n");
  CHECK(e2e::run(dir, {"-in", "in.ok", "-log", "none"}).exit_code == 0);
  CHECK(dir.read("p.txt") == "one\ntwo\n");
}
