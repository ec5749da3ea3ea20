#pragma once
// What every dump shares: the schedule (write at run setup if the step is a multiple of N,
// then every N steps, LAMMPS' `first` rule), the file name (`*` → the step, `dump_modify pad`),
// the check that the output path is writable (at the command, not mid-run) and the time-series
// index files ParaView opens as one (`.pvd` for XML VTK, `.vtk.series` for legacy VTK).

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "util/source.h"

namespace servodem::io {

/// The settings of one `dump` line plus its `dump_modify` options.
struct DumpSettings {
  std::string id;
  std::string style;           ///< "custom", "custom/vtk", "mesh/stl", "mesh/vtk"
  std::uint32_t groupbit = 1;  ///< particles written (mesh dumps ignore it)
  std::int64_t every = 1;      ///< write every N steps (N >= 1)
  std::string pattern;         ///< file name as written; `*` is replaced by the step
  bool first = false;          ///< `dump_modify first yes`: also write at the first setup
  bool sort_by_id = false;     ///< `dump_modify sort id`
  int pad = 0;                 ///< `dump_modify pad N`: zero-pad the step to N digits
  bool flush = true;           ///< `dump_modify flush`: flush after each snapshot
  bool append = false;         ///< `dump_modify append yes` (single-file text dumps)
  std::string label;           ///< `dump_modify label` (ITEM: LABEL in text dumps)
  /// `dump_modify element`: a name per atom type, written instead of the type (xyz)
  std::vector<std::string> elements;
  /// `dump_modify format "…"` of dump custom: one checked printf format per column (LAMMPS'
  /// per-line format, split at blanks); empty: %d for integer columns, %g for the others.
  std::vector<std::string> column_formats;
};

/// Whether the pattern makes one file per snapshot.
inline bool is_multifile(const std::string& pattern) {
  return pattern.find('*') != std::string::npos;
}

/// The file name of the snapshot at `step` (`*` replaced, zero-padded to `pad` digits).
std::string snapshot_path(const std::string& pattern, std::int64_t step, int pad = 0);

/// Makes sure a file can be written at `path`: creates missing parent folders and checks the
/// folder is writable. Throws Error(io) "cannot write dump file '…': reason".
void check_writable(const std::string& path, const std::string& what);

/// Opens `path` for writing (or appending) or throws Error(io) naming it and the reason.
std::FILE* open_output(const std::string& path, bool append, const std::string& what);

/// A time series index: `.pvd` (ParaView collection, XML VTK pieces) or `.vtk.series`
/// (ParaView's JSON file series, legacy VTK pieces). Rewritten after each snapshot, so a run
/// that stops early still leaves a valid index.
class TimeSeriesIndex {
 public:
  /// `pattern` is the dump's file pattern; the index sits beside the snapshots.
  explicit TimeSeriesIndex(const std::string& pattern);
  /// Path of the index file ("" when the pattern is not a per-step VTK pattern).
  const std::string& path() const { return path_; }
  /// Records one snapshot written at simulation time `time` [s]. The index file is rewritten
  /// when the count reaches a power of two (1, 2, 4, ...) and at flush(): replacing it at
  /// every snapshot cost more than the snapshot (a rename over an existing file, ~0.4-0.8 ms
  /// on ext4, and a rewrite of every entry: quadratic in the snapshots).
  void add(const std::string& snapshot_path, double time);
  /// Rewrites the index if it lacks snapshots (the dump's run_end; the destructor too).
  void flush();
  ~TimeSeriesIndex();
  TimeSeriesIndex(const TimeSeriesIndex&) = delete;
  TimeSeriesIndex& operator=(const TimeSeriesIndex&) = delete;

 private:
  void write();
  std::string path_;
  bool json_ = false;
  std::size_t written_ = 0;  // entries in the index file
  struct Entry {
    std::string file;  ///< relative to the index folder
    double time;       ///< [s]
  };
  std::vector<Entry> entries_;
};

/// Base of every dump: a StepObserver that writes snapshots on its schedule.
class Dump : public core::StepObserver {
 public:
  explicit Dump(DumpSettings settings) : settings_(std::move(settings)) {}
  ~Dump() override = default;

  void run_setup(core::Simulation& sim) override;
  void after_step(core::Simulation& sim) override;
  void run_end(core::Simulation& sim) override;

  DumpSettings& settings() { return settings_; }
  const DumpSettings& settings() const { return settings_; }
  /// Checks the output path (creating folders); called by the dump command so an unwritable
  /// path is an error at the script line. Single-file dumps open their file here.
  virtual void open(core::Simulation& sim);
  /// The same, remembering the dump's file word: a snapshot that fails later points at it.
  void open(core::Simulation& sim, const SourceSpan& file_word) {
    opened_at_ = file_word;
    open(sim);
  }
  /// Run start: resolve what the snapshot reads (computes, meshes); throws setup errors.
  virtual void init(core::Simulation&) {}
  /// Writes one snapshot now.
  void write(core::Simulation& sim);
  std::int64_t snapshots_written() const { return written_; }

 protected:
  /// Writes the snapshot of the current step to `path` (the current file name).
  virtual void write_snapshot(core::Simulation& sim, const std::string& path) = 0;

  DumpSettings settings_;
  SourceSpan opened_at_;  // the dump command's file word (invalid: none)

 private:
  std::int64_t last_step_ = -1;  // step of the last snapshot (-1: none yet)
  std::int64_t next_step_ = 0;
  std::int64_t written_ = 0;
};

}  // namespace servodem::io
