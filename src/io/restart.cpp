#include "io/restart.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "util/error.h"

namespace servodem::io {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(std::array<int, 3>) == 12 && sizeof(int) == 4,
              "image flags must be three int32");
static_assert(sizeof(core::ParticleId) == 8);

constexpr std::array<std::uint8_t, 8> file_magic{0x89, 'S', 'V', 'D', 'R', 'S', 'T', '\n'};
constexpr std::array<std::uint8_t, 8> end_magic{0x89, 'S', 'V', 'D', 'E', 'N', 'D', '\n'};
constexpr std::uint32_t section_magic = 0x54434553;  // "SECT" little-endian
constexpr std::uint32_t byte_order_probe = 0x01020304;
constexpr std::size_t header_size = 8 + 4 + 4 + 4;  // magic, version, probe, four sizes
constexpr std::size_t section_fixed = 4 * 5 + 8;  // magic, kind, version, 2 lengths, payload length
constexpr std::size_t trailer_size = 8 + 8 + 4;   // magic, count, crc
constexpr std::uint32_t max_name_length = 4096;

constexpr std::uint32_t meta_version = 1, particles_version = 1, pair_version = 1;

// ---- CRC-32C ------------------------------------------------------------------------------

struct CrcTables {
  std::uint32_t t[8][256];
};

constexpr CrcTables make_tables() {
  CrcTables tables{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    tables.t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i)
    for (int s = 1; s < 8; ++s)
      tables.t[s][i] = (tables.t[s - 1][i] >> 8) ^ tables.t[0][tables.t[s - 1][i] & 0xff];
  return tables;
}

constexpr CrcTables crc_tables = make_tables();

std::uint32_t crc32c_soft(const std::uint8_t* p, std::size_t n, std::uint32_t c) {
  // Slicing by 8: eight table look-ups per 8 bytes.
  while (n >= 8) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    v ^= c;
    c = crc_tables.t[7][v & 0xff] ^ crc_tables.t[6][(v >> 8) & 0xff] ^
        crc_tables.t[5][(v >> 16) & 0xff] ^ crc_tables.t[4][(v >> 24) & 0xff] ^
        crc_tables.t[3][(v >> 32) & 0xff] ^ crc_tables.t[2][(v >> 40) & 0xff] ^
        crc_tables.t[1][(v >> 48) & 0xff] ^ crc_tables.t[0][v >> 56];
    p += 8;
    n -= 8;
  }
  while (n--) c = crc_tables.t[0][(c ^ *p++) & 0xff] ^ (c >> 8);
  return c;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SERVODEM_CRC_HW 1
__attribute__((target("sse4.2"))) std::uint32_t crc32c_hw(const std::uint8_t* p, std::size_t n,
                                                          std::uint32_t c) {
  std::uint64_t c64 = c;
  while (n >= 8) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    c64 = __builtin_ia32_crc32di(c64, v);
    p += 8;
    n -= 8;
  }
  c = static_cast<std::uint32_t>(c64);
  while (n--) c = __builtin_ia32_crc32qi(c, *p++);
  return c;
}
bool have_crc_hw() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("sse4.2") != 0;
  }();
  return yes;
}
#endif

// ---- little helpers -------------------------------------------------------------------------

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + 4);
}
void put64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + 8);
}
std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

template <class T>
void get_array(core::StateReader& r, std::vector<T>& v, std::size_t n) {
  v.resize(n);
  r.get_raw(v.data(), n * sizeof(T));
}

[[noreturn]] void write_failure(const std::string& path, const std::string& why, bool in_place) {
  io_error(fmt::format("cannot write restart file '{}': {}{}", path, why,
                       in_place ? "" : fmt::format("; '{}' was left as it was", path)));
}

}  // namespace

std::uint32_t crc32c(const void* data, std::size_t n, std::uint32_t crc) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = ~crc;
#ifdef SERVODEM_CRC_HW
  if (have_crc_hw()) return ~crc32c_hw(p, n, c);
#endif
  return ~crc32c_soft(p, n, c);
}

std::string section_kind_name(std::uint32_t kind) {
  switch (static_cast<SectionKind>(kind)) {
    case SectionKind::meta:
      return "meta";
    case SectionKind::particles:
      return "particles";
    case SectionKind::pair_history:
      return "pair history";
    case SectionKind::fix_state:
      return "fix";
  }
  return fmt::format("unknown kind {}", kind);
}

// ---- writing ------------------------------------------------------------------------------

std::size_t OutSection::size() const {
  std::size_t n = payload.bytes().size() + stream_bytes;
  for (const auto& a : arrays) n += a.second;
  return n;
}

