// LIGGGHTS-PUBLIC 3.8 restart files (see liggghts_restart.h for the layout). Every value read
// is bounds-checked before use: a truncated, corrupt or foreign file is an io error naming the
// file, the byte offset and the field, never a crash or a partial state.

#include "io/liggghts_restart.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unordered_set>

#include "util/error.h"

namespace servodem::io {

namespace {

// The header flags of LAMMPS' 3.x write_restart, in their order (values are in the files).
enum HeaderFlag : int {
  kVersion = 0,
  kSmallint,
  kTagint,
  kBigint,
  kUnits,
  kNtimestep,
  kDimension,
  kNprocs,
  kProcgrid0,
  kProcgrid1,
  kProcgrid2,
  kNewtonPair,
  kNewtonBond,
  kXperiodic,
  kYperiodic,
  kZperiodic,
  kBoundary00,  // ... kBoundary21 = kBoundary00 + 5
  kAtomStyle = kBoundary00 + 6,
  kNatoms,
  kNtypes,
  kNbonds,  // bonds, angles, dihedrals, impropers: a bigint count, an int type count and an
            // int per-atom maximum each (flags kNbonds .. kNbonds + 11)
  kBoxlo0 = kNbonds + 12,     // boxlo/boxhi x, y, z: kBoxlo0 .. kBoxlo0 + 5
  kSpecialLj1 = kBoxlo0 + 6,  // special_lj 1..3, special_coul 1..3
  kXy = kSpecialLj1 + 6,
  kXz,
  kYz,
};

constexpr std::size_t kMaxString = 4096;
constexpr int kMaxGroups = 32;
// Doubles in an atom record of atom style granular: size, x[3], tag, type, mask, image, v[3],
// radius, rmass, density, omega[3]; each per-atom fix adds a block that starts with its size.
constexpr int kGranularRecord = 17;

/// A cursor over one file's bytes whose errors say where and what.
class Cursor {
 public:
  Cursor(const std::vector<std::uint8_t>& bytes, std::string path)
      : b_(bytes), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    io_error(fmt::format("LIGGGHTS restart file '{}', byte {}: {}", path_, pos_, what));
  }
  void need(std::size_t n, const char* what) const {
    if (b_.size() - pos_ < n)
      fail(fmt::format("the file ends inside {} ({} byte(s) left, {} needed): truncated", what,
                       b_.size() - pos_, n));
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  int i32(const char* what) { return get<std::int32_t>(what); }
  std::int64_t i64(const char* what) { return get<std::int64_t>(what); }
  double f64(const char* what) { return get<double>(what); }
  /// A LAMMPS string: int length (with the terminating NUL), the characters, the NUL.
  std::string str(const char* what) {
    const int n = i32(what);
    if (n < 1 || static_cast<std::size_t>(n) > kMaxString)
      fail(fmt::format("{}: impossible string length {}", what, n));
    need(static_cast<std::size_t>(n), what);
    const char* p = reinterpret_cast<const char*>(b_.data() + pos_);
    if (p[n - 1] != '\0') fail(fmt::format("{}: the string is not terminated", what));
    std::string s(p, static_cast<std::size_t>(n - 1));
    if (s.find('\0') != std::string::npos) fail(fmt::format("{}: a NUL inside the string", what));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }
  const std::uint8_t* here() const { return b_.data() + pos_; }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return b_.size() - pos_; }
  const std::string& path() const { return path_; }

