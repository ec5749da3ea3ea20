#pragma once
// The dump style table: one row per `dump ID group STYLE N FILE …`, each pointing at the
// factory in the file named after the style (`mesh/stl` → dump_mesh_stl.cpp).

#include <string>
#include <vector>

#include "io/dump_args.h"
#include "script/style_table.h"

namespace servodem::io {

using DumpStyles = script::StyleTable<DumpFactory>;

/// A new table of the dump styles servodem has.
DumpStyles dump_styles();
/// Dump styles of LIGGGHTS 3.8 that servodem does not have yet.
const std::vector<std::string>& liggghts_only_dump_styles();

}  // namespace servodem::io
