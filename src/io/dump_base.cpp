#include "io/dump_base.h"

#include <fmt/format.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "util/atomic_file.h"
#include "util/error.h"

namespace servodem::io {

namespace fs = std::filesystem;

std::string snapshot_path(const std::string& pattern, std::int64_t step, int pad) {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  const std::string number = pad > 0 ? fmt::format("{:0{}d}", step, pad) : std::to_string(step);
  return pattern.substr(0, star) + number + pattern.substr(star + 1);
}

void check_writable(const std::string& path, const std::string& what) {
  const fs::path p(path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec)
      io_error(fmt::format("cannot write {} '{}': cannot create folder '{}': {}", what, path,
                           dir.string(), ec.message()));
  }
  if (!fs::is_directory(dir, ec))
    io_error(fmt::format("cannot write {} '{}': '{}' is not a folder", what, path, dir.string()));
  if (::access(dir.c_str(), W_OK) != 0)
    io_error(fmt::format("cannot write {} '{}': {}", what, path, std::strerror(errno)));
  if (fs::exists(p, ec) && ::access(p.c_str(), W_OK) != 0)
    io_error(fmt::format("cannot write {} '{}': {}", what, path, std::strerror(errno)));
}

std::FILE* open_output(const std::string& path, bool append, const std::string& what) {
  check_writable(path, what);
  std::FILE* f = std::fopen(path.c_str(), append ? "a" : "w");
  if (!f) io_error(fmt::format("cannot write {} '{}': {}", what, path, std::strerror(errno)));
  return f;
}

// ---- time-series index -----------------------------------------------------------------------

TimeSeriesIndex::TimeSeriesIndex(const std::string& pattern) {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return;
  const fs::path p(pattern);
  const std::string ext = p.extension().string();
  if (ext != ".vtk" && ext != ".vtp" && ext != ".vtu") return;
  const std::string name = p.filename().string();
  const auto name_star = name.find('*');
  std::string stem = name.substr(0, name_star);
  // "x_*.vtk" → "x": drop separators left dangling by the step number.
  while (!stem.empty() && (stem.back() == '_' || stem.back() == '-' || stem.back() == '.'))
    stem.pop_back();
  if (stem.empty()) stem = "series";
  json_ = ext == ".vtk";
  const fs::path index = p.parent_path() / (stem + (json_ ? ".vtk.series" : ".pvd"));
  path_ = index.string();
}

void TimeSeriesIndex::add(const std::string& snapshot, double time) {
  if (path_.empty()) return;
  const fs::path dir = fs::path(path_).parent_path();
  std::string rel =
      fs::path(snapshot).lexically_relative(dir.empty() ? fs::path(".") : dir).string();
  if (rel.empty()) rel = snapshot;
  entries_.push_back({rel, time});
  const std::size_t n = entries_.size();
  if ((n & (n - 1)) == 0) write();
}

void TimeSeriesIndex::flush() {
  if (!path_.empty() && written_ != entries_.size()) write();
}

TimeSeriesIndex::~TimeSeriesIndex() {
  try {
    flush();
  } catch (...) {
    // A run that ends by an error keeps that error; the index then lists fewer snapshots.
  }
}

void TimeSeriesIndex::write() {
  std::string out;
  if (json_) {
    out = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < entries_.size(); ++k)
      out += fmt::format("    {{ \"name\" : \"{}\", \"time\" : {} }}{}\n", entries_[k].file,
                         entries_[k].time, k + 1 < entries_.size() ? "," : "");
    out += "  ]\n}\n";
  } else {
    out =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (const Entry& e : entries_)
      out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                         e.time, e.file);
    out += "  </Collection>\n</VTKFile>\n";
  }
  // Written beside and renamed, so a viewer never reads a half-written index.
  write_file_atomically(path_, out, "time-series index", Sync::rename_only);
  written_ = entries_.size();
}

// ---- schedule ------------------------------------------------------------------------------

void Dump::open(core::Simulation&) {
  check_writable(snapshot_path(settings_.pattern, 0, settings_.pad), "dump file");
}

void Dump::write(core::Simulation& sim) {
  try {
    write_snapshot(sim, snapshot_path(settings_.pattern, sim.step, settings_.pad));
  } catch (const Error& e) {
    if (e.where() || e.kind() != ErrorKind::io) throw;
    // Point at the dump command and say when, so a full disk mid-run is easy to place.
    throw Error(
        e.kind(),
        fmt::format("dump {}: {} (snapshot of step {})", settings_.id, e.message(), sim.step),
        opened_at_.valid() ? std::optional<SourceSpan>(opened_at_) : std::nullopt, e.notes());
  }
  last_step_ = sim.step;
  ++written_;
}

void Dump::run_setup(core::Simulation& sim) {
  init(sim);
  const std::int64_t n = settings_.every;
  // LAMMPS: a snapshot at setup when the step is a multiple of N (once per step), or, with
  // `first yes`, when the dump has not written anything yet.
  const bool due =
      (sim.step % n == 0 && last_step_ != sim.step) || (last_step_ < 0 && settings_.first);
  if (due) write(sim);
  next_step_ = (sim.step / n) * n + n;
}

void Dump::after_step(core::Simulation& sim) {
  if (sim.step != next_step_) return;
  write(sim);
  next_step_ += settings_.every;
}

void Dump::run_end(core::Simulation&) {}

}  // namespace servodem::io