namespace {

// Buffered writes to one open file; any failure closes it, removes the temporary file and
// throws an io error that says why.
class FileSink {
 public:
  FileSink(std::string path, std::string tmp, int fd, bool in_place)
      : path_(std::move(path)), tmp_(std::move(tmp)), fd_(fd), in_place_(in_place) {
    buffer_.reserve(capacity);
  }
  ~FileSink() {
    if (fd_ >= 0) abandon();
  }
  void put(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    if (buffer_.size() + n > capacity) flush();
    if (n >= capacity) {
      raw_write(p, n);
    } else {
      buffer_.insert(buffer_.end(), p, p + n);
    }
  }
  void finish() {
    flush();
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
      fail(fmt::format("{} (while flushing to disk)", std::strerror(errno)));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
      const int err = errno;
      if (!in_place_) ::unlink(tmp_.c_str());
      write_failure(path_, fmt::format("{} (while closing)", std::strerror(err)), in_place_);
    }
  }
  std::size_t written() const { return written_ + buffer_.size(); }

 private:
  static constexpr std::size_t capacity = 1 << 20;
  void flush() {
    raw_write(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  void raw_write(const std::uint8_t* p, std::size_t n) {
    std::size_t done = 0;
    while (done < n) {
      const ssize_t k = ::write(fd_, p + done, n - done);
      if (k < 0) {
        if (errno == EINTR) continue;
        fail(fmt::format("{} (after {} bytes)", std::strerror(errno), written_));
      }
      if (k == 0) fail(fmt::format("the write stopped after {} bytes", written_));
      done += static_cast<std::size_t>(k);
      written_ += static_cast<std::size_t>(k);
    }
  }
  void abandon() {
    ::close(fd_);
    fd_ = -1;
    if (!in_place_) ::unlink(tmp_.c_str());
  }
  [[noreturn]] void fail(const std::string& why) {
    abandon();
    write_failure(path_, why, in_place_);
  }
  std::string path_, tmp_;
  int fd_;
  bool in_place_;
  std::size_t written_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

void write_restart_file(const std::string& path, const std::vector<OutSection>& sections) {
  std::vector<std::uint8_t> head;
  head.insert(head.end(), file_magic.begin(), file_magic.end());
  put32(head, restart_format_version);
  put32(head, byte_order_probe);
  head.push_back(sizeof(std::int32_t));
  head.push_back(sizeof(std::int64_t));
  head.push_back(sizeof(double));
  head.push_back(sizeof(core::ParticleId));
  put32(head, crc32c(head.data(), head.size()));

  // A device or fifo (/dev/full, /dev/null) is written in place: renaming a temporary file
  // over it would replace the device node.
  struct stat st {};
  bool in_place = false;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) write_failure(path, "it is a directory", true);
    in_place = !S_ISREG(st.st_mode);
  }
  const std::string tmp = in_place ? path : path + ".tmp";
  const int fd =
      ::open(tmp.c_str(), in_place ? (O_WRONLY | O_TRUNC) : (O_WRONLY | O_CREAT | O_TRUNC), 0644);
  if (fd < 0) {
    const int err = errno;
    write_failure(path,
                  in_place ? std::string(std::strerror(err))
                           : fmt::format("cannot create '{}': {}", tmp, std::strerror(err)),
                  in_place);
  }
  FileSink sink(path, tmp, fd, in_place);
  sink.put(head.data(), head.size());
  for (const OutSection& s : sections) {
    std::vector<std::uint8_t> f;
    put32(f, section_magic);
    put32(f, static_cast<std::uint32_t>(s.kind));
    put32(f, s.version);
    put32(f, static_cast<std::uint32_t>(s.id.size()));
    put32(f, static_cast<std::uint32_t>(s.style.size()));
    put64(f, s.size());
    f.insert(f.end(), s.id.begin(), s.id.end());
    f.insert(f.end(), s.style.begin(), s.style.end());
    put32(f, crc32c(f.data(), f.size()));
    sink.put(f.data(), f.size());
    std::uint32_t crc = 0;
    const std::size_t before = sink.written();
    const auto put = [&](const void* data, std::size_t n) {
      crc = crc32c(data, n, crc);
      sink.put(data, n);
    };
    put(s.payload.bytes().data(), s.payload.bytes().size());
    for (const auto& [data, n] : s.arrays) put(data, n);
    if (s.stream) s.stream(put);
    if (sink.written() - before != s.size())
      throw std::logic_error(fmt::format("restart section {}: wrote {} bytes, announced {}",
                                         section_kind_name(static_cast<std::uint32_t>(s.kind)),
                                         sink.written() - before, s.size()));
    sink.put(&crc, 4);
  }
  std::vector<std::uint8_t> tail(end_magic.begin(), end_magic.end());
  put64(tail, sections.size());
  put32(tail, crc32c(tail.data(), tail.size()));
  sink.put(tail.data(), tail.size());
  sink.finish();
  if (in_place) return;
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    write_failure(path, fmt::format("cannot rename '{}' to it: {}", tmp, std::strerror(err)),
                  false);
  }
  // Make the rename itself durable (best effort: not every file system allows it).
  const auto slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

std::vector<OutSection> collect_restart_state(const core::Simulation& sim,
                                              const std::string& program_version) {
  std::vector<OutSection> out;
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  {
    OutSection s{SectionKind::meta, meta_version, "", "", {}, {}, {}, 0};
    core::StateWriter& w = s.payload;
    w.put_string(program_version);
    w.put_string(sim.units);
    w.put_i64(sim.step);
    w.put_double(sim.atime);
    w.put_i64(sim.atimestep);
    w.put_double(sim.dt);
    w.put_bool(sim.dt_set);
    w.put_i32(sim.ntypes);
    w.put_vec3(sim.box.lo);
    w.put_vec3(sim.box.hi);
    w.put_vec3(sim.box.initial_lo);
    w.put_vec3(sim.box.initial_hi);
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side)
        w.put_u8(static_cast<std::uint8_t>(
            sim.box.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)]));
    w.put_u64(sim.groups.names().size());
    for (const auto& g : sim.groups.names()) w.put_string(g);
    w.put_bool(sim.forces_current);
    w.put_bool(sim.newton_pair);
    w.put_bool(sim.ghost_velocities);
    w.put_i32(sim.neighbor.settings.sort_every);
    w.put_i64(sim.lost_particles);
    w.put_i64(static_cast<std::int64_t>(n));
    w.put_u64(sim.fixes.size());
    for (const auto& f : sim.fixes) {
      w.put_string(f->id);
      w.put_string(f->style);
    }
    w.put_string(sim.pair ? sim.pair->style : std::string());
    w.put_i32(sim.pair_contacts.history_size);
    out.push_back(std::move(s));
  }
  {
    OutSection s{SectionKind::particles, particles_version, "", "", {}, {}, {}, 0};
    s.payload.put_u64(n);
    const auto array = [&](const auto& v) { s.arrays.emplace_back(v.data(), n * sizeof(v[0])); };
    array(p.id);
    array(p.type);
    array(p.mask);
    array(p.x);
    array(p.v);
    array(p.omega);
    array(p.f);
    array(p.torque);
    array(p.radius);
    array(p.density);
    array(p.mass);
    array(p.image);
    out.push_back(std::move(s));
  }
  {
    // Live entries only, in table order (owner ascending, partner ascending): per contact
    // the two particle ids, then the history values. Streamed: no copy of the table.
    const core::ContactTable& t = sim.pair_contacts;
    const int hs = t.history_size;
    // Table indices are local indices at the last neighbour build.
    const std::vector<core::ParticleId>& at_build =
        sim.neighbor.ids_at_build.empty() ? p.id : sim.neighbor.ids_at_build;
    const bool usable = hs > 0 && t.history.size() == t.entries() * static_cast<std::size_t>(hs);
    const bool same_order =
        at_build.size() == n && std::equal(at_build.begin(), at_build.end(), p.id.begin());
    const auto for_each_live = [&t, &at_build, &p, usable, same_order](auto&& f) {
      if (!usable) return;
      const std::size_t nb = at_build.size();
      for (std::size_t r = 0; r < t.rows(); ++r) {
        const std::uint32_t owner = t.owner_of_row(r);
        if (owner >= nb) continue;
        for (std::size_t k = t.offsets[r]; k < t.offsets[r + 1]; ++k) {
          if (!t.live(k) || t.partners[k] >= nb) continue;
          // Skip particles removed since the build.
          if (!same_order &&
              (p.index_of(at_build[owner]) < 0 || p.index_of(at_build[t.partners[k]]) < 0))
            continue;
          f(at_build[owner], at_build[t.partners[k]], k);
        }
      }
    };
    std::size_t count = 0;
    for_each_live([&count](core::ParticleId, core::ParticleId, std::size_t) { ++count; });
    OutSection s{SectionKind::pair_history, pair_version, "", "", {}, {}, {}, 0};
    s.payload.put_i32(hs);
    s.payload.put_u64(count);
    const std::size_t hbytes = sizeof(double) * static_cast<std::size_t>(hs);
    s.stream_bytes = count * (2 * sizeof(core::ParticleId) + hbytes);
    s.stream = [for_each_live, &t, hbytes, hs](const ByteSink& sink) {
      for_each_live([&](core::ParticleId a, core::ParticleId b, std::size_t k) {
        const core::ParticleId ids[2] = {a, b};
        sink(ids, sizeof ids);
        sink(t.history.data() + k * static_cast<std::size_t>(hs), hbytes);
      });
    };
    out.push_back(std::move(s));
  }
  for (const auto& f : sim.fixes) {
    if (!f->has_restart_state()) continue;
    OutSection s{SectionKind::fix_state,
                 static_cast<std::uint32_t>(f->restart_version()),
                 f->id,
                 f->style,
                 {},
                 {},
                 {},
                 0};
    f->write_restart(s.payload);
    out.push_back(std::move(s));
  }
  return out;
}

