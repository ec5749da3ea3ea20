#pragma once
// References to computed values in script words: `c_ID`, `c_ID[i]`, `f_ID[i]`, `v_name`, as
// thermo_style, dumps and per-particle inputs write them (formulas parse theirs as tokens).

#include <optional>
#include <string>
#include <string_view>

namespace servodem::script {

struct Reference {
  char prefix = 0;          ///< 'c', 'f' or 'v'
  std::string id;           ///< may be empty (`c_`, `c_[2]`): the caller says what that means
  int index = 0;            ///< the 1-based `[i]`, or 0 when there is none
  bool well_formed = true;  ///< false for a bad `[i]` (not a whole number >= 1, no `]`)
};

/// Splits a word that starts with `c_`, `f_` or `v_`; nullopt for any other word.
std::optional<Reference> parse_reference(std::string_view word);

/// For the energy, temperature and pressure keywords LIGGGHTS 3.8 lacks in granular scripts
/// (pe, etotal, temp, press, evdwl, …): "; LIGGGHTS 3.8 has none: use …" naming the computes that
/// do the job; "" for any other word.
std::string missing_thermo_keyword_hint(std::string_view keyword);

}  // namespace servodem::script
