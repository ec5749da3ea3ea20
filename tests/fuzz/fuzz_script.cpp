// libFuzzer target: arbitrary bytes as a script (lexer, substitution, formulas, every
// command's arguments, short runs). See fuzz_entry.h for the sandbox and the limits.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  servodem::fuzz::run_script(data, size);
  return 0;
}
