// Restart file format: CRC-32C, round trip of the whole state, and a clear io error (never a
// crash or a partial state) for every kind of damage: truncation at every byte, a flipped
// byte anywhere, wrong magic, another byte order, a newer version.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <unistd.h>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "io/restart.h"
#include "restart_image.h"
#include "util/error.h"

namespace {

using namespace servodem;

struct Scene {
  Console console;
  core::Simulation sim{console};
  Scene() {
    console.set_screen(nullptr);
    sim.box.defined = true;
    sim.box.lo = {-1, -1, 0};
    sim.box.hi = {1, 1, 2};
    sim.box.initial_lo = sim.box.lo;
    sim.box.initial_hi = sim.box.hi;
    sim.box.boundary[2][1] = core::BoundaryStyle::shrink_min;
    sim.ntypes = 2;
    sim.step = 1234;
    sim.atime = 0.5;
    sim.atimestep = 1000;
    sim.dt = 1e-5;
    sim.forces_current = true;
    sim.groups.define("bed");
    for (int k = 0; k < 5; ++k) {
      const std::size_t i = sim.particles.add(
          10 + 3 * k, 1 + k % 2, Vec3{0.1 * k, -0.2 * k, 0.3 + k}, 0.01 * (k + 1), 2500);
      sim.particles.v[i] = {1.0 / 3.0 * k, -k * 0.1, 0.7};
      sim.particles.omega[i] = {k * 1e-3, 2.0, -1.0 / 7.0};
      sim.particles.f[i] = {k + 0.25, -1.5, 1e-300};
      sim.particles.torque[i] = {3.0, k * 1e-9, -2.0};
      sim.particles.mask[i] = k < 3 ? 3u : 1u;
      sim.particles.image[i] = {k, -k, 1};
    }
    // Two live contacts (0,1) and (2,4) and a dead one (1,3).
    core::ContactTable& t = sim.pair_contacts;
    t.dense = true;
    t.history_size = 3;
    t.offsets = {0, 1, 2, 3, 3, 3};
    t.partners = {1, 3, 4};
    t.history = {0.1, -0.2, 0.3, 0, 0, 0, 1e-7, 2e-7, -3e-7};
    sim.neighbor.ids_at_build = sim.particles.id;
  }
};

using testing::image_of;
using testing::temp_path;

// Parses and restores an image into a fresh simulation; returns the io error text or "".
std::string load(const std::vector<std::uint8_t>& bytes) {
  try {
    io::RestartFile f = io::parse_restart_bytes(bytes, "test.restart");
    Console console;
    console.set_screen(nullptr);
    core::Simulation sim(console);
    const io::RestartMeta meta = io::restore_meta(sim, f);
    io::restore_particles(sim, f, meta);
    io::restore_pair_history(sim, f);
    (void)io::describe_restart(f);
    return "";
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    return e.message();
  }
}

}  // namespace

TEST_CASE("crc32c matches the standard check value") {
  CHECK(io::crc32c("123456789", 9) == 0xE3069283u);
  CHECK(io::crc32c("", 0) == 0u);
  // Continuing over pieces equals one pass.
  const char* text = "The quick brown fox jumps over the lazy dog, twice or more";
  const std::size_t n = std::strlen(text);
  CHECK(io::crc32c(text + 13, n - 13, io::crc32c(text, 13)) == io::crc32c(text, n));
}

TEST_CASE("a restart round trip restores every field bit for bit") {
  Scene s;
  const std::vector<std::uint8_t> bytes = image_of(s.sim);
  io::RestartFile f = io::parse_restart_bytes(bytes, "x.restart");
  Console console;
  console.set_screen(nullptr);
  core::Simulation sim(console);
  const io::RestartMeta meta = io::restore_meta(sim, f);
  io::restore_particles(sim, f, meta);
  CHECK(io::restore_pair_history(sim, f) == 2);
  CHECK(meta.program_version == "servodem test");
  CHECK(sim.step == 1234);
  CHECK(sim.atime == 0.5);
  CHECK(sim.atimestep == 1000);
  CHECK(sim.dt == 1e-5);
  CHECK(sim.ntypes == 2);
  CHECK(sim.forces_current);
  CHECK(sim.box.boundary[2][1] == core::BoundaryStyle::shrink_min);
  CHECK(sim.box.hi.z == 2.0);
  REQUIRE(sim.groups.names().size() == 2);
  CHECK(sim.groups.names()[1] == "bed");
  const core::Particles &a = s.sim.particles, &b = sim.particles;
  REQUIRE(b.size() == a.size());
  CHECK(std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.omega.data(), b.omega.data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.f.data(), b.f.data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(std::memcmp(a.torque.data(), b.torque.data(), a.size() * sizeof(Vec3)) == 0);
  CHECK(a.id == b.id);
  CHECK(a.type == b.type);
  CHECK(a.mask == b.mask);
  CHECK(a.radius == b.radius);
  CHECK(a.mass == b.mass);
  CHECK(a.image == b.image);
  CHECK(b.index_of(22) == 4);
  CHECK(b.max_id() == 22);
  // Only live contacts travel, in the same rows.
  const core::ContactTable& t = sim.pair_contacts;
  CHECK(t.offsets == std::vector<std::uint32_t>{0, 1, 1, 2, 2, 2});
  CHECK(t.partners == std::vector<std::uint32_t>{1, 4});
  CHECK(t.history == std::vector<double>{0.1, -0.2, 0.3, 1e-7, 2e-7, -3e-7});
  // A second write of the restored state is the same file but for nothing.
  sim.neighbor.ids_at_build = sim.particles.id;
  CHECK(image_of(sim).size() == bytes.size());
}

TEST_CASE("every truncation and every flipped byte is a clear io error") {
  Scene s;
  const std::vector<std::uint8_t> bytes = image_of(s.sim);
  REQUIRE(load(bytes).empty());
  int truncated = 0;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string msg = load(
        std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    CHECK_FALSE(msg.empty());
    truncated += msg.find("truncated") != std::string::npos ||
                 msg.find("empty") != std::string::npos || msg.find("magic") != std::string::npos;
  }
  CHECK(truncated == static_cast<int>(bytes.size()));
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::vector<std::uint8_t> bad = bytes;
    bad[k] ^= 0x10;
    CHECK_MESSAGE(!load(bad).empty(), "flipped byte ", k, " was not detected");
  }
}

