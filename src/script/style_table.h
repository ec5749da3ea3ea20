#pragma once
// Style tables: one per kind of style (command, fix, compute, region, dump, pair), each a plain
// map from the script name to the factory in the file named after the style. The program owns
// the tables (no global registry); the same table gives "did you mean" and the allowed list,
// and a list beside it names the LIGGGHTS 3.8 styles servodem does not have yet.

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "script/args.h"
#include "script/word.h"

namespace servodem::script {

/// Script style name → factory.
template <class Factory>
using StyleTable = std::map<std::string, Factory, std::less<>>;

/// The names of a table, in its (sorted) order.
template <class Factory>
std::vector<std::string> style_names(const StyleTable<Factory>& table) {
  std::vector<std::string> names;
  names.reserve(table.size());
  for (const auto& row : table) names.push_back(row.first);
  return names;
}

/// A script error at `word` for a style no row has: `message` and a did-you-mean, or, for a
/// name in `liggghts_names`, "LIGGGHTS 3.8 has '<kind> <name>'; servodem does not yet"; a note
/// lists `names`. `kind` is "fix", "compute", … ("" for commands).
[[noreturn]] void unknown_style(const Word& word, const std::string& message, std::string_view kind,
                                const std::vector<std::string>& names,
                                const std::vector<std::string>& liggghts_names);

/// "expected <what> after '<previous word>', got '<next word>'" (precondition !args.done()).
std::string expected_got(const ArgReader& args, std::string_view what);

/// Reads a style name from `args` and returns its row; for an unknown one "expected <what> after
/// '<previous word>', got '<word>'" as ArgReader::choice says it (see unknown_style).
template <class Factory>
const Factory& read_style(ArgReader& args, std::string_view what, std::string_view kind,
                          const StyleTable<Factory>& table,
                          const std::vector<std::string>& liggghts_names) {
  if (args.done()) args.fail_expected(what);
  const Word& w = args.peek();
  const auto it = table.find(w.text);
  if (it == table.end())
    unknown_style(w, expected_got(args, what), kind, style_names(table), liggghts_names);
  args.next(what);
  return it->second;
}

}  // namespace servodem::script
