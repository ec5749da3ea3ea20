#pragma once
// `dump ID group local N FILE c_ID[i]|index …`: the rows of local computes (one per contact)
// in the LAMMPS/LIGGGHTS text layout
//   ITEM: TIMESTEP / ITEM: NUMBER OF ENTRIES / ITEM: BOX BOUNDS ff ff ff / ITEM: ENTRIES …
// with reals as %g and `index` (the row number from 1) as %d, each value followed by a space.
// The computes are evaluated only on the steps the dump writes.

#include <fmt/format.h>

#include <string>
#include <vector>

#include "io/dump_args.h"
#include "io/dump_base.h"
#include "util/output_file.h"

namespace servodem::io {

/// One column of a local dump: a compute's column, or the row index.
struct LocalColumn {
  std::string name;        ///< as written ("c_pl[3]", "index")
  std::string compute_id;  ///< "" for index
  int column = 0;          ///< 0-based column of the compute's rows
};

class DumpLocal : public Dump {
 public:
  DumpLocal(DumpSettings settings, std::vector<LocalColumn> columns)
      : Dump(std::move(settings)), columns_(std::move(columns)) {}
  void run_end(core::Simulation& sim) override;
  const std::vector<LocalColumn>& columns() const { return columns_; }

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

 private:
  std::vector<LocalColumn> columns_;
  OutputFile file_;          // the single file (not per-step patterns)
  fmt::memory_buffer text_;  // reused output buffer
};

/// Writes one snapshot's text to `path`: a per-step file written beside and renamed, or the
/// single file `file` (opened at the first snapshot, cut back to its last whole snapshot when
/// this one fails). Shared by the local dumps.
void write_dump_text(const DumpSettings& settings, OutputFile& file, const std::string& path,
                     const fmt::memory_buffer& text);

std::unique_ptr<Dump> make_dump_local(DumpArgs& a);

}  // namespace servodem::io
