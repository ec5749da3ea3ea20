// Restart files that cannot be read or written, and redefinitions that do not fit the file:
// each gives its own clear message and exit code (5 for files, 3 for setup), never a crash,
// and a failed write leaves the previous restart file as it was.
#include <doctest/doctest.h>
#include <unistd.h>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "scenes.h"

namespace {

struct Fixture {
  e2e::TempDir dir;
  bool ok = false;
  std::string good;  ///< bytes of a valid restart at step 50
  Fixture() {
    ok = scenes::copy_scene(dir);
    if (!ok) return;
    dir.write("in.first", scenes::head(scenes::physics()) + "run 50\nwrite_restart good.rst\n");
    const auto r = e2e::run(dir, {"-in", "in.first"});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    good = scenes::bytes_of(dir.path() / "good.rst");
  }
  void write_bytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir.path() / name, std::ios::binary) << bytes;
  }
  /// read_restart FILE with the physics; returns the result.
  e2e::RunResult read(const std::string& file,
                      const std::string& physics = scenes::physics()) const {
    dir.write("in.read", scenes::tail(file, physics) + "run 10\n");
    return e2e::run(dir, {"-in", "in.read"});
  }
};

// Section offsets from `servodem restart-info`: (offset, payload bytes) per section.
std::vector<std::pair<long long, long long>> section_table(const e2e::TempDir& dir,
                                                           const std::string& file) {
  const auto info = e2e::run(dir, {"restart-info", file});
  REQUIRE(info.exit_code == 0);
  std::vector<std::pair<long long, long long>> out;
  std::istringstream in(info.out.substr(info.out.find("id / style")));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string number, kind;
    long long version = 0, offset = 0, bytes = 0;
    row >> number >> kind;
    if (kind == "pair") row >> kind;  // "pair history"
    row >> version >> offset >> bytes;
    out.emplace_back(offset, bytes);
  }
  return out;
}

}  // namespace

TEST_CASE(
    "restart errors: missing, directory, empty, not a restart, newer, truncated, flipped bytes") {
  Fixture fx;
  if (!fx.ok) return;
  auto expect = [&](const std::string& file, const std::string& text) {
    const auto r = fx.read(file);
    CHECK_MESSAGE(r.exit_code == 5, file, ": ", r.err);
    CHECK_MESSAGE(r.err.find(text) != std::string::npos, file, ": expected '", text, "' in\n",
                  r.err);
    CHECK(r.err.find("in.read:2:14: error:") != std::string::npos);  // points at the file name word
  };
  expect("missing.rst", "cannot open restart file 'missing.rst': No such file or directory");
  std::filesystem::create_directory(fx.dir.path() / "folder.rst");
  expect("folder.rst", "is a directory");
  fx.write_bytes("empty.rst", "");
  expect("empty.rst", "the file is empty (0 bytes)");
  expect("bed.data", "(a data file? use read_data), not a servodem restart file");
  fx.write_bytes("junk.rst", std::string(64, 'x'));
  expect("junk.rst", "not a servodem restart file (wrong magic bytes");
  {
    std::string b = fx.good;
    b[8] = 9;  // format version 9, with a header checksum that fits
    const std::uint32_t crc = scenes::crc32c(b.substr(0, 28));  // format 2's header
    std::memcpy(b.data() + 28, &crc, 4);
    fx.write_bytes("newer.rst", b);
    expect("newer.rst", "format version 9 is newer than this servodem reads (up to 2)");
  }
  const auto sections = section_table(fx.dir, "good.rst");
  REQUIRE(sections.size() >= 10);
  const std::vector<std::string> labels{"section 1 (meta)", "section 2 (particles)",
                                        "section 3 (pair history)",
                                        "section 4 (fix xw1 wall/gran)"};
  for (std::size_t k = 0; k < sections.size(); ++k) {
    const auto [offset, bytes] = sections[k];
    // Cut at the section boundary and inside the payload.
    fx.write_bytes("cut.rst", fx.good.substr(0, static_cast<std::size_t>(offset)));
    expect("cut.rst", "without its trailer");
    fx.write_bytes("cut.rst", fx.good.substr(0, static_cast<std::size_t>(offset + 40 + bytes / 2)));
    expect("cut.rst", "truncated");
    // One flipped byte in the payload.
    std::string b = fx.good;
    const auto at =
        static_cast<std::size_t>(sections[k].first) +
        (k + 1 < sections.size()
             ? static_cast<std::size_t>(sections[k + 1].first - sections[k].first) / 2 + 8
             : 40);
    b[at] = static_cast<char>(b[at] ^ 0x04);
    fx.write_bytes("flip.rst", b);
    const auto r = fx.read("flip.rst");
    CHECK(r.exit_code == 5);
    CHECK_MESSAGE(r.err.find("corrupt") != std::string::npos, r.err);
    if (k < labels.size() && r.err.find("payload") != std::string::npos)
      CHECK(r.err.find(labels[k]) != std::string::npos);
  }
  // The trailer.
  fx.write_bytes("cut.rst", fx.good.substr(0, fx.good.size() - 3));
  expect("cut.rst", "trailer");
  // The shell tools give the same errors and exit code.
  const auto info = e2e::run(fx.dir, {"restart-info", "flip.rst"});
  CHECK(info.exit_code == 5);
  CHECK(info.err.find("restart file 'flip.rst'") != std::string::npos);
}

