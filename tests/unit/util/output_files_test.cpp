// The two output helpers of issue 19: OutputFile (every write, flush and close checked; the
// first failure names the file, the line that opened it and the step) and AtomicFile (a unique
// temporary file beside the target, never a planted link, renamed over the target).
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/output_file.h"

namespace fs = std::filesystem;
using namespace servodem;

namespace {

struct Folder {
  fs::path path;
  Folder() {
    path = fs::temp_directory_path() / ("output-files-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string at(const std::string& name) const { return (path / name).string(); }
  std::string read(const std::string& name) const {
    std::ifstream in(path / name);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

}  // namespace

TEST_CASE("OutputFile: the first failed write names the file, the opening line and the step") {
  OutputFile f("/dev/full", false, "thermo log");
  const auto src = SourceFile::from_text("in.x", "run 1\nthermo_log /dev/full\n");
  f.set_origin(SourceSpan{src, 2, 12, 9, nullptr});
  const std::int64_t step = 42;
  f.set_step_source(&step);
  try {
    for (int k = 0; k < 10000; ++k) f.write("0123456789abcdef\n");
    f.close();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    CHECK(e.message().rfind("cannot write thermo log '/dev/full': No space left on device (", 0) ==
          0);
    CHECK(e.message().find(" at step 42") != std::string::npos);
    CHECK(e.format().rfind("in.x:2:12: error: ", 0) == 0);
  }
  CHECK(f.failed());
  f.write("later writes are dropped, not thrown again\n");
}

TEST_CASE("OutputFile: a folder that does not exist is an error at open") {
  CHECK_THROWS_AS(OutputFile("/nonexistent-folder/x.log", false, "log file"), Error);
}

TEST_CASE("AtomicFile: a new file under a unique name, never through a planted link") {
  Folder d;
  std::ofstream(d.path / "victim") << "precious";
  fs::create_symlink(d.path / "victim", d.path / "r.rst.tmp");
  {
    AtomicFile f(d.at("r.rst"), "restart file");
    CHECK(f.temporary_path().rfind(d.at("r.rst.tmp-") + std::to_string(::getpid()) + "-", 0) == 0);
    struct stat st {};
    REQUIRE(::lstat(f.temporary_path().c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0600);  // private until it is complete
    f.write("new contents");
    f.commit();
  }
  CHECK(d.read("r.rst") == "new contents");
  CHECK(d.read("victim") == "precious");
  // Abandoned (no commit): the target stays, the temporary file goes.
  {
    AtomicFile f(d.at("r.rst"), "restart file");
    f.write("half");
  }
  CHECK(d.read("r.rst") == "new contents");
  for (const auto& e : fs::directory_iterator(d.path))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("AtomicFile: stale temporaries are those of our pattern whose writer is gone") {
  long dead = -1;
  for (long pid = 4194000; pid > 1000 && dead < 0; --pid)
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) dead = pid;
  REQUIRE(dead > 0);
  const std::string d = std::to_string(dead);
  CHECK(is_stale_temporary("r.rst.tmp-" + d + "-0123abcd", "r.rst"));
  CHECK_FALSE(is_stale_temporary("r.rst.tmp-" + std::to_string(::getpid()) + "-0123abcd",
                                 "r.rst"));                                 // ours
  CHECK_FALSE(is_stale_temporary("r.rst.tmp-1-0123abcd", "r.rst"));         // alive (init)
  CHECK_FALSE(is_stale_temporary("r.rst.tmp-" + d + "-0123abc", "r.rst"));  // not 8 hex digits
  CHECK_FALSE(is_stale_temporary("r.rst.tmp-" + d + "-0123abcz", "r.rst"));
  CHECK_FALSE(is_stale_temporary("q.rst.tmp-" + d + "-0123abcd", "r.rst"));  // another target
  CHECK_FALSE(is_stale_temporary("r.rst.tmp", "r.rst"));
}

TEST_CASE("AtomicFile: devices in place, a FIFO without a reader and a missing folder refused") {
  {
    AtomicFile f("/dev/null", "restart file");
    CHECK(f.temporary_path() == "/dev/null");
    f.write("gone");
    f.commit();
  }
  CHECK(fs::is_character_file("/dev/null"));
  Folder d;
  REQUIRE(::mkfifo(d.at("pipe").c_str(), 0600) == 0);
  try {
    AtomicFile f(d.at("pipe"), "restart file");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message().find("FIFO (named pipe) that no program reads") != std::string::npos);
  }
  try {
    AtomicFile f(d.at("no/such/x"), "data file");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message().rfind("cannot write data file '" + d.at("no/such/x") +
                                "': cannot create a temporary file in",
                            0) == 0);
  }
}

TEST_CASE("AtomicFile: a snapshot without the disk syncs still replaces the target whole") {
  Folder d;
  std::ofstream(d.path / "x_100.vtk") << "old snapshot";
  {
    AtomicFile f(d.at("x_100.vtk"), "dump file", Sync::rename_only);
    f.write("new ");
    f.write("snapshot");
    CHECK(d.read("x_100.vtk") == "old snapshot");  // untouched until commit
    f.commit();
  }
  CHECK(d.read("x_100.vtk") == "new snapshot");
  write_file_atomically(d.at("x.vtk.series"), "index", "time-series index", Sync::rename_only);
  CHECK(d.read("x.vtk.series") == "index");
  struct stat st {};
  REQUIRE(::stat(d.at("x.vtk.series").c_str(), &st) == 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  CHECK((st.st_mode & 0777) == (0666 & ~mask));  // the mode of a plain new file
  for (const auto& e : fs::directory_iterator(d.path))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // A full disk is still an error with the target left as it was.
  CHECK_THROWS_AS(write_file_atomically("/dev/full", "x", "dump file", Sync::rename_only), Error);
}

TEST_CASE("AtomicFile: a snapshot removes the stale temporaries of its own target") {
  long dead = -1;
  for (long pid = 4194000; pid > 1000 && dead < 0; --pid)
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) dead = pid;
  REQUIRE(dead > 0);
  Folder d;
  // A folder name of its own: the folder's temporaries are read once per process.
  const fs::path post = d.path / "post-stale-snapshots";
  fs::create_directories(post);
  const std::string tail = ".tmp-" + std::to_string(dead) + "-0123abcd";
  for (const char* name : {"x_100.vtk", "x_200.vtk"}) std::ofstream(post / (name + tail)) << "half";
  const auto write = [&](const char* name) {
    write_file_atomically((post / name).string(), "whole", "dump file", Sync::rename_only);
  };
  write("x_100.vtk");
  CHECK_FALSE(fs::exists(post / ("x_100.vtk" + tail)));
  CHECK(fs::exists(post / ("x_200.vtk" + tail)));  // another target: left for its write
  write("x_150.vtk");
  CHECK(fs::exists(post / ("x_200.vtk" + tail)));
  write("x_200.vtk");
  CHECK_FALSE(fs::exists(post / ("x_200.vtk" + tail)));
  CHECK(d.read("post-stale-snapshots/x_200.vtk") == "whole");
}
