#pragma once
// `dump ID group custom N FILE fields…`: the LAMMPS/LIGGGHTS text layout
//   ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS ff ff ff / ITEM: ATOMS id type …
// with integers as %d and reals as %g, each value followed by a space, as LIGGGHTS 3.8 writes.

#include <fmt/format.h>

#include <functional>
#include <string>
#include <vector>

#include "io/dump_args.h"
#include "io/dump_base.h"
#include "util/output_file.h"

namespace servodem::io {

/// One per-particle output column, resolved by the dump command.
struct DumpColumn {
  std::string name;      ///< as written in the dump line ("vx", "c_stress[2]", "v_ke")
  bool integer = false;  ///< printed as %d (id, type, ix, iy, iz)
  /// Fills `out` with one value per local particle (out.size() becomes particles.size()).
  std::function<void(core::Simulation&, std::vector<double>&)> fill;
};

/// Shared by the text and VTK particle dumps: selects the group's particles (optionally in id
/// order) and gathers every column.
class ParticleDump : public Dump {
 public:
  ParticleDump(DumpSettings settings, std::vector<DumpColumn> columns)
      : Dump(std::move(settings)), columns_(std::move(columns)) {}
  const std::vector<DumpColumn>& columns() const { return columns_; }

 protected:
  /// Fills selected_ (local indices, in output order) and values_[column][local index].
  void gather(core::Simulation& sim);

  std::vector<DumpColumn> columns_;
  std::vector<std::uint32_t> selected_;
  std::vector<std::vector<double>> values_;
};

/// Appends `v` as printf's "%g" would print it (LAMMPS' default real format).
void append_g(std::string& out, double v);

/// Writes `v` at `p` as printf's "%g" would print it (at most 13 characters); returns the end.
char* put_g(char* p, double v);
/// Writes the integer value of `v` at `p` (at most 11 characters); returns the end.
char* put_int(char* p, double v);

class DumpCustom : public ParticleDump {
 public:
  DumpCustom(DumpSettings settings, std::vector<DumpColumn> columns);
  ~DumpCustom() override;
  void open(core::Simulation& sim) override;
  void run_end(core::Simulation& sim) override;

  /// The `ITEM:` header of a snapshot of `count` particles.
  virtual std::string header(const core::Simulation& sim, std::size_t count) const;

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

  /// Whether each row ends in a space after its last value (custom: yes; xyz: no).
  bool trailing_space_ = true;

 private:
  OutputFile file_;          // the single file (not per-step patterns)
  fmt::memory_buffer text_;  // reused output buffer
};

/// Reads the per-particle columns after the file name: fields, c_ID[i] or v_name.
/// `repeat_once`: a field named again is skipped (custom/vtk). `seen` gets the names read.
std::vector<DumpColumn> read_dump_columns(DumpArgs& a, bool repeat_once,
                                          std::vector<std::string>& seen);

std::unique_ptr<Dump> make_dump_custom(DumpArgs& a);

}  // namespace servodem::io