TEST_CASE("restart errors: a full disk and an unwritable folder leave the previous file intact") {
  Fixture fx;
  if (!fx.ok) return;
  // /dev/full: writes fail with ENOSPC; the device is written in place, never renamed over.
  fx.dir.write("in.full",
               scenes::tail("good.rst", scenes::physics()) + "run 20\nwrite_restart /dev/full\n");
  const auto full = e2e::run(fx.dir, {"-in", "in.full"});
  CHECK(full.exit_code == 5);
  CHECK(full.err.find("cannot write restart file '/dev/full': No space left on device") !=
        std::string::npos);
  CHECK(std::filesystem::is_character_file("/dev/full"));
  CHECK(scenes::rows_by_step(full.log).count(70) == 1);  // the run's output is complete

  // A real file system that fills up: a file size limit makes the write fail (EFBIG) half way.
  fx.dir.write("in.limit",
               scenes::tail("good.rst", scenes::physics()) + "run 20\nwrite_restart good.rst\n");
  const std::string cmd = "cd '" + fx.dir.path().string() +
                          "' && sh -c \"trap '' XFSZ; ulimit -f 256; exec '" + e2e::binary() +
                          "' -in in.limit -log log.limit\" > out.limit 2> err.limit";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 5);
  CHECK(fx.dir.read("err.limit").find("cannot write restart file 'good.rst': File too large") !=
        std::string::npos);
  CHECK(fx.dir.read("err.limit").find("'good.rst' was left as it was") != std::string::npos);
  CHECK(scenes::bytes_of(fx.dir.path() / "good.rst") == fx.good);
  for (const auto& e : std::filesystem::directory_iterator(fx.dir.path()))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  CHECK(scenes::rows_by_step(fx.dir.read("log.limit")).count(70) == 1);

  // A folder that cannot hold files: a path through a regular file (root ignores chmod).
  fx.dir.write("in.nodir",
               scenes::tail("good.rst", scenes::physics()) + "restart 10 bed.data/r.*\nrun 20\n");
  const auto nodir = e2e::run(fx.dir, {"-in", "in.nodir"});
  // Found at the restart command, before the run, at the file name.
  CHECK(nodir.exit_code == 5);
  CHECK(nodir.err.find("cannot write restart file 'bed.data/r.*': 'bed.data' is not a folder") !=
        std::string::npos);
  CHECK(nodir.err.find("in.nodir:") != std::string::npos);
  CHECK(scenes::rows_by_step(nodir.log).count(60) == 0);  // no step was run
  // A folder that does not exist yet is created, as for dumps.
  fx.dir.write("in.newdir", scenes::tail("good.rst", scenes::physics()) +
                                "restart 10 post/restart/r.*\nrun 20\n");
  const auto newdir = e2e::run(fx.dir, {"-in", "in.newdir"});
  CHECK(newdir.exit_code == 0);
  CHECK(fx.dir.exists("post/restart/r.60"));
  CHECK(fx.dir.exists("post/restart/r.70"));
  if (::geteuid() != 0) {
    std::filesystem::create_directory(fx.dir.path() / "ro");
    std::filesystem::permissions(fx.dir.path() / "ro", std::filesystem::perms::owner_read |
                                                           std::filesystem::perms::owner_exec);
    fx.dir.write("in.ro", scenes::tail("good.rst", scenes::physics()) + "write_restart ro/x.rst\n");
    const auto ro = e2e::run(fx.dir, {"-in", "in.ro"});
    CHECK(ro.exit_code == 5);
    CHECK(ro.err.find("Permission denied") != std::string::npos);
    std::filesystem::permissions(fx.dir.path() / "ro", std::filesystem::perms::owner_all);
  }
}

