#pragma once
// Restart files, the container: sections of bytes in a self-checking binary file. What the
// sections hold is io/restart.h.
//
// Layout (all values little-endian, sizes fixed), format version 2:
//   header   magic "\x89SVDRST\n", u32 format version, u32 byte-order probe 0x01020304,
//            u8 sizes of int32, int64, double and the particle id, u64 file identity (random),
//            u32 CRC-32C of the above
//   sections u32 'SECT', u32 kind, u32 version, u32 id length, u32 style length,
//            u64 payload length, u64 file identity, id bytes, style bytes, u32 CRC-32C of this
//            header, payload, u32 CRC-32C of the payload
//   trailer  magic "\x89SVDEND\n", u64 section count, u32 CRC-32C of the section table (the
//            header and payload CRCs of every section, in order), u32 CRC-32C of the trailer
// Version 1 had neither file identity nor table checksum; it is still read.
// A reader checks every checksum and length before it trusts a byte, skips section kinds it
// does not know, and reads every older section version. Files are written through
// util/atomic_file.h (a unique temporary file in the same folder, fsynced and renamed over
// FILE), so FILE is always a complete restart.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/state_io.h"

namespace servodem::io {

/// Format version of the file layout (header, section framing, trailer). Version 2 ties the
/// sections to their file: a random file identity in the header and in every section header,
/// and a checksum of the section table (each section's header and payload checksums, in order)
/// in the trailer. Version 1 files are read as before.
inline constexpr std::uint32_t restart_format_version = 2;

/// What a section holds. Values are stored in files: never renumber.
enum class SectionKind : std::uint32_t {
  meta = 1,            ///< program version, units, box, step, time, dt, types, groups, fixes
  particles = 2,       ///< every per-particle field in local order
  pair_history = 3,    ///< live particle–particle contact history keyed by both ids
  fix_state = 4,       ///< one fix's state, keyed by (fix id, style)
  neighbor_state = 5,  ///< the last neighbour build: its step and reference positions
};

/// Human-readable name of a section kind ("meta", "particles", …; "unknown kind N").
std::string section_kind_name(std::uint32_t kind);

/// CRC-32C (Castagnoli) of `n` bytes, continuing from `crc` (0 to start).
std::uint32_t crc32c(const void* data, std::size_t n, std::uint32_t crc = 0);

/// Receives payload bytes while a file is written.
using ByteSink = std::function<void(const void* data, std::size_t bytes)>;

/// One section on its way into a file. Its payload is `payload`'s bytes, then `arrays`
/// (written from where they are, without a copy), then what `stream` produces.
struct OutSection {
  SectionKind kind;
  std::uint32_t version = 1;
  std::string id, style;
  core::StateWriter payload;
  std::vector<std::pair<const void*, std::size_t>> arrays;
  std::function<void(const ByteSink&)> stream;
  std::size_t stream_bytes = 0;  ///< exactly what `stream` writes
  std::size_t size() const;
};

/// One section of a file that was read and checked; the payload points into RestartFile::bytes.
struct InSection {
  std::uint32_t kind = 0;
  std::uint32_t version = 0;
  std::string id, style;
  std::uint64_t offset = 0;  ///< file offset of the section header [bytes]
  std::uint64_t payload_offset = 0, payload_size = 0;  ///< [bytes]
  /// "section 3 (particles)" or "section 5 (fix servo mesh/surface/stress/servo)".
  std::string label;
};

/// A whole restart file in memory (mapped or read), verified.
struct RestartFile {
  std::string path;
  std::uint32_t format_version = 0;
  std::uint64_t file_id = 0;  ///< the identity every section carries (0 in version 1 files)
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::shared_ptr<const void> storage;  ///< keeps `data` alive (a buffer or a file mapping)
  std::vector<InSection> sections;

  /// A reader over one section's payload whose errors name the file and the section.
  core::StateReader reader(const InSection& s) const;
  const InSection* find(SectionKind kind) const;
};

/// Writes the sections to `path` atomically (AtomicFile: a unique temporary file, fsync,
/// rename). A device such as /dev/full is written in place. Throws an io error
/// naming the file and the reason (disk full, permission, …); `path` is then untouched.
void write_restart_file(const std::string& path, const std::vector<OutSection>& sections);

/// Reads and verifies `path`: magic, byte order, integer sizes, format version, every
/// section's framing and checksums, the trailer. Throws an io error naming the file, the
/// section and what is wrong.
RestartFile read_restart_file(const std::string& path);
/// (Only regular files: a device or pipe such as /dev/zero has no size to bound the read.)

/// Verifies an in-memory image (what read_restart_file does after reading the bytes).
RestartFile parse_restart_bytes(std::vector<std::uint8_t> bytes, const std::string& path);
/// The same over bytes kept alive by `storage`.
RestartFile parse_restart_image(const std::uint8_t* data, std::size_t size,
                                std::shared_ptr<const void> storage, const std::string& path);

}  // namespace servodem::io