// ---- reading ------------------------------------------------------------------------------

core::StateReader RestartFile::reader(const InSection& s) const {
  return core::StateReader(data + s.payload_offset, s.payload_size,
                           fmt::format("restart file '{}', {}", path, s.label));
}

const InSection* RestartFile::find(SectionKind kind) const {
  for (const InSection& s : sections)
    if (s.kind == static_cast<std::uint32_t>(kind)) return &s;
  return nullptr;
}

RestartFile read_restart_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    io_error(fmt::format("cannot open restart file '{}': {}", path, std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    io_error(fmt::format("cannot read restart file '{}': {}", path, std::strerror(err)));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    io_error(fmt::format("restart file '{}' is a directory, not a file", path));
  }
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    // Mapped, not read: the pages come from the page cache without a copy.
    const auto size = static_cast<std::size_t>(st.st_size);
    void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (m == MAP_FAILED)
      io_error(fmt::format("cannot read restart file '{}': {}", path, std::strerror(errno)));
    std::shared_ptr<const void> storage(
        m, [size](const void* q) { ::munmap(const_cast<void*>(q), size); });
    return parse_restart_image(static_cast<const std::uint8_t*>(m), size, std::move(storage), path);
  }
  std::vector<std::uint8_t> bytes(S_ISREG(st.st_mode) ? 0 : 1 << 16);
  std::size_t got = 0;
  for (;;) {
    if (got == bytes.size()) bytes.resize(std::max<std::size_t>(4096, 2 * bytes.size()));
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      io_error(fmt::format("cannot read restart file '{}': {}", path, std::strerror(err)));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return parse_restart_bytes(std::move(bytes), path);
}

