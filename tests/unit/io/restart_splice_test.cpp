// Restart files tie their sections together (issue 19, format version 2): a section taken
// from another file, even one written by the same run with every checksum of its own intact,
// is refused; so is a file whose section table was changed, and a fix whose listed state
// section is missing. Version 1 files (the fuzz corpus) are still read.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/restart.h"
#include "restart_image.h"
#include "util/error.h"

namespace {

using namespace servodem;

// A fix with a state of one number, as the servo keeps its controller.
class StateFix : public core::Fix {
 public:
  explicit StateFix(double v) : core::Fix("servo", "test/state", 1), value(v) {}
  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& w) const override { w.put_double(value); }
  double value;
};

struct Scene {
  Console console;
  core::Simulation sim{console};
  explicit Scene(double state) {
    console.set_screen(nullptr);
    sim.box.defined = true;
    sim.box.lo = {-1, -1, 0};
    sim.box.hi = {1, 1, 2};
    sim.box.initial_lo = sim.box.lo;
    sim.box.initial_hi = sim.box.hi;
    sim.ntypes = 1;
    sim.step = 100;
    sim.dt = 1e-5;
    for (int k = 0; k < 3; ++k) sim.particles.add(1 + k, 1, Vec3{0.1 * k, 0, 0.5}, 0.01, 2500);
    sim.neighbor.ids_at_build = sim.particles.id;
    sim.fixes.push_back(std::make_unique<StateFix>(state));
  }
};

using testing::image_of;

// The io error of reading and restoring `bytes`, or "".
std::string load(const std::vector<std::uint8_t>& bytes) {
  try {
    const io::RestartFile f = io::parse_restart_bytes(bytes, "x.rst");
    Console console;
    console.set_screen(nullptr);
    core::Simulation sim(console);
    const io::RestartMeta meta = io::restore_meta(sim, f);
    io::restore_particles(sim, f, meta);
    (void)io::describe_restart(f);
    return "";
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::io);
    return e.message();
  }
}

// Byte range [begin, end) of each section (header to payload checksum) and of the trailer.
struct Layout {
  std::vector<std::pair<std::size_t, std::size_t>> sections;
  std::size_t trailer = 0;
  std::size_t fix = 0;  ///< index of the (one) fix state section
};
Layout layout_of(const std::vector<std::uint8_t>& bytes) {
  const io::RestartFile f = io::parse_restart_bytes(bytes, "x.rst");
  Layout l;
  for (const io::InSection& s : f.sections) {
    if (s.kind == static_cast<std::uint32_t>(io::SectionKind::fix_state)) l.fix = l.sections.size();
    l.sections.emplace_back(s.offset, s.payload_offset + s.payload_size + 4);
  }
  l.trailer = l.sections.back().second;
  return l;
}

std::uint32_t get32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}

// Removes section `k` and repairs the trailer's count and checksum; with `table`, the
// section-table checksum too (what a careful forger would do).
std::vector<std::uint8_t> without_section(const std::vector<std::uint8_t>& good, std::size_t k,
                                          bool table) {
  const Layout l = layout_of(good);
  std::vector<std::uint8_t> b(good.begin(), good.begin() + static_cast<long>(l.sections[k].first));
  b.insert(b.end(), good.begin() + static_cast<long>(l.sections[k].second), good.end());
  const std::size_t t = l.trailer - (l.sections[k].second - l.sections[k].first);
  std::uint64_t count;
  std::memcpy(&count, b.data() + t + 8, 8);
  --count;
  std::memcpy(b.data() + t + 8, &count, 8);
  if (table) {
    std::uint32_t crc = 0;
    for (std::size_t j = 0; j < l.sections.size(); ++j) {
      if (j == k) continue;
      const io::RestartFile f = io::parse_restart_bytes(good, "x.rst");
      const io::InSection& s = f.sections[j];
      const std::uint32_t head = get32(good, s.payload_offset - 4);
      const std::uint32_t body = get32(good, s.payload_offset + s.payload_size);
      crc = io::crc32c(&head, 4, crc);
      crc = io::crc32c(&body, 4, crc);
    }
    put32(b, t + 16, crc);
  }
  put32(b, t + 20, io::crc32c(b.data() + t, 20));
  return b;
}

}  // namespace

TEST_CASE("a section from another file of the same run is refused") {
  Scene a(1.0), b(2.0);  // the same run at two moments: the servo state differs
  const auto image_a = image_of(a.sim), image_b = image_of(b.sim);
  REQUIRE(load(image_a).empty());
  const Layout la = layout_of(image_a), lb = layout_of(image_b);
  REQUIRE(la.sections.size() == lb.sections.size());
  const std::size_t fix = la.fix;
  REQUIRE(la.sections[fix].second - la.sections[fix].first ==
          lb.sections[fix].second - lb.sections[fix].first);
  auto spliced = image_a;
  std::copy(image_b.begin() + static_cast<long>(lb.sections[fix].first),
            image_b.begin() + static_cast<long>(lb.sections[fix].second),
            spliced.begin() + static_cast<long>(la.sections[fix].first));
  const std::string m = load(spliced);
  CAPTURE(m);
  CHECK(m.find("section 4 (fix servo test/state)") != std::string::npos);
  CHECK(m.find("belongs to another restart file") != std::string::npos);
}

TEST_CASE("a removed section is found by the trailer, and a listed fix state by the meta") {
  Scene a(1.0);
  const auto good = image_of(a.sim);
  const std::size_t fix = layout_of(good).fix;
  const std::string table = load(without_section(good, fix, false));
  CAPTURE(table);
  CHECK(table.find("the sections do not belong together") != std::string::npos);
  // With the table checksum repaired as well, the fix list still names the missing state.
  const std::string listed = load(without_section(good, fix, true));
  CAPTURE(listed);
  CHECK(listed.find("fix servo (test/state) wrote its state, but the file has no section for it") !=
        std::string::npos);
}

TEST_CASE("files of format version 1 are read as before") {
  const std::string corpus = std::string(SERVODEM_SOURCE_DIR) + "/tests/fuzz/corpus/restart/";
  for (const char* name : {"bare.rst", "servo-5.rst", "servo-10.rst"}) {
    CAPTURE(name);
    const io::RestartFile f = io::read_restart_file(corpus + name);
    CHECK(f.format_version == 1);
    CHECK(f.file_id == 0);
    Console console;
    console.set_screen(nullptr);
    core::Simulation sim(console);
    const io::RestartMeta meta = io::restore_meta(sim, f);
    io::restore_particles(sim, f, meta);
    CHECK(io::describe_restart(f).find("format version 1") != std::string::npos);
  }
}
