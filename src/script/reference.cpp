#include "script/reference.h"

#include "util/strings.h"

namespace servodem::script {

std::optional<Reference> parse_reference(std::string_view word) {
  if (word.size() < 2 || word[1] != '_' || (word[0] != 'c' && word[0] != 'f' && word[0] != 'v'))
    return std::nullopt;
  Reference r;
  r.prefix = word[0];
  const std::string rest(word.substr(2));
  const auto open = rest.find('[');
  if (open == std::string::npos) {
    r.id = rest;
    return r;
  }
  r.id = rest.substr(0, open);
  const auto n = parse_integer(rest.substr(open + 1, rest.size() - open - 2));
  if (rest.back() != ']' || !n || *n < 1)
    r.well_formed = false;
  else
    r.index = static_cast<int>(*n);
  return r;
}

}  // namespace servodem::script