RestartFile parse_restart_bytes(std::vector<std::uint8_t> bytes, const std::string& path) {
  auto owned = std::make_shared<std::vector<std::uint8_t>>(std::move(bytes));
  const std::uint8_t* data = owned->data();
  const std::size_t size = owned->size();
  return parse_restart_image(data, size, std::move(owned), path);
}

RestartFile parse_restart_image(const std::uint8_t* data, std::size_t size,
                                std::shared_ptr<const void> storage, const std::string& path) {
  RestartFile file;
  file.path = path;
  file.data = data;
  file.size = size;
  file.storage = std::move(storage);
  const std::uint8_t* b = data;
  const auto fail = [&](const std::string& what) {
    io_error(fmt::format("restart file '{}': {}", path, what));
  };

  if (size == 0)
    fail("the file is empty (0 bytes); it was never written completely or is not a restart file");
  if (size < file_magic.size() || !std::equal(file_magic.begin(), file_magic.end(), b)) {
    const std::string start(reinterpret_cast<const char*>(b), std::min<std::size_t>(size, 16));
    if (start.rfind("LAMMPS", 0) == 0)
      fail(
          "this is a text file starting with 'LAMMPS' (a data file? use read_data), not a servodem "
          "restart file");
    if (size >= 8 && std::equal(file_magic.begin(), file_magic.begin() + 4, b))
      fail("wrong magic bytes at the start (corrupt file or another program's restart format)");
    fail(
        "not a servodem restart file (wrong magic bytes at the start; LIGGGHTS/LAMMPS restart "
        "files cannot be read "
        "here: convert the state with write_data in LIGGGHTS and read_data here)");
  }
  if (size < header_size + 4)
    fail(fmt::format("the file ends inside its header ({} bytes): truncated", size));
  const std::uint32_t probe = get32(b + 12);
  if (probe != byte_order_probe) {
    if (probe == 0x04030201u)
      fail(
          "the file was written on a machine with the other byte order; servodem reads only its "
          "own byte order");
    fail(fmt::format("the header is corrupt (byte-order probe 0x{:08x})", probe));
  }
  if (get32(b + header_size) != crc32c(b, header_size))
    fail("the header is corrupt (checksum mismatch)");
  file.format_version = get32(b + 8);
  if (file.format_version == 0) fail("the header is corrupt (format version 0)");
  if (file.format_version > restart_format_version)
    fail(fmt::format(
        "format version {} is newer than this servodem reads (up to {}); use a newer servodem",
        file.format_version, restart_format_version));
  if (b[16] != 4 || b[17] != 8 || b[18] != 8 || b[19] != 8)
    fail(
        fmt::format("written with integer/real sizes {}/{}/{}/{} bytes (int32/int64/double/id), "
                    "this machine uses "
                    "4/8/8/8",
                    b[16], b[17], b[18], b[19]));

  std::size_t pos = header_size + 4;
  for (;;) {
    const std::size_t number = file.sections.size() + 1;
    const std::string after = file.sections.empty()
                                  ? std::string("after the header")
                                  : fmt::format("after {}", file.sections.back().label);
    if (pos == size)
      fail(fmt::format("the file ends {} without its trailer (byte {}): truncated", after, pos));
    if (size - pos >= 4 && get32(b + pos) == section_magic) {
      if (size - pos < section_fixed + 4)
        fail(fmt::format("the file ends inside the header of section {} at byte {}: truncated",
                         number, pos));
      InSection s;
      s.offset = pos;
      s.kind = get32(b + pos + 4);
      s.version = get32(b + pos + 8);
      const std::uint32_t id_len = get32(b + pos + 12), style_len = get32(b + pos + 16);
      const std::uint64_t payload = get64(b + pos + 20);
      if (id_len > max_name_length || style_len > max_name_length)
        fail(fmt::format("the header of section {} at byte {} is corrupt (name lengths {} and {})",
                         number, pos, id_len, style_len));
      const std::size_t head_end = pos + section_fixed + id_len + style_len;
      if (head_end + 4 > size)
        fail(fmt::format("the file ends inside the header of section {} at byte {}: truncated",
                         number, pos));
      if (get32(b + head_end) != crc32c(b + pos, head_end - pos))
        fail(fmt::format("the header of section {} at byte {} is corrupt (checksum mismatch)",
                         number, pos));
      s.id.assign(reinterpret_cast<const char*>(b + pos + section_fixed), id_len);
      s.style.assign(reinterpret_cast<const char*>(b + pos + section_fixed + id_len), style_len);
      s.label = s.kind == static_cast<std::uint32_t>(SectionKind::fix_state)
                    ? fmt::format("section {} (fix {} {})", number, s.id, s.style)
                    : fmt::format("section {} ({})", number, section_kind_name(s.kind));
      s.payload_offset = head_end + 4;
      s.payload_size = payload;
      if (payload > size - s.payload_offset || size - s.payload_offset - payload < 4)
        fail(fmt::format(
            "{} holds {} payload bytes but the file ends {} bytes after its header: truncated",
            s.label, payload, size - s.payload_offset));
      const std::size_t end = s.payload_offset + payload;
      if (get32(b + end) != crc32c(b + s.payload_offset, payload))
        fail(fmt::format("{}: the payload is corrupt (checksum mismatch over {} bytes at byte {})",
                         s.label, payload, s.payload_offset));
      file.sections.push_back(std::move(s));
      pos = end + 4;
      continue;
    }
    if (size - pos >= end_magic.size() && std::equal(end_magic.begin(), end_magic.end(), b + pos)) {
      if (size - pos < trailer_size)
        fail(fmt::format("the file ends inside its trailer at byte {}: truncated", pos));
      if (get32(b + pos + 16) != crc32c(b + pos, 16))
        fail(fmt::format("the trailer at byte {} is corrupt (checksum mismatch)", pos));
      const std::uint64_t count = get64(b + pos + 8);
      if (count != file.sections.size())
        fail(fmt::format("the trailer counts {} section(s) but the file holds {}", count,
                         file.sections.size()));
      if (pos + trailer_size != size)
        fail(fmt::format("{} unexpected byte(s) after the trailer", size - pos - trailer_size));
      break;
    }
    if (size - pos < 4 ||
        (size - pos < end_magic.size() && std::equal(b + pos, b + size, end_magic.begin())))
      fail(fmt::format("the file ends {} at byte {} without a complete trailer: truncated", after,
                       pos));
    fail(fmt::format("neither a section nor the trailer at byte {} ({}): the file is corrupt", pos,
                     after));
  }
  return file;
}

