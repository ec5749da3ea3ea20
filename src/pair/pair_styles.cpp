#include "pair/pair_styles.h"

#include "pair/pair_gran.h"

namespace servodem::pair {

namespace {

std::unique_ptr<core::PairStyle> make_pair_none(script::ArgReader& args) {
  args.expect_end();
  return nullptr;
}

}  // namespace

PairStyles pair_styles() {
  return {
      {"gran", make_pair_gran},
      {"none", make_pair_none},
  };
}

const std::vector<std::string>& liggghts_only_pair_styles() {
  static const std::vector<std::string> names = {"hybrid", "hybrid/overlay", "soft"};
  return names;
}

}  // namespace servodem::pair