 private:
  const std::vector<std::uint8_t>& b_;
  std::string path_;
  std::size_t pos_ = 0;
};

core::BoundaryStyle boundary_of(int code, const Cursor& c) {
  switch (code) {
    case 0:
      return core::BoundaryStyle::periodic;
    case 1:
      return core::BoundaryStyle::fixed;
    case 2:
      return core::BoundaryStyle::shrink;
    case 3:
      return core::BoundaryStyle::shrink_min;
    default:
      c.fail(fmt::format("unknown boundary code {} (0 to 3 expected)", code));
  }
}

void read_header(Cursor& c, LiggghtsRestart& r) {
  const int first = c.i32("the first header flag");
  if (first != kVersion)
    c.fail(
        fmt::format("the header starts with flag {}, not the version (0): not a LIGGGHTS "
                    "restart file",
                    first));
  r.version = c.str("the version string");
  // Other versions store other fields in the atom records and fix chunks: refuse them rather
  // than misread them.
  if (r.version.rfind("Version LIGGGHTS-PUBLIC 3.8", 0) != 0)
    c.fail(
        fmt::format("written by '{}'; servodem reads restart files of LIGGGHTS-PUBLIC 3.8 "
                    "(convert others with write_data and read_data)",
                    r.version));
  bool have_box[6] = {}, have[3] = {};  // units, step, atoms
  int periodic[3] = {-1, -1, -1};
  int codes[6] = {-1, -1, -1, -1, -1, -1};
  bool have_style = false, have_types = false;
  for (;;) {
    const int flag = c.i32("a header flag");
    if (flag == -1) break;
    if (flag == kSmallint || flag == kTagint || flag == kBigint) {
      const int size = c.i32("an integer size");
      const int want = flag == kBigint ? 8 : 4;
      if (size != want)
        c.fail(fmt::format("{} is {} bytes (this reader knows {}: Debian's build)",
                           flag == kSmallint ? "smallint"
                           : flag == kTagint ? "tagint"
                                             : "bigint",
                           size, want));
    } else if (flag == kUnits) {
      r.units = c.str("the unit style");
      if (r.units != "si" && r.units != "cgs")
        c.fail(fmt::format("units {} (granular scripts use si or cgs)", r.units));
      have[0] = true;
    } else if (flag == kNtimestep) {
      r.step = c.i64("the time step number");
      if (r.step < 0 || r.step > (std::int64_t{1} << 53))
        c.fail(fmt::format("impossible time step number {}", r.step));
      have[1] = true;
    } else if (flag == kDimension) {
      const int d = c.i32("the dimension");
      if (d != 3) c.fail(fmt::format("dimension {} (servodem is 3d)", d));
    } else if (flag == kNprocs) {
      r.nprocs = c.i32("the processor count");
      if (r.nprocs < 1 || r.nprocs > (1 << 20))
        c.fail(fmt::format("impossible processor count {}", r.nprocs));
    } else if (flag >= kProcgrid0 && flag <= kNewtonBond) {
      c.i32("a processor grid or newton setting");  // a serial run decides its own
    } else if (flag >= kXperiodic && flag <= kZperiodic) {
      periodic[flag - kXperiodic] = c.i32("a periodicity flag");
    } else if (flag >= kBoundary00 && flag < kBoundary00 + 6) {
      codes[flag - kBoundary00] = c.i32("a boundary code");
      boundary_of(codes[flag - kBoundary00], c);
    } else if (flag == kAtomStyle) {
      // LIGGGHTS 3.8's sphere writes the same atom record as granular.
      const std::string style = c.str("the atom style");
      if (style != "granular" && style != "sphere")
        c.fail(
            fmt::format("atom style {} (servodem reads atom styles granular and sphere)", style));
      have_style = true;
    } else if (flag == kNatoms) {
      r.natoms = c.i64("the atom count");
      if (r.natoms < 0 || r.natoms > (std::int64_t{1} << 31))
        c.fail(fmt::format("impossible atom count {}", r.natoms));
      have[2] = true;
    } else if (flag == kNtypes) {
      r.ntypes = c.i32("the atom type count");
      if (r.ntypes < 1 || r.ntypes > 100000)
        c.fail(fmt::format("impossible atom type count {}", r.ntypes));
      have_types = true;
    } else if (flag >= kNbonds && flag < kNbonds + 12) {
      const bool count = (flag - kNbonds) % 3 == 0;
      const std::int64_t n = count ? c.i64("a topology count") : c.i32("a topology setting");
      if (n != 0)
        c.fail("the file holds bonds, angles, dihedrals or impropers (granular atoms have none)");
    } else if (flag >= kBoxlo0 && flag < kBoxlo0 + 6) {
      const double v = c.f64("a box bound");
      const int k = flag - kBoxlo0;
      if (!std::isfinite(v) || std::fabs(v) > 1e200)
        c.fail(fmt::format("impossible box bound {}", v));
      (k % 2 == 0 ? r.lo : r.hi)[k / 2] = v;
      have_box[k] = true;
    } else if (flag >= kSpecialLj1 && flag < kSpecialLj1 + 6) {
      c.f64("a special bond factor");
    } else if (flag >= kXy && flag <= kYz) {
      c.fail("a triclinic box (servodem's boxes are orthogonal)");
    } else {
      c.fail(fmt::format("unknown header flag {} (corrupt file)", flag));
    }
  }
  if (!have[0] || !have[1] || !have[2] || !have_style || !have_types ||
      std::count(have_box, have_box + 6, true) != 6 || std::count(codes, codes + 6, -1) != 0 ||
      std::count(periodic, periodic + 3, -1) != 0)
    c.fail("the header lacks units, step, atom style, atom or type count, box or boundary");
  for (int d = 0; d < 3; ++d) {
    if (!(r.lo[d] < r.hi[d]))
      c.fail(fmt::format("the box is empty or inverted in {}: {} to {}", char('x' + d), r.lo[d],
                         r.hi[d]));
    for (int s = 0; s < 2; ++s)
      r.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(s)] =
          boundary_of(codes[2 * d + s], c);
    const bool p = r.boundary[static_cast<std::size_t>(d)][0] == core::BoundaryStyle::periodic;
    if (p != (periodic[d] != 0) ||
        p != (r.boundary[static_cast<std::size_t>(d)][1] == core::BoundaryStyle::periodic))
      c.fail(fmt::format("the periodicity and boundary codes of {} disagree", char('x' + d)));
  }
}

