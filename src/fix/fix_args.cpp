#include "fix/fix_args.h"

#include <fmt/format.h>

#include "util/strings.h"

namespace servodem::fix {

std::uint32_t group_bit_or_error(const core::Simulation& sim, const script::Word& word,
                                 script::ArgReader& args) {
  const std::uint32_t bit = sim.groups.bit(word.text);
  if (!bit)
    args.fail(word, fmt::format("unknown group '{}'{}", word.text,
                                did_you_mean(word.text, sim.groups.names())));
  return bit;
}

}  // namespace servodem::fix