namespace {

void check_version(const RestartFile& file, const InSection& s, std::uint32_t newest) {
  if (s.version == 0 || s.version > newest)
    io_error(fmt::format(
        "restart file '{}', {}: section version {} is {} (this servodem reads 1 to {})", file.path,
        s.label, s.version, s.version == 0 ? "invalid" : "newer than this servodem reads", newest));
}

const InSection& required(const RestartFile& file, SectionKind kind) {
  const InSection* s = file.find(kind);
  if (!s)
    io_error(fmt::format("restart file '{}' has no {} section", file.path,
                         section_kind_name(static_cast<std::uint32_t>(kind))));
  return *s;
}

void expect_consumed(const core::StateReader& r) {
  if (r.remaining() != 0)
    io_error(fmt::format("{}: {} byte(s) left over after the last field (corrupt section)",
                         r.what(), r.remaining()));
}

struct MetaFields {
  RestartMeta meta;
  std::string units;
  std::int64_t step = 0, atimestep = 0, lost = 0;
  double atime = 0, dt = 0;
  bool dt_set = false, forces_current = false, newton_pair = true, ghost_velocities = false;
  int ntypes = 0, sort_every = 1000, pair_history_size = 0;
  core::Box box;
  std::vector<std::string> groups;
};

MetaFields read_meta(const RestartFile& file) {
  const InSection& s = required(file, SectionKind::meta);
  check_version(file, s, meta_version);
  core::StateReader r = file.reader(s);
  MetaFields m;
  m.meta.program_version = r.get_string();
  m.units = r.get_string();
  m.step = r.get_i64();
  m.atime = r.get_double();
  m.atimestep = r.get_i64();
  m.dt = r.get_double();
  m.dt_set = r.get_bool();
  m.ntypes = r.get_i32();
  m.box.lo = r.get_vec3();
  m.box.hi = r.get_vec3();
  m.box.initial_lo = r.get_vec3();
  m.box.initial_hi = r.get_vec3();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      const char c = static_cast<char>(r.get_u8());
      if (c != 'p' && c != 'f' && c != 's' && c != 'm')
        io_error(fmt::format("{}: unknown boundary style code {}", r.what(), int(c)));
      m.box.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)] =
          static_cast<core::BoundaryStyle>(c);
    }
  m.box.defined = true;
  const std::uint64_t ngroups = r.get_count(8);
  if (ngroups < 1 || ngroups > 32)
    io_error(fmt::format("{}: {} groups (1 to 32 expected)", r.what(), ngroups));
  for (std::uint64_t k = 0; k < ngroups; ++k) m.groups.push_back(r.get_string());
  m.forces_current = r.get_bool();
  m.newton_pair = r.get_bool();
  m.ghost_velocities = r.get_bool();
  m.sort_every = r.get_i32();
  m.lost = r.get_i64();
  m.meta.particles = r.get_i64();
  const std::uint64_t nfix = r.get_count(16);
  for (std::uint64_t k = 0; k < nfix; ++k) {
    std::string id = r.get_string();
    std::string style = r.get_string();
    m.meta.fixes.emplace_back(std::move(id), std::move(style));
  }
  m.meta.pair_style = r.get_string();
  m.pair_history_size = r.get_i32();
  expect_consumed(r);
  if (m.ntypes < 1) io_error(fmt::format("{}: {} atom types", r.what(), m.ntypes));
  // The time base (the step dt last changed at) lies in 0..step: time = atime + (step -
  // atimestep)·dt must not overflow.
  if (!(m.dt > 0) || m.step < 0 || m.atimestep < 0 || m.atimestep > m.step ||
      m.meta.particles < 0 || m.sort_every < 0 || m.pair_history_size < 0)
    io_error(fmt::format("{}: impossible values (dt {}, step {}, {} particles)", r.what(), m.dt,
                         m.step, m.meta.particles));
  if (m.groups[0] != "all")
    io_error(fmt::format("{}: the first group is '{}', not 'all'", r.what(), m.groups[0]));
  // The neighbour grid and the meshes divide by the box: it must be finite and not empty.
  if (!std::isfinite(m.dt) || !std::isfinite(m.atime))
    io_error(fmt::format("{}: non-finite time step {} or time {}", r.what(), m.dt, m.atime));
  for (int d = 0; d < 3; ++d) {
    const double v[4] = {m.box.lo[d], m.box.hi[d], m.box.initial_lo[d], m.box.initial_hi[d]};
    if (!std::all_of(v, v + 4, [](double x) { return std::isfinite(x) && std::fabs(x) < 1e200; }) ||
        !(m.box.lo[d] < m.box.hi[d]))
      io_error(fmt::format("{}: impossible box {} to {} in {}", r.what(), m.box.lo[d], m.box.hi[d],
                           char('x' + d)));
  }
  return m;
}

}  // namespace