void read_groups_types_forces(Cursor& c, LiggghtsRestart& r) {
  const int ngroup = c.i32("the group count");
  if (ngroup < 1 || ngroup > kMaxGroups)
    c.fail(fmt::format("impossible group count {} (1 to {})", ngroup, kMaxGroups));
  // One entry per group bit until every group is named; a freed bit has length 0.
  int named = 0;
  while (named < ngroup) {
    if (r.groups.size() == kMaxGroups) c.fail("more than 32 group slots");
    const int n = c.i32("a group name length");
    if (n == 0) {
      r.groups.emplace_back();
      continue;
    }
    if (n < 0 || static_cast<std::size_t>(n) > kMaxString)
      c.fail(fmt::format("impossible group name length {}", n));
    c.need(static_cast<std::size_t>(n), "a group name");
    const char* p = reinterpret_cast<const char*>(c.here());
    if (p[n - 1] != '\0') c.fail("a group name is not terminated");
    r.groups.emplace_back(p, static_cast<std::size_t>(n - 1));
    c.skip(static_cast<std::size_t>(n), "a group name");
    ++named;
  }
  if (r.groups[0] != "all") c.fail(fmt::format("the first group is '{}', not 'all'", r.groups[0]));
  // Per-type arrays: the mass of each type (granular atoms have per-atom masses instead).
  for (;;) {
    const int flag = c.i32("a type array flag");
    if (flag == -1) break;
    if (flag != 0) c.fail(fmt::format("unknown type array flag {} (corrupt file)", flag));
    c.skip(8 * static_cast<std::size_t>(r.ntypes), "the per-type masses");
  }
  // Force fields: only a granular pair style can be in a granular file.
  for (;;) {
    const int flag = c.i32("a force field flag");
    if (flag == -1) break;
    if (flag != 0)
      c.fail(
          fmt::format("force field flag {}: bond, angle, dihedral or improper styles (granular "
                      "atoms have none)",
                      flag));
    r.pair_style = c.str("the pair style");
    if (r.pair_style != "gran")
      c.fail(fmt::format("pair style '{}' (servodem reads the settings of pair style gran only)",
                         r.pair_style));
    // The contact model's code, then setflag for each type pair i <= j.
    c.skip(8, "the contact model code");
    const auto pairs =
        static_cast<std::size_t>(r.ntypes) * (static_cast<std::size_t>(r.ntypes) + 1) / 2;
    c.skip(4 * pairs, "the pair coefficient flags");
  }
}