TEST_CASE("each damaged part names what is wrong") {
  Scene s;
  const std::vector<std::uint8_t> good = image_of(s.sim);
  const io::RestartFile f = io::parse_restart_bytes(good, "t");
  REQUIRE(f.sections.size() == 4);  // meta, particles, pair history, neighbours
  auto message = [](std::vector<std::uint8_t> b) { return load(b); };
  CHECK(message({}).find("empty (0 bytes)") != std::string::npos);
  {
    auto b = good;
    b[1] = 'X';
    CHECK(message(b).find("wrong magic") != std::string::npos);
  }
  {
    std::string text = "LAMMPS data file via write_data\n";
    CHECK(message(std::vector<std::uint8_t>(text.begin(), text.end())).find("use read_data") !=
          std::string::npos);
  }
  {
    // Format version 3 with a valid header checksum: a file from a newer servodem.
    auto b = good;
    b[8] = 3;
    const std::uint32_t crc = io::crc32c(b.data(), 28);
    std::memcpy(b.data() + 28, &crc, 4);
    CHECK(message(b).find("format version 3 is newer") != std::string::npos);
  }
  {
    auto b = good;
    std::swap(b[12], b[15]);
    std::swap(b[13], b[14]);
    CHECK(message(b).find("other byte order") != std::string::npos);
  }
  {
    auto b = good;
    b[9] ^= 1;
    CHECK(message(b).find("header is corrupt") != std::string::npos);
  }
  for (std::size_t k = 0; k < f.sections.size(); ++k) {
    const io::InSection& sec = f.sections[k];
    auto b = good;
    b[sec.payload_offset + sec.payload_size / 2] ^= 0x01;
    const std::string m = message(b);
    CHECK(m.find(sec.label + ": the payload is corrupt (checksum mismatch") != std::string::npos);
    b = good;
    b[sec.offset + 6] ^= 0x01;  // the kind field
    CHECK(message(b).find(fmt::format("the header of section {} at byte {} is corrupt", k + 1,
                                      sec.offset)) != std::string::npos);
    // Cut at the section start: the file ends after the previous part without a trailer.
    const std::string cut = message(std::vector<std::uint8_t>(
        good.begin(), good.begin() + static_cast<std::ptrdiff_t>(sec.offset)));
    CHECK(cut.find("without its trailer") != std::string::npos);
    const std::string mid = message(std::vector<std::uint8_t>(
        good.begin(),
        good.begin() + static_cast<std::ptrdiff_t>(sec.payload_offset + sec.payload_size / 2)));
    CHECK(mid.find(sec.label + " holds") != std::string::npos);
    CHECK(mid.find("truncated") != std::string::npos);
  }
  {
    auto b = good;
    b.push_back(0);
    CHECK(message(b).find("after the trailer") != std::string::npos);
  }
}

TEST_CASE("reading missing files and directories, writing to a device or an unwritable place") {
  const std::string missing = temp_path("no_such_restart");
  try {
    io::read_restart_file(missing);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    CHECK(e.message().find("No such file or directory") != std::string::npos);
  }
  try {
    io::read_restart_file(std::filesystem::temp_directory_path().string());
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message().find("is a directory") != std::string::npos);
  }
  Scene s;
  const auto sections = io::collect_restart_state(s.sim, "t");
  if (std::filesystem::exists("/dev/full")) {
    try {
      io::write_restart_file("/dev/full", sections);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(e.message().find("No space left on device") != std::string::npos);
    }
    CHECK(std::filesystem::is_character_file("/dev/full"));  // not replaced by a renamed file
    CHECK_FALSE(std::filesystem::exists("/dev/full.tmp"));
  }
  try {
    io::write_restart_file(missing + "/sub/x.restart", sections);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.message().find("cannot create") != std::string::npos);
  }
}

TEST_CASE("a time base outside 0..step is a damaged file, not an overflow") {
  // Found by CI's restart fuzzing: atimestep = -2^63 overflowed step - atimestep.
  for (const std::int64_t atimestep :
       {std::numeric_limits<std::int64_t>::min(), std::int64_t{-1}, std::int64_t{1235}}) {
    Scene s;
    s.sim.atimestep = atimestep;
    CAPTURE(atimestep);
    CHECK(load(image_of(s.sim)).find("impossible values") != std::string::npos);
  }
  Scene ok;
  ok.sim.atimestep = ok.sim.step;
  CHECK(load(image_of(ok.sim)).empty());
}