RestartMeta restore_meta(core::Simulation& sim, const RestartFile& file) {
  MetaFields m = read_meta(file);
  const auto& existing = sim.groups.names();
  for (std::size_t k = 0; k < existing.size(); ++k)
    if (k >= m.groups.size() || existing[k] != m.groups[k])
      setup_error(fmt::format(
          "read_restart: group '{}' was defined before read_restart and the file's groups differ; "
          "define groups after read_restart",
          existing[k]));
  sim.units = m.units;
  sim.step = m.step;
  sim.atime = m.atime;
  sim.atimestep = m.atimestep;
  sim.dt = m.dt;
  sim.dt_set = m.dt_set;
  sim.ntypes = m.ntypes;
  sim.box = m.box;
  for (std::size_t k = existing.size(); k < m.groups.size(); ++k)
    sim.groups.restore_slot(m.groups[k]);  // bit k as in the file (free bits included)
  sim.forces_current = m.forces_current;
  sim.newton_pair = m.newton_pair;
  sim.ghost_velocities = m.ghost_velocities;
  sim.neighbor.settings.sort_every = m.sort_every;
  sim.lost_particles = m.lost;
  return m.meta;
}

void restore_particles(core::Simulation& sim, const RestartFile& file, const RestartMeta& meta) {
  const InSection& s = required(file, SectionKind::particles);
  check_version(file, s, particles_version);
  core::StateReader r = file.reader(s);
  constexpr std::size_t per_particle = 8 + 4 + 4 + 5 * 24 + 3 * 8 + 12;
  const std::uint64_t n = r.get_count(per_particle);
  if (static_cast<std::int64_t>(n) != meta.particles)
    io_error(fmt::format("{}: holds {} particles but the meta section counts {}", r.what(), n,
                         meta.particles));
  if (r.remaining() != n * per_particle)
    io_error(fmt::format("{}: {} bytes for {} particles, expected {}", r.what(), r.remaining(), n,
                         n * per_particle));
  core::Particles& p = sim.particles;
  if (!p.empty()) setup_error("read_restart: particles exist already");
  get_array(r, p.id, n);
  get_array(r, p.type, n);
  get_array(r, p.mask, n);
  get_array(r, p.x, n);
  get_array(r, p.v, n);
  get_array(r, p.omega, n);
  get_array(r, p.f, n);
  get_array(r, p.torque, n);
  get_array(r, p.radius, n);
  get_array(r, p.density, n);
  get_array(r, p.mass, n);
  get_array(r, p.image, n);
  core::ParticleId max_id = 0;
  // Sparse ids go to a hash map, so any id a data file may carry is accepted (memory stays
  // bounded by the particle count).
  const core::ParticleId id_limit = core::kMaxParticleId;
  const auto finite = [](const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (p.id[i] < 1 || p.id[i] > id_limit)
      io_error(fmt::format("{}: particle {} has an impossible id {} (1 to {} for {} particles)",
                           r.what(), i, p.id[i], id_limit, n));
    if (!finite(p.x[i]) || !finite(p.v[i]) || !finite(p.omega[i]) || !finite(p.f[i]) ||
        !finite(p.torque[i]) || !(p.radius[i] > 0) || !std::isfinite(p.radius[i]) ||
        !(p.density[i] > 0) || !std::isfinite(p.density[i]) || !(p.mass[i] > 0) ||
        !std::isfinite(p.mass[i]))
      io_error(fmt::format("{}: particle id {} has a non-finite or impossible value", r.what(),
                           p.id[i]));
    if (p.type[i] < 1 || p.type[i] > sim.ntypes)
      io_error(fmt::format("{}: particle id {} has type {} outside 1..{}", r.what(), p.id[i],
                           p.type[i], sim.ntypes));
    max_id = std::max(max_id, p.id[i]);
  }
  p.rebuild_map();
  p.note_id(max_id);
  for (std::size_t i = 0; i < n; ++i)
    if (p.index_of(p.id[i]) != static_cast<std::int64_t>(i))
      io_error(fmt::format("{}: particle id {} appears twice", r.what(), p.id[i]));
  // The history tables below and in the wall fixes are in this local order; the first
  // neighbour build maps them through these ids.
  sim.neighbor.ids_at_build = p.id;
  sim.neighbor.x_at_build = p.x;
  sim.request_rebuild();
}