void read_fixes(Cursor& c, LiggghtsRestart& r) {
  const int nglobal = c.i32("the count of fix global states");
  if (nglobal < 0 || nglobal > 10000)
    c.fail(fmt::format("impossible count of fix global states {}", nglobal));
  for (int k = 0; k < nglobal; ++k) {
    const std::string id = c.str("a fix ID");
    const std::string style = c.str("a fix style");
    const int n = c.i32("the size of a fix state");
    if (n < 0) c.fail(fmt::format("fix {}: state size {}", id, n));
    c.skip(static_cast<std::size_t>(n), "a fix state");
    r.fix_states.push_back(fmt::format("{} ({})", id, style));
  }
  const int nperatom = c.i32("the count of per-atom fix states");
  if (nperatom < 0 || nperatom > 10000)
    c.fail(fmt::format("impossible count of per-atom fix states {}", nperatom));
  for (int k = 0; k < nperatom; ++k) {
    const std::string id = c.str("a fix ID");
    const std::string style = c.str("a fix style");
    c.i32("the per-atom size of a fix state");
    const std::string name = fmt::format("{} ({})", id, style);
    if (std::find(r.fix_states.begin(), r.fix_states.end(), name) == r.fix_states.end())
      r.fix_states.push_back(name);
  }
}

/// A double that holds an integer bit for bit (LAMMPS' ubuf).
std::int64_t bits_of(double d) {
  std::int64_t i;
  std::memcpy(&i, &d, sizeof i);
  return i;
}

void read_chunk(Cursor& c, LiggghtsRestart& r) {
  const int n = c.i32("the size of an atom chunk");
  if (n < 0) c.fail(fmt::format("an atom chunk of {} values", n));
  c.need(8 * static_cast<std::size_t>(n), "an atom chunk");
  const std::uint8_t* base = c.here();
  const auto at = [base](std::size_t k) {
    double d;
    std::memcpy(&d, base + 8 * k, sizeof d);
    return d;
  };
  const auto finite3 = [](const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
  };
  std::size_t m = 0;
  const auto total = static_cast<std::size_t>(n);
  while (m < total) {
    const double size_d = at(m);
    if (!(size_d >= kGranularRecord) || size_d > total - m || size_d != std::floor(size_d))
      c.fail(fmt::format("atom record {} has size {} (at least {}, at most the {} values left)",
                         r.atoms.size() + 1, size_d, kGranularRecord, total - m));
    if (static_cast<std::int64_t>(r.atoms.size()) >= r.natoms)
      c.fail(fmt::format("more atom records than the {} atoms of the header", r.natoms));
    LiggghtsAtom a;
    a.x = {at(m + 1), at(m + 2), at(m + 3)};
    const std::int64_t tag = bits_of(at(m + 4)), type = bits_of(at(m + 5));
    const std::int64_t mask = bits_of(at(m + 6)), image = bits_of(at(m + 7));
    a.v = {at(m + 8), at(m + 9), at(m + 10)};
    a.radius = at(m + 11);
    a.rmass = at(m + 12);
    a.density = at(m + 13);
    a.omega = {at(m + 14), at(m + 15), at(m + 16)};
    const auto where = [&] { return fmt::format("atom record {}", r.atoms.size() + 1); };
    if (tag < 1 || tag > core::kMaxParticleId)
      c.fail(fmt::format("{}: impossible atom id {}", where(), tag));
    a.id = tag;
    if (type < 1 || type > r.ntypes)
      c.fail(fmt::format("{} (id {}): type {} outside 1..{}", where(), tag, type, r.ntypes));
    a.type = static_cast<int>(type);
    if (mask < 0 || mask > 0xffffffffLL || !(mask & 1))
      c.fail(fmt::format("{} (id {}): impossible group mask {}", where(), tag, mask));
    a.mask = static_cast<std::uint32_t>(mask);
    for (std::size_t g = 0; g < 32; ++g)
      if ((a.mask >> g & 1) && (g >= r.groups.size() || r.groups[g].empty()))
        c.fail(fmt::format("{} (id {}): in group bit {}, which has no group", where(), tag, g));
    // imageint is 32 bits here: 10 bits per dimension, offset by 512.
    if (image < 0 || image >= (std::int64_t{1} << 30))
      c.fail(fmt::format("{} (id {}): impossible image flags {}", where(), tag, image));
    a.image = {static_cast<int>(image & 1023) - 512, static_cast<int>((image >> 10) & 1023) - 512,
               static_cast<int>(image >> 20) - 512};
    if (!finite3(a.x) || !finite3(a.v) || !finite3(a.omega))
      c.fail(fmt::format("{} (id {}): a non-finite position or velocity", where(), tag));
    if (!(a.radius > 0) || !(a.rmass > 0) || !(a.density > 0) || !std::isfinite(a.radius) ||
        !std::isfinite(a.rmass) || !std::isfinite(a.density))
      c.fail(fmt::format("{} (id {}): radius {}, mass {}, density {}", where(), tag, a.radius,
                         a.rmass, a.density));
    r.atoms.push_back(a);
    m += static_cast<std::size_t>(size_d);
  }
  c.skip(8 * total, "an atom chunk");
}

