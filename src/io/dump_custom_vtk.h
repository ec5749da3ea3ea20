#pragma once
// `dump ID group custom/vtk N post/x_*.vtk fields…`: particles as VTK point sets that ParaView
// opens directly, arranged as LIGGGHTS 3.8 arranges them: x y z are the points (one vertex
// cell each); the other fields become point-data arrays in LIGGGHTS' fixed order (id, type,
// mass, image "i", "v", "f", radius, diameter, "omega", "tq", density, then c_/v_ columns),
// with complete x/y/z triples merged into 3-component arrays and repeated fields written once.
//   *.vtk → legacy ASCII POLYDATA (plus FILE_boundingBox.vtk, the box as a rectilinear grid);
//   *.vtp → XML PolyData (ASCII).
// Per-step patterns also get a time-series index (x.vtk.series or x.pvd, see dump_base.h).

#include "io/dump_custom.h"

namespace servodem::io {

/// One point-data array: 1 or 3 source columns.
struct VtkArray {
  std::string name;
  bool integer = false;
  std::vector<std::size_t> columns;  ///< indices into the dump's columns
};

/// The arrays LIGGGHTS would write for these column names (x, y, z excluded).
std::vector<VtkArray> vtk_arrays_for(const std::vector<DumpColumn>& columns);

class DumpCustomVtk : public ParticleDump {
 public:
  /// `columns` must contain x, y and z.
  DumpCustomVtk(DumpSettings settings, std::vector<DumpColumn> columns);
  const std::vector<VtkArray>& arrays() const { return arrays_; }
  const TimeSeriesIndex& index() const { return index_; }
  /// Brings the time-series index up to date with the run's snapshots.
  void run_end(core::Simulation& sim) override {
    Dump::run_end(sim);
    index_.flush();
  }

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

 private:
  void write_legacy(core::Simulation& sim, const std::string& path);
  void write_xml(const std::string& path);

  std::vector<VtkArray> arrays_;
  std::size_t xcol_ = 0, ycol_ = 0, zcol_ = 0;
  bool xml_ = false;
  TimeSeriesIndex index_;
  fmt::memory_buffer text_;  // reused output buffer
};

/// Shortest text that reads back to the same double ("-0" printed as "0").
void append_exact(std::string& out, double v);
/// The same at `p` (at most 24 characters); returns the end.
char* put_exact(char* p, double v);

std::unique_ptr<Dump> make_dump_custom_vtk(DumpArgs& a);

}  // namespace servodem::io