std::size_t restore_pair_history(core::Simulation& sim, const RestartFile& file) {
  const InSection* s = file.find(SectionKind::pair_history);
  core::ContactTable& t = sim.pair_contacts;
  sim.previous_pair_contacts.clear();
  t.clear();
  t.dense = true;
  t.history_size = 0;
  if (!s) return 0;
  check_version(file, *s, pair_version);
  core::StateReader r = file.reader(*s);
  const int hs = r.get_i32();
  if (hs < 0 || hs > 64) io_error(fmt::format("{}: history size {}", r.what(), hs));
  const std::size_t hsz = static_cast<std::size_t>(hs);
  const std::size_t entry_bytes = 2 * sizeof(core::ParticleId) + sizeof(double) * hsz;
  const std::uint64_t m = r.get_count(entry_bytes);
  if (r.remaining() != m * entry_bytes)
    io_error(fmt::format("{}: {} bytes for {} contacts", r.what(), r.remaining(), m));
  const std::uint8_t* entries = file.data + s->payload_offset + (s->payload_size - r.remaining());
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  const auto ids_of = [&](std::size_t k, std::int64_t& a, std::int64_t& b) {
    core::ParticleId id[2];
    std::memcpy(id, entries + k * entry_bytes, sizeof id);
    a = p.index_of(id[0]);
    b = p.index_of(id[1]);
    if (a < 0 || b < 0 || a == b)
      io_error(fmt::format(
          "{}: contact {} joins particle ids {} and {}, which are not two stored particles",
          r.what(), k, id[0], id[1]));
  };
  // Bytes, not a double*: an entry need not be 8-byte aligned in the file (memcpy it out).
  const auto history_of = [&](std::size_t k) {
    return entries + k * entry_bytes + 2 * sizeof(core::ParticleId);
  };
  t.history_size = hs;
  t.offsets.assign(n + 1, 0);
  t.partners.resize(m);
  t.history.resize(m * hsz);
  // Written from a table in the stored particle order, the entries come sorted: place them
  // as they are. Anything else (a hand-made file) is sorted first.
  bool sorted = true;
  std::int64_t last_a = -1, last_b = -1;
  for (std::size_t k = 0; k < m && sorted; ++k) {
    std::int64_t a, b;
    ids_of(k, a, b);
    sorted = a < b && (a > last_a || (a == last_a && b > last_b));
    last_a = a;
    last_b = b;
    if (!sorted) break;
    ++t.offsets[static_cast<std::size_t>(a) + 1];
    t.partners[k] = static_cast<std::uint32_t>(b);
    std::memcpy(t.history.data() + k * hsz, history_of(k), sizeof(double) * hsz);
  }
  if (!sorted) {
    struct Entry {
      std::uint32_t a, b;
      std::size_t k;
      bool negate;
    };
    std::vector<Entry> list;
    list.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      std::int64_t a, b;
      ids_of(k, a, b);
      const bool negate = b < a;
      if (negate) std::swap(a, b);
      list.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), k, negate});
    }
    std::sort(list.begin(), list.end(),
              [](const Entry& x, const Entry& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    t.offsets.assign(n + 1, 0);
    for (std::size_t e = 0; e < list.size(); ++e) {
      if (e > 0 && list[e].a == list[e - 1].a && list[e].b == list[e - 1].b)
        io_error(fmt::format("{}: the contact of particle ids {} and {} appears twice", r.what(),
                             p.id[list[e].a], p.id[list[e].b]));
      ++t.offsets[list[e].a + 1];
      t.partners[e] = list[e].b;
      // The file's bytes need not be 8-byte aligned: copy, then negate in place.
      double* h = t.history.data() + e * hsz;
      std::memcpy(h, history_of(list[e].k), sizeof(double) * hsz);
      if (list[e].negate)
        for (std::size_t c = 0; c < hsz; ++c) h[c] = -h[c];
    }
  }
  for (std::size_t i = 0; i < n; ++i) t.offsets[i + 1] += t.offsets[i];
  return m;
}

