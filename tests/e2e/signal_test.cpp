// SIGINT, SIGTERM and -timeout (issue 10): a run stops after a complete step, the log is
// complete, the final restart file is written and reads back, the exit code is 6; a second
// SIGINT while stopping exits at once with 130; a label/jump loop stops between commands.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

namespace {

using namespace std::chrono_literals;

/// servodem running in the background in `dir`, its output in out.txt and err.txt.
class Child {
 public:
  Child(const e2e::TempDir& dir, const std::vector<std::string>& args) {
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(dir.path().c_str()) != 0) _exit(127);
      if (!freopen("/dev/null", "r", stdin) || !freopen("out.txt", "w", stdout) ||
          !freopen("err.txt", "w", stderr))
        _exit(127);
      std::vector<std::string> all{e2e::binary()};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int signo) const { kill(pid_, signo); }
  /// The exit code (128 + signal when killed by one), or -1 after `limit` (then killed).
  int wait(std::chrono::seconds limit = 120s) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        return 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(5ms);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
};

/// Polls `ready` for up to two minutes (sanitizer builds are slow).
bool wait_until(const std::function<bool()>& ready) {
  const auto end = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

/// The step in "stopped by … after step N", or -1.
long long stopped_step(const std::string& text) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("after step ([0-9]+)"))) return -1;
  return std::stoll(m[1]);
}

/// The servo_plate bed with restart files every 100 steps and a run far longer than any test.
std::string long_run(const std::string& restart_line = "restart 100 rs.*\n") {
  return scenes::head(scenes::physics()) + restart_line + "run 100000000\n";
}

void check_stopped_run(const e2e::TempDir& dir, const std::string& signal_name,
                       long long at_least) {
  const std::string err = dir.read("err.txt");
  const std::string log = dir.read("log.servodem");
  CAPTURE(err);
  const long long step = stopped_step(err);
  REQUIRE(step >= at_least);
  // The message names the stop, the step, the run and the restart file.
  const std::string rs = "rs." + std::to_string(step);
  CHECK(err.find("servodem: stopped by " + signal_name + " after step " + std::to_string(step) +
                 " (the run at in.long:") != std::string::npos);
  CHECK(err.find("restart file '" + rs + "' holds step " + std::to_string(step)) !=
        std::string::npos);
  // The log is complete: the run summary of the stopped run, the message, the wall time.
  CHECK(log.find("Loop time of") != std::string::npos);
  CHECK(log.find("for " + std::to_string(step) + " steps with 2500 atoms") != std::string::npos);
  CHECK(log.find("servodem: stopped by " + signal_name) != std::string::npos);
  CHECK(log.rfind("Total wall time: ") != std::string::npos);
  CHECK(log.substr(log.size() - 1) == "\n");
  // The thermo rows up to the stop are all there, and the last one is the stop step's.
  const auto rows = scenes::rows_by_step(log);
  REQUIRE(!rows.empty());
  CHECK(rows.rbegin()->first == step);
  CHECK(rows.size() == static_cast<std::size_t>(step / 10 + 1 + (step % 10 != 0 ? 1 : 0)));
  // The final restart file reads back and holds the stop step.
  REQUIRE(dir.exists(rs));
  const e2e::RunResult info = e2e::run(dir, {"restart-info", rs});
  CHECK(info.exit_code == 0);
  CHECK(std::regex_search(info.out, std::regex("step +" + std::to_string(step) + "\\b")));
  CHECK(info.out.find("2500") != std::string::npos);
}

}  // namespace

TEST_CASE("SIGINT stops a run after a complete step with a final restart file (exit 6)") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.long", long_run());
  Child child(dir, {"-in", "in.long"});
  REQUIRE(wait_until([&] { return dir.exists("rs.300"); }));
  child.signal(SIGINT);
  CHECK(child.wait() == 6);
  check_stopped_run(dir, "SIGINT", 300);
  CHECK(dir.read("err.txt").find("SIGINT: stopping after this step") != std::string::npos);

  // The state continues: read_restart, the fixes again, a few more steps.
  const long long step = stopped_step(dir.read("err.txt"));
  dir.write("in.more", scenes::tail("rs." + std::to_string(step), scenes::physics()) + "run 20\n");
  const e2e::RunResult more = e2e::run(dir, {"-in", "in.more", "-log", "log.more"});
  CHECK(more.exit_code == 0);
  const auto rows = scenes::rows_by_step(dir.read("log.more"));
  REQUIRE(!rows.empty());
  CHECK(rows.begin()->first == step);
  CHECK(rows.rbegin()->first == step + 20);
}

