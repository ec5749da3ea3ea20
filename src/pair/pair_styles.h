#pragma once
// The pair style table: one row per `pair_style STYLE …`. `none` removes the pair style (its
// factory gives nullptr).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/style.h"
#include "script/args.h"
#include "script/style_table.h"

namespace servodem::pair {

/// Reads the words after the style name and builds the pair style (nullptr: none).
using PairFactory = std::function<std::unique_ptr<core::PairStyle>(script::ArgReader&)>;
using PairStyles = script::StyleTable<PairFactory>;

/// A new table of the pair styles servodem has.
PairStyles pair_styles();
/// Pair styles of LIGGGHTS 3.8 that servodem does not have yet.
const std::vector<std::string>& liggghts_only_pair_styles();

}  // namespace servodem::pair