TEST_CASE("restart errors: redefinitions that do not fit the stored state") {
  Fixture fx;
  if (!fx.ok) return;
  // The servo redefined with another style.
  auto r = fx.read("good.rst", scenes::physics("", "mesh/surface/stress"));
  CHECK(r.exit_code == 3);
  CHECK_MESSAGE(
      r.err.find(
          "fix servo mesh/surface/stress: the restart file 'good.rst' holds the state of fix servo "
          "with style mesh/surface/stress/servo") != std::string::npos,
      r.err);
  // The servo with a mesh of another triangle count (the plate split into four triangles).
  fx.dir.write("plate4.stl", R"(solid plate
facet normal 0 0 1
outer loop
vertex -0.049 -0.049 0.04
vertex 0 -0.049 0.04
vertex 0 0.049 0.04
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.049 -0.049 0.04
vertex 0 0.049 0.04
vertex -0.049 0.049 0.04
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 -0.049 0.04
vertex 0.049 -0.049 0.04
vertex 0.049 0.049 0.04
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 -0.049 0.04
vertex 0.049 0.049 0.04
vertex 0 0.049 0.04
endloop
endfacet
endsolid plate
)");
  r = fx.read("good.rst", scenes::physics("", "mesh/surface/stress/servo", "plate4.stl"));
  CHECK(r.exit_code == 3);
  CHECK_MESSAGE(
      r.err.find(
          "fix servo: the restart file holds a mesh of 2 triangle(s) but 'plate4.stl' has 4") !=
          std::string::npos,
      r.err);
  // Sections nobody claims: warnings naming the fixes, and the run goes on.
  std::string physics = scenes::physics();
  physics.erase(physics.find("fix servo all"),
                physics.find("thermo_style") - physics.find("fix servo all"));
  physics.erase(physics.find("fix zw1"), physics.find("fix integr") - physics.find("fix zw1"));
  physics.erase(physics.find("thermo_style"),
                physics.find("thermo_modify") - physics.find("thermo_style"));
  r = fx.read("good.rst", physics);
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  CHECK(r.log.find("WARNING: restart file 'good.rst': no fix claimed the state of fix servo "
                   "(mesh/surface/stress/servo)") != std::string::npos);
  CHECK(r.log.find("no fix claimed the state of fix servowall (wall/gran)") != std::string::npos);
  CHECK(r.log.find("no fix claimed the state of fix zw1 (wall/gran)") != std::string::npos);
  // read_restart after the box exists.
  fx.dir.write("in.twice", "atom_style granular\nread_restart good.rst\nread_restart good.rst\n");
  r = e2e::run(fx.dir, {"-in", "in.twice"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("read_restart must come before the simulation box is defined") !=
        std::string::npos);
}