std::vector<std::uint8_t> slurp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    io_error(fmt::format("cannot open restart file '{}': {}", path, std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) io_error(fmt::format("restart file '{}' is not a regular file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) io_error(fmt::format("cannot open restart file '{}': {}", path, std::strerror(errno)));
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(st.st_size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::size_t>(in.gcount()) != bytes.size())
    io_error(fmt::format("cannot read restart file '{}'", path));
  return bytes;
}

}  // namespace

bool looks_like_liggghts_restart(const std::uint8_t* data, std::size_t size) {
  if (size < 16) return false;
  std::int32_t flag, len;
  std::memcpy(&flag, data, 4);
  std::memcpy(&len, data + 4, 4);
  const char* s = reinterpret_cast<const char*>(data + 8);
  return flag == 0 && len > 0 &&
         (std::memcmp(s, "Version ", 8) == 0 || std::memcmp(s, "LIGGGHTS", 8) == 0 ||
          std::memcmp(s, "LAMMPS", 6) == 0);
}

bool looks_like_modern_lammps_restart(const std::uint8_t* data, std::size_t size) {
  static constexpr char magic[] = "LammpS RestartT";
  return size >= sizeof magic - 1 && std::memcmp(data, magic, sizeof magic - 1) == 0;
}

bool is_liggghts_restart_path(const std::string& path) {
  if (path.find('%') != std::string::npos) return true;
  std::ifstream in(path, std::ios::binary);
  std::uint8_t head[32] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto n = static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0));
  if (looks_like_modern_lammps_restart(head, n))
    io_error(fmt::format(
        "restart file '{}' was written by a LAMMPS of 2014 or later; servodem reads its own "
        "restart "
        "files and those of LIGGGHTS-PUBLIC 3.8 (convert others with write_data and read_data)",
        path));
  return looks_like_liggghts_restart(head, n);
}

std::string describe_liggghts_restart(const LiggghtsRestart& r) {
  std::string out = fmt::format("LIGGGHTS restart file {}\n", r.path);
  out += fmt::format("written by     {}\n", r.version);
  out += fmt::format("units          {}\n", r.units);
  out += fmt::format("step           {} (no time step size stored)\n", r.step);
  out += fmt::format("processors     {}\n", r.nprocs);
  std::string boundary;
  for (std::size_t d = 0; d < 3; ++d) {
    if (d) boundary += ' ';
    boundary += static_cast<char>(r.boundary[d][0]);
    boundary += static_cast<char>(r.boundary[d][1]);
  }
  out += fmt::format("box            ({} {} {}) to ({} {} {}), boundary {}\n", r.lo.x, r.lo.y,
                     r.lo.z, r.hi.x, r.hi.y, r.hi.z, boundary);
  out += fmt::format("atom types     {}\n", r.ntypes);
  out += fmt::format("atoms          {}\n", r.natoms);
  std::string groups;
  for (const auto& g : r.groups) groups += (groups.empty() ? "" : " ") + (g.empty() ? "(free)" : g);
  out += fmt::format("groups         {}\n", groups);
  out += fmt::format("pair style     {}\n", r.pair_style.empty() ? "(none)" : r.pair_style);
  std::string fixes;
  for (const auto& f : r.fix_states) fixes += (fixes.empty() ? "" : ", ") + f;
  out +=
      fmt::format("fix states     {} (not read by servodem)\n", fixes.empty() ? "(none)" : fixes);
  return out;
}

