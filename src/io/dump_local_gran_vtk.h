#pragma once
// `dump ID group local/gran/vtk N FILE compute-ID`: the contacts of a pair/gran/local or
// wall/gran/local compute (which must write `pos`) as a legacy VTK polydata file that ParaView
// shows as force chains, laid out as LIGGGHTS 3.8 writes it (VTK 5.1 ASCII): one line per
// contact from pos1 to pos2 (the two centres; walls: the contact point and the centre), points
// as float, and cell data fields vel1 vel2 id1 id2 force force_normal force_tangential torque
// contact_area delta, those the compute writes, as double with 11 significant digits.

#include <fmt/format.h>

#include <string>

#include "io/dump_args.h"
#include "io/dump_base.h"

namespace servodem::io {

class DumpLocalGranVtk : public Dump {
 public:
  DumpLocalGranVtk(DumpSettings settings, std::string compute_id)
      : Dump(std::move(settings)), compute_id_(std::move(compute_id)) {}

 protected:
  void write_snapshot(core::Simulation& sim, const std::string& path) override;

 private:
  std::string compute_id_;
  fmt::memory_buffer text_;
};

std::unique_ptr<Dump> make_dump_local_gran_vtk(DumpArgs& a);

}  // namespace servodem::io