TEST_CASE("SIGTERM stops a run the same way") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.long", long_run());
  Child child(dir, {"-in", "in.long"});
  REQUIRE(wait_until([&] { return dir.exists("rs.400"); }));
  child.signal(SIGTERM);
  CHECK(child.wait() == 6);
  check_stopped_run(dir, "SIGTERM", 400);
}

TEST_CASE("SIGHUP (a closed terminal) stops a run as SIGTERM does, with the final restart") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.long", long_run());
  Child child(dir, {"-in", "in.long"});
  REQUIRE(wait_until([&] { return dir.exists("rs.300"); }));
  child.signal(SIGHUP);
  CHECK(child.wait() == 6);
  check_stopped_run(dir, "SIGHUP", 300);
  CHECK(dir.read("err.txt").find("SIGHUP: stopping after this step") != std::string::npos);
}

TEST_CASE("-timeout stops a run as SIGTERM does, with its own message") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.long", long_run());
  Child child(dir, {"-in", "in.long", "-timeout", "3"});
  CHECK(child.wait() == 6);
  check_stopped_run(dir, "the -timeout of 3 s", 1);
}

TEST_CASE("no restart command: no restart file, still exit 6 and a complete log") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  dir.write("in.long", long_run("thermo_modify flush yes\n"));
  Child child(dir, {"-in", "in.long"});
  REQUIRE(
      wait_until([&] { return scenes::rows_by_step(dir.read("log.servodem")).count(200) == 1; }));
  child.signal(SIGINT);
  CHECK(child.wait() == 6);
  const std::string err = dir.read("err.txt");
  CAPTURE(err);
  CHECK(stopped_step(err) >= 200);
  CHECK(err.find("restart file") == std::string::npos);
  CHECK(dir.read("log.servodem").find("Total wall time: ") != std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    CHECK(e.path().filename().string().rfind("rs.", 0) == std::string::npos);
}

TEST_CASE("a second SIGINT while stopping exits at once with 130") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  // The final restart goes to a named pipe that this test opens but never reads: the write
  // blocks once the pipe's buffer is full, so the process is reliably still stopping when the
  // second SIGINT comes. (A pipe that nobody opened is an error, not a wait: issue 19.)
  REQUIRE(mkfifo((dir.path() / "rs.fifo").c_str(), 0600) == 0);
  const int reader = ::open((dir.path() / "rs.fifo").c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  dir.write("in.long", long_run("restart 100000000 rs.fifo\n"));
  Child child(dir, {"-in", "in.long"});
  REQUIRE(wait_until([&] {
    return dir.read("log.servodem").find("Memory usage per processor") != std::string::npos;
  }));
  child.signal(SIGINT);
  REQUIRE(wait_until([&] {
    return dir.read("err.txt").find("SIGINT: stopping after this step") != std::string::npos;
  }));
  std::this_thread::sleep_for(200ms);  // into the blocked write to the pipe
  child.signal(SIGINT);
  CHECK(child.wait() == 130);
  ::close(reader);
  CHECK(dir.read("err.txt").find("second interrupt (SIGINT): exiting at once") !=
        std::string::npos);
}

TEST_CASE("a named pipe that no program reads is an error as a restart target, not a hang") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  REQUIRE(mkfifo((dir.path() / "rs.fifo").c_str(), 0600) == 0);
  dir.write("in.fifo", scenes::head(scenes::physics()) + "run 20\nwrite_restart rs.fifo\n");
  Child child(dir, {"-in", "in.fifo"});
  CHECK(child.wait(60s) == 5);
  CHECK(dir.read("err.txt").find("cannot write restart file 'rs.fifo': it is a FIFO (named pipe) "
                                 "that no program reads") != std::string::npos);
}

