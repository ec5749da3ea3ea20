// Restart files, part 1: the container (header, section framing, CRC-32C, trailer), its
// atomic write and its verifying read. What the sections hold is restart_state.cpp.

#include "io/restart_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>

#include "core/particles.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace servodem::io {

namespace {

static_assert(sizeof(core::ParticleId) == 8);

constexpr std::array<std::uint8_t, 8> file_magic{0x89, 'S', 'V', 'D', 'R', 'S', 'T', '\n'};
constexpr std::array<std::uint8_t, 8> end_magic{0x89, 'S', 'V', 'D', 'E', 'N', 'D', '\n'};
constexpr std::uint32_t section_magic = 0x54434553;  // "SECT" little-endian
constexpr std::uint32_t byte_order_probe = 0x01020304;
// Version 1 sizes; version 2 adds the file identity to the header and to every section header,
// and the checksum of the section table to the trailer.
constexpr std::size_t header_size_v1 = 8 + 4 + 4 + 4;  // magic, version, probe, four sizes
constexpr std::size_t section_fixed_v1 = 4 * 5 + 8;    // magic, kind, version, 2 lengths, payload
constexpr std::size_t trailer_size_v1 = 8 + 8 + 4;     // magic, count, crc
constexpr std::size_t header_size(std::uint32_t v) { return header_size_v1 + (v >= 2 ? 8 : 0); }
constexpr std::size_t section_fixed(std::uint32_t v) { return section_fixed_v1 + (v >= 2 ? 8 : 0); }
constexpr std::size_t trailer_size(std::uint32_t v) { return trailer_size_v1 + (v >= 2 ? 4 : 0); }
constexpr std::uint32_t max_name_length = 4096;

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

// 64 random bits (never 0), different for every file written.
std::uint64_t new_file_id() {
  static std::mt19937_64 engine = [] {
    std::random_device device;
    std::seed_seq seed{
        device(),
        device(),
        device(),
        device(),
        static_cast<unsigned>(::getpid()),
        static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count())};
    return std::mt19937_64(seed);
  }();
  std::uint64_t id = 0;
  while (id == 0) id = engine();
  return id;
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
    case SectionKind::neighbor_state:
      return "neighbours";
  }
  return fmt::format("unknown kind {}", kind);
}

// ---- writing ------------------------------------------------------------------------------

std::size_t OutSection::size() const {
  std::size_t n = payload.bytes().size() + stream_bytes;
  for (const auto& a : arrays) n += a.second;
  return n;
}

