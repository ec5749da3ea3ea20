#include "io/dump_xyz.h"

#include <fmt/format.h>

#include "compute/particle_fields.h"

namespace servodem::io {

namespace {

std::vector<DumpColumn> xyz_columns() {
  std::vector<DumpColumn> out;
  for (const char* name : {"type", "x", "y", "z"})
    out.push_back({name, compute::is_integer_field(name), compute::field_source(name)});
  return out;
}

}  // namespace

DumpXyz::DumpXyz(DumpSettings settings) : DumpCustom(std::move(settings), xyz_columns()) {
  trailing_space_ = false;
}

std::string DumpXyz::header(const core::Simulation& sim, std::size_t count) const {
  return fmt::format("{}\nAtoms. Timestep: {}\n", count, sim.step);
}

std::unique_ptr<Dump> make_dump_xyz(DumpArgs& a) {
  // LIGGGHTS' xyz takes no fields: type and position are its columns.
  if (!a.args.done())
    a.args.fail(a.args.peek(), fmt::format("dump xyz takes no fields after the file name, got '{}'",
                                           a.args.peek().text));
  DumpSettings s = a.settings;
  s.sort_by_id = true;
  return std::make_unique<DumpXyz>(std::move(s));
}

}  // namespace servodem::io
