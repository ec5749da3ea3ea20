#pragma once
// `dump ID group mesh/vtk N post/mesh_*.vtk|.vtp [output face|interpolate] [stress]
// [stresscomponents] [vel] [id] [area] [mesh-fix-IDs…]`: the meshes as a legacy VTK
// unstructured grid with per-triangle data (cell data; with `output interpolate` point data,
// each corner carrying its triangle's value) named as LIGGGHTS' face output names it:
//   stress           → normal_stress_average, shear_stress_average: |normal| and tangential
//                      wall force per area [Pa]
//   stresscomponents → stress: wall force per area, 3 components [Pa]
//   vel              → v: mean of the corner velocities [m/s]
//   id               → meshid: 0-based triangle position in its file (as 3.8 writes it)
//   area             → area [m²]
// A `.vtp` name gets the same as VTK XML PolyData (ParaView refuses legacy VTK there).
// Stress values need `stress on` on the mesh fix: for a mesh without, they are 0 and the run
// start warns once. Per-step patterns also get a
// `.vtk.series` index so ParaView opens the series as one.

#include <filesystem>

#include "io/dump_mesh_stl.h"

namespace servodem::io {

struct MeshVtkFields {
  bool stress = false, stresscomponents = false, vel = false, id = false, area = false;
  /// `output interpolate`: the fields as point data on each triangle's corners (LIGGGHTS 3.8
  /// writes each corner its triangle's value); `output face` (default): cell data.
  bool interpolate = false;
};

class DumpMeshVtk : public Dump {
 public:
  DumpMeshVtk(DumpSettings settings, MeshVtkFields fields, MeshResolver resolver)
      : Dump(std::move(settings)),
        fields_(fields),
        resolver_(std::move(resolver)),
        index_(settings_.pattern),
        xml_(std::filesystem::path(settings_.pattern).extension() == ".vtp") {}
  /// Resolves the meshes; warns once per mesh that `stress` finds no wall forces on.
  void init(core::Simulation& sim) override;
  /// Brings the time-series index up to date with the run's snapshots.
  void run_end(core::Simulation& sim) override {
    Dump::run_end(sim);
    index_.flush();
  }

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

 private:
  MeshVtkFields fields_;
  MeshResolver resolver_;
  std::vector<MeshSource> meshes_;
  TimeSeriesIndex index_;
  bool xml_;  // a .vtp name: VTK XML PolyData, as LIGGGHTS 3.8 writes it; else legacy VTK
};

std::unique_ptr<Dump> make_dump_mesh_vtk(DumpArgs& a);

}  // namespace servodem::io