void write_restart_file(const std::string& path, const std::vector<OutSection>& sections) {
  std::vector<std::uint8_t> head;
  head.insert(head.end(), file_magic.begin(), file_magic.end());
  put32(head, restart_format_version);
  put32(head, byte_order_probe);
  head.push_back(sizeof(std::int32_t));
  head.push_back(sizeof(std::int64_t));
  head.push_back(sizeof(double));
  head.push_back(sizeof(core::ParticleId));
  // Every section carries this file's identity, so a section copied from another file (even one
  // of the same run, whose own checksums are valid) is refused.
  const std::uint64_t file_id = new_file_id();
  put64(head, file_id);
  put32(head, crc32c(head.data(), head.size()));
  // The trailer's checksum over every section's two checksums ties the set together: a section
  // removed, added or swapped is found even if each one is intact.
  std::uint32_t table_crc = 0;

  AtomicFile sink(path, "restart file");
  sink.write(head.data(), head.size());
  for (const OutSection& s : sections) {
    std::vector<std::uint8_t> f;
    put32(f, section_magic);
    put32(f, static_cast<std::uint32_t>(s.kind));
    put32(f, s.version);
    put32(f, static_cast<std::uint32_t>(s.id.size()));
    put32(f, static_cast<std::uint32_t>(s.style.size()));
    put64(f, s.size());
    put64(f, file_id);
    f.insert(f.end(), s.id.begin(), s.id.end());
    f.insert(f.end(), s.style.begin(), s.style.end());
    const std::uint32_t head_crc = crc32c(f.data(), f.size());
    put32(f, head_crc);
    table_crc = crc32c(&head_crc, 4, table_crc);
    sink.write(f.data(), f.size());
    std::uint32_t crc = 0;
    const std::size_t before = sink.written();
    const auto put = [&](const void* data, std::size_t n) {
      crc = crc32c(data, n, crc);
      sink.write(data, n);
    };
    put(s.payload.bytes().data(), s.payload.bytes().size());
    for (const auto& [data, n] : s.arrays) put(data, n);
    if (s.stream) s.stream(put);
    if (sink.written() - before != s.size())
      throw std::logic_error(fmt::format("restart section {}: wrote {} bytes, announced {}",
                                         section_kind_name(static_cast<std::uint32_t>(s.kind)),
                                         sink.written() - before, s.size()));
    sink.write(&crc, 4);
    table_crc = crc32c(&crc, 4, table_crc);
  }
  std::vector<std::uint8_t> tail(end_magic.begin(), end_magic.end());
  put64(tail, sections.size());
  put32(tail, table_crc);
  put32(tail, crc32c(tail.data(), tail.size()));
  sink.write(tail.data(), tail.size());
  sink.commit();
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
  // A device or pipe (/dev/zero, a FIFO) has no size to bound the read by: it could go on
  // for ever. Restart files are regular files.
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    io_error(fmt::format("restart file '{}' is {}, not a regular file", path,
                         S_ISCHR(st.st_mode)    ? "a character device"
                         : S_ISBLK(st.st_mode)  ? "a block device"
                         : S_ISFIFO(st.st_mode) ? "a FIFO (named pipe)"
                                                : "a socket"));
  }
  if (st.st_size == 0) {
    ::close(fd);
    return parse_restart_bytes({}, path);
  }
  // Mapped, not read: the pages come from the page cache without a copy.
  const auto size = static_cast<std::size_t>(st.st_size);
  void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED)
    io_error(fmt::format("cannot read restart file '{}': {}", path, std::strerror(errno)));
  std::shared_ptr<const void> storage(
      m, [size](const void* q) { ::munmap(const_cast<void*>(q), size); });
  try {
    return parse_restart_image(static_cast<const std::uint8_t*>(m), size, std::move(storage), path);
  } catch (const std::bad_alloc&) {
    io_error(
        fmt::format("restart file '{}': out of memory while reading it ({} bytes)", path, size));
  }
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
        "not a servodem restart file (wrong magic bytes at the start; the read_restart command "
        "also reads LIGGGHTS 3.8 restart files, other LIGGGHTS/LAMMPS states travel by "
        "write_data there and read_data here)");
  }
  if (size < header_size_v1 + 4)
    fail(fmt::format("the file ends inside its header ({} bytes): truncated", size));
  const std::uint32_t probe = get32(b + 12);
  if (probe != byte_order_probe) {
    if (probe == 0x04030201u)
      fail(
          "the file was written on a machine with the other byte order; servodem reads only its "
          "own byte order");
    fail(fmt::format("the header is corrupt (byte-order probe 0x{:08x})", probe));
  }
  const std::uint32_t version = get32(b + 8);
  // The header's length depends on the version; a version beyond ours is read as our newest.
  const std::uint32_t layout = std::clamp<std::uint32_t>(version, 1, restart_format_version);
  const std::size_t head_size = header_size(layout);
  if (size < head_size + 4)
    fail(fmt::format("the file ends inside its header ({} bytes): truncated", size));
  const bool head_ok = get32(b + head_size) == crc32c(b, head_size);
  if (!head_ok)
    fail(version <= restart_format_version
             ? std::string("the header is corrupt (checksum mismatch)")
             : fmt::format("the header is corrupt (checksum mismatch), or the file is from a "
                           "servodem newer than this one (format version {})",
                           version));
  file.format_version = version;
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
  const bool tied = version >= 2;  // sections carry the file identity, the trailer the table
  if (tied) file.file_id = get64(b + header_size_v1);
  const std::size_t sect_fixed = section_fixed(version);
  const std::size_t trail_size = trailer_size(version);
  std::uint32_t table_crc = 0;

  std::size_t pos = head_size + 4;
  for (;;) {
    const std::size_t number = file.sections.size() + 1;
    const std::string after = file.sections.empty()
                                  ? std::string("after the header")
                                  : fmt::format("after {}", file.sections.back().label);
    if (pos == size)
      fail(fmt::format("the file ends {} without its trailer (byte {}): truncated", after, pos));
    if (size - pos >= 4 && get32(b + pos) == section_magic) {
      if (size - pos < sect_fixed + 4)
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
      const std::size_t head_end = pos + sect_fixed + id_len + style_len;
      if (head_end + 4 > size)
        fail(fmt::format("the file ends inside the header of section {} at byte {}: truncated",
                         number, pos));
      if (get32(b + head_end) != crc32c(b + pos, head_end - pos))
        fail(fmt::format("the header of section {} at byte {} is corrupt (checksum mismatch)",
                         number, pos));
      s.id.assign(reinterpret_cast<const char*>(b + pos + sect_fixed), id_len);
      s.style.assign(reinterpret_cast<const char*>(b + pos + sect_fixed + id_len), style_len);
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
      if (tied && get64(b + pos + section_fixed_v1) != file.file_id)
        fail(fmt::format(
            "{} at byte {} belongs to another restart file (file identity {:016x}, this file's "
            "{:016x}): sections were spliced together from different files",
            s.label, pos, get64(b + pos + section_fixed_v1), file.file_id));
      table_crc = crc32c(b + head_end, 4, table_crc);
      table_crc = crc32c(b + end, 4, table_crc);
      file.sections.push_back(std::move(s));
      pos = end + 4;
      continue;
    }
    if (size - pos >= end_magic.size() && std::equal(end_magic.begin(), end_magic.end(), b + pos)) {
      if (size - pos < trail_size)
        fail(fmt::format("the file ends inside its trailer at byte {}: truncated", pos));
      if (get32(b + pos + trail_size - 4) != crc32c(b + pos, trail_size - 4))
        fail(fmt::format("the trailer at byte {} is corrupt (checksum mismatch)", pos));
      const std::uint64_t count = get64(b + pos + 8);
      if (count != file.sections.size())
        fail(fmt::format("the trailer counts {} section(s) but the file holds {}", count,
                         file.sections.size()));
      if (tied && get32(b + pos + 16) != table_crc)
        fail(
            "the sections do not belong together (the trailer's checksum of the section table "
            "does not match): a section was removed, added, reordered or taken from another "
            "file");
      if (pos + trail_size != size)
        fail(fmt::format("{} unexpected byte(s) after the trailer", size - pos - trail_size));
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

}  // namespace servodem::io