std::string describe_restart(const RestartFile& file) {
  MetaFields m = read_meta(file);
  std::string out = fmt::format("restart file   {} ({} bytes, format version {})\n", file.path,
                                file.size, file.format_version);
  out += fmt::format("written by     {}\n", m.meta.program_version);
  out += fmt::format("units          {}\n", m.units);
  out += fmt::format("step           {}\n", m.step);
  out += fmt::format("time           {} (time {} at step {}, dt {})\n",
                     m.atime + static_cast<double>(m.step - m.atimestep) * m.dt, m.atime,
                     m.atimestep, m.dt);
  std::string boundary;
  for (int d = 0; d < 3; ++d) {
    if (d) boundary += ' ';
    boundary += static_cast<char>(m.box.boundary[static_cast<std::size_t>(d)][0]);
    boundary += static_cast<char>(m.box.boundary[static_cast<std::size_t>(d)][1]);
  }
  out += fmt::format("box            ({} {} {}) to ({} {} {}), boundary {}\n", m.box.lo.x,
                     m.box.lo.y, m.box.lo.z, m.box.hi.x, m.box.hi.y, m.box.hi.z, boundary);
  out += fmt::format("atom types     {}\n", m.ntypes);
  out += fmt::format("particles      {}\n", m.meta.particles);
  std::string groups;
  for (const auto& g : m.groups) groups += (groups.empty() ? "" : " ") + (g.empty() ? "(free)" : g);
  out += fmt::format("groups         {}\n", groups);
  std::string fixes;
  for (const auto& [id, style] : m.meta.fixes)
    fixes += fmt::format("{}{} {}", fixes.empty() ? "" : ", ", id, style);
  out += fmt::format("fixes          {}\n", fixes.empty() ? "(none)" : fixes);
  out +=
      fmt::format("pair style     {}\n", m.meta.pair_style.empty() ? "(none)" : m.meta.pair_style);
  out += fmt::format("forces stored  {}\n",
                     m.forces_current ? "yes (the next run continues exactly)" : "no");
  if (const InSection* s = file.find(SectionKind::pair_history); s && s->version <= pair_version) {
    core::StateReader r = file.reader(*s);
    const int hs = r.get_i32();
    const std::uint64_t count = r.get_u64();
    out += fmt::format("pair contacts  {} live, {} history value(s) each\n", count, hs);
  }
  out += "sections\n";
  out += fmt::format("  {:>3}  {:<14} {:>7}  {:>12}  {:>12}  {}\n", "#", "kind", "version",
                     "offset", "bytes", "id / style");
  for (std::size_t k = 0; k < file.sections.size(); ++k) {
    const InSection& s = file.sections[k];
    out += fmt::format("  {:>3}  {:<14} {:>7}  {:>12}  {:>12}  {}\n", k + 1,
                       section_kind_name(s.kind), s.version, s.offset, s.payload_size,
                       s.id.empty() ? std::string("-") : s.id + " " + s.style);
  }
  return out;
}

}  // namespace servodem::io
