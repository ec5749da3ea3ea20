#pragma once
// The fix style table: one row per `fix ID group STYLE`, each pointing at the factory in the
// file named after the style (`wall/gran` → wall_gran.cpp).

#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "script/style_table.h"

namespace servodem::fix {

using FixStyles = script::StyleTable<FixFactory>;

/// A new table of the fix styles servodem has.
FixStyles fix_styles();

/// Fix styles of LIGGGHTS 3.8 that servodem does not have yet (for the error that says so).
const std::vector<std::string>& liggghts_only_fix_styles();

}  // namespace servodem::fix
