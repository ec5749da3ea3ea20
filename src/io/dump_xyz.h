#pragma once
// `dump ID group xyz N FILE`: the XYZ layout LIGGGHTS 3.8 writes, per snapshot
//   <number of particles>
//   Atoms. Timestep: <step>
//   <type> <x> <y> <z>          (one line per particle; %d and %g, positions [m])
// sorted by particle id unless `dump_modify sort off` (LIGGGHTS' default for xyz). A single
// file collects every snapshot, one after the other; a `*` makes one file per snapshot.

#include <memory>
#include <string>

#include "io/dump_args.h"
#include "io/dump_custom.h"

namespace servodem::io {

class DumpXyz : public DumpCustom {
 public:
  explicit DumpXyz(DumpSettings settings);
  std::string header(const core::Simulation& sim, std::size_t count) const override;
};

std::unique_ptr<Dump> make_dump_xyz(DumpArgs& a);

}  // namespace servodem::io
