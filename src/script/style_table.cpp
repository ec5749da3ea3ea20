#include "script/style_table.h"

#include <fmt/format.h>
#include <algorithm>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::script {

void unknown_style(const Word& word, const std::string& message, std::string_view kind,
                   const std::vector<std::string>& names,
                   const std::vector<std::string>& liggghts_names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const bool in_liggghts =
      std::find(liggghts_names.begin(), liggghts_names.end(), word.text) != liggghts_names.end();
  const std::string text = in_liggghts
                               ? fmt::format("LIGGGHTS 3.8 has '{}{}{}'; servodem does not yet",
                                             kind, kind.empty() ? "" : " ", word.text)
                               : message + did_you_mean(word.text, names);
  throw Error(ErrorKind::script, text, word.span, {"allowed: " + list});
}

std::string expected_got(const ArgReader& args, std::string_view what) {
  return fmt::format("expected {} after '{}', got '{}'", what, args.previous().text,
                     args.peek().text);
}

}  // namespace servodem::script