LiggghtsRestart parse_liggghts_restart(const std::vector<std::uint8_t>& bytes,
                                       const std::string& path, const ChunkLoader& chunks) {
  LiggghtsRestart r;
  r.path = path;
  Cursor c(bytes, path);
  if (bytes.empty()) c.fail("the file is empty");
  read_header(c, r);
  read_groups_types_forces(c, r);
  read_fixes(c, r);
  if (!chunks) {
    for (int k = 0; k < r.nprocs; ++k) read_chunk(c, r);
    if (c.left() != 0)
      c.fail(fmt::format("{} byte(s) after the last of the {} atom chunks", c.left(), r.nprocs));
  } else {
    if (c.left() != 0) c.fail(fmt::format("{} byte(s) after the fixes of a base file", c.left()));
    for (int k = 0; k < r.nprocs; ++k) {
      const ChunkFile f = chunks(k);
      Cursor pc(f.bytes, f.path);
      read_chunk(pc, r);
      if (pc.left() != 0) pc.fail(fmt::format("{} byte(s) after the atom chunk", pc.left()));
    }
  }
  if (static_cast<std::int64_t>(r.atoms.size()) != r.natoms)
    io_error(fmt::format("LIGGGHTS restart file '{}': {} atom records, but the header counts {}",
                         path, r.atoms.size(), r.natoms));
  std::unordered_set<core::ParticleId> ids;
  for (const LiggghtsAtom& a : r.atoms)
    if (!ids.insert(a.id).second)
      io_error(fmt::format("LIGGGHTS restart file '{}': atom id {} appears twice", path, a.id));
  return r;
}

LiggghtsRestart read_liggghts_restart(const std::string& path) {
  const auto percent = path.find('%');
  if (percent == std::string::npos) return parse_liggghts_restart(slurp(path), path);
  const auto with = [&](const std::string& s) {
    return path.substr(0, percent) + s + path.substr(percent + 1);
  };
  const std::string base = with("base");
  return parse_liggghts_restart(slurp(base), base, [&](int k) {
    const std::string name = with(std::to_string(k));
    return ChunkFile{name, slurp(name)};
  });
}

void restore_liggghts_restart(core::Simulation& sim, const LiggghtsRestart& file) {
  core::Particles& p = sim.particles;
  if (!p.empty()) setup_error("read_restart: particles exist already");
  const auto& existing = sim.groups.names();
  for (std::size_t k = 0; k < existing.size(); ++k)
    if (k >= file.groups.size() || existing[k] != file.groups[k])
      setup_error(fmt::format(
          "read_restart: group '{}' was defined before read_restart and the file's groups differ; "
          "define groups after read_restart",
          existing[k]));
  for (std::size_t k = existing.size(); k < file.groups.size(); ++k)
    sim.groups.restore_slot(file.groups[k]);
  // As LIGGGHTS: the unit style is set only when it differs, which resets the time step.
  if (file.units != sim.units) {
    sim.units = file.units;
    sim.dt = 1e-8;
  }
  sim.step = file.step;
  // LIGGGHTS 3.8 stores no elapsed time: after read_restart its `time` starts at 0 at the
  // file's step.
  sim.atime = 0;
  sim.atimestep = file.step;
  sim.ntypes = file.ntypes;
  sim.box.lo = file.lo;
  sim.box.hi = file.hi;
  sim.box.initial_lo = file.lo;
  sim.box.initial_hi = file.hi;
  sim.box.boundary = file.boundary;
  sim.box.defined = true;
  for (const LiggghtsAtom& a : file.atoms) {
    const std::size_t i = p.add(a.id, a.type, a.x, a.radius, a.density);
    p.mass[i] = a.rmass;  // as stored, not recomputed (set mass may have changed it)
    p.v[i] = a.v;
    p.omega[i] = a.omega;
    p.image[i] = a.image;
    p.mask[i] = a.mask;
  }
  // Forces and contact history are not in the file: the next run starts them afresh.
  sim.forces_current = false;
  sim.pair_contacts.clear();
  sim.previous_pair_contacts.clear();
  sim.request_rebuild();
}

}  // namespace servodem::io
