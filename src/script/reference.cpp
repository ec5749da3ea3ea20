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

std::string missing_thermo_keyword_hint(std::string_view keyword) {
  const std::string_view pressures[] = {"press", "pxx", "pyy", "pzz", "pxy", "pxz", "pyz"};
  const std::string_view energies[] = {"evdwl", "ecoul", "epair", "ebond", "eangle",  "edihed",
                                       "eimp",  "emol",  "elong", "etail", "enthalpy"};
  const std::string none = "; LIGGGHTS 3.8 has no such keyword for granular scripts";
  if (keyword == "pe")
    return none +
           ": use c_ID of `compute ID all pe` (with `fix_modify GRAVITY-ID energy yes` it "
           "holds gravity's potential energy)";
  if (keyword == "etotal")
    return none + ": use a variable `equal ke+c_ID` with `compute ID all pe`";
  if (keyword == "temp") return none + ": use c_ID of `compute ID all temp`";
  for (std::string_view p : pressures)
    if (keyword == p)
      return none + ": sum the columns of `compute ID all stress/atom` with compute reduce";
  for (std::string_view e : energies)
    if (keyword == e) return none + ": use c_ID of `compute ID all pe`";
  return {};
}

}  // namespace servodem::script