TEST_CASE("a main script from a pipe that no program writes stops on SIGTERM and on -timeout") {
  e2e::TempDir dir;
  REQUIRE(mkfifo((dir.path() / "in.fifo").c_str(), 0600) == 0);
  {
    Child child(dir, {"-in", "in.fifo", "-log", "none"});
    std::this_thread::sleep_for(300ms);  // blocked in waiting for a writer before the change
    child.signal(SIGTERM);
    CHECK(child.wait(30s) == 6);
    CHECK(dir.read("err.txt").find("stopped by SIGTERM while waiting for input from 'in.fifo'") !=
          std::string::npos);
  }
  {
    Child child(dir, {"-in", "in.fifo", "-log", "none", "-timeout", "0.3"});
    CHECK(child.wait(30s) == 6);
    CHECK(dir.read("err.txt").find("stopped by the -timeout of 0.3 s while waiting for input") !=
          std::string::npos);
  }
  {
    // A writer that comes later is still read whole.
    Child child(dir, {"-in", "in.fifo", "-log", "none"});
    std::this_thread::sleep_for(200ms);
    const int writer = ::open((dir.path() / "in.fifo").c_str(), O_WRONLY);
    REQUIRE(writer >= 0);
    const std::string text = "print \"from the pipe\"\n";
    CHECK(::write(writer, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
    ::close(writer);
    CHECK(child.wait(30s) == 0);
    CHECK(dir.read("out.txt").find("from the pipe") != std::string::npos);
  }
}

TEST_CASE("a label/jump loop that never runs stops on SIGTERM and on -timeout") {
  e2e::TempDir dir;
  dir.write("in.loop", "variable i equal 0\nlabel again\nvariable i equal 1\njump SELF again\n");
  {
    Child child(dir, {"-in", "in.loop", "-log", "none", "-echo", "none"});
    std::this_thread::sleep_for(300ms);
    child.signal(SIGTERM);
    CHECK(child.wait() == 6);
    const std::string err = dir.read("err.txt");
    CAPTURE(err);
    CHECK(std::regex_search(
        err, std::regex("servodem: stopped by SIGTERM before the command '(variable|jump|label)' "
                        "at in\\.loop:[234]:1\n")));
  }
  {
    Child child(dir, {"-in", "in.loop", "-log", "loop.log", "-echo", "none", "-timeout", "0.5"});
    CHECK(child.wait(30s) == 6);
    const std::string err = dir.read("err.txt");
    CAPTURE(err);
    CHECK(err.find("servodem: stopped by the -timeout of 0.5 s before the command '") !=
          std::string::npos);
    const std::string log = dir.read("loop.log");
    CHECK(log.find("servodem: stopped by the -timeout of 0.5 s") != std::string::npos);
    CHECK(log.find("Total wall time: ") != std::string::npos);
  }
}

TEST_CASE("-timeout wants a positive number of seconds") {
  e2e::TempDir dir;
  dir.write("in.x", "print hi\n");
  // NaN passes a "positive" check (every comparison is false) and would never fire.
  for (const char* bad : {"0", "-1", "soon", "nan", "inf"}) {
    CAPTURE(bad);
    const e2e::RunResult r = e2e::run(dir, {"-in", "in.x", "-timeout", bad});
    CHECK(r.exit_code == 1);
  }
  const e2e::RunResult ok = e2e::run(dir, {"-in", "in.x", "-timeout", "60"});
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("hi\n") != std::string::npos);
}

TEST_CASE("on a terminal, the SIGINT message and what follows it clear the progress line first") {
  e2e::TempDir dir;
  if (!scenes::copy_scene(dir)) return;
  if (std::system("command -v script > /dev/null 2>&1") != 0) return;
  // No thermo row until the stop: the progress line shows when SIGINT comes.
  std::string script = long_run();
  script.insert(script.rfind("run "), "thermo 100000000\n");
  dir.write("in.long", script);
  dir.write("stop.sh", "'" + e2e::binary() +
                           "' -in in.long -log none & p=$!\n"
                           "n=0; while [ ! -e rs.300 ] && [ $n -lt 2400 ]; do sleep 0.05; "
                           "n=$((n+1)); done\n"
                           "sleep 0.5; kill -INT $p; wait $p\n");
  const std::string cmd = "cd '" + dir.path().string() +
                          "' && SERVODEM_PROGRESS_DELAY=0 script -q -e -c 'sh stop.sh' "
                          "/dev/null > tty.txt 2>&1";
  CHECK(WEXITSTATUS(std::system(cmd.c_str())) == 6);
  const std::string tty = dir.read("tty.txt");
  REQUIRE(tty.find("particle-steps/s") != std::string::npos);
  // The message starts on the erased line, not after the progress text.
  CHECK(tty.find("\r\033[Kservodem: SIGINT: stopping after this step") != std::string::npos);
  // After each drawing of the line, the next output is a redraw or the erase.
  const std::string drawn = "left\033[K";
  int draws = 0;
  for (auto at = tty.find(drawn); at != std::string::npos; at = tty.find(drawn, at + 1)) {
    ++draws;
    const std::string next = tty.substr(at + drawn.size(), 5);
    CAPTURE(next);
    CHECK((next.rfind("\rstep", 0) == 0 || next.rfind("\r\033[K", 0) == 0));
  }
  CHECK(draws > 0);
  CHECK(tty.find("servodem: stopped by SIGINT") != std::string::npos);
}
