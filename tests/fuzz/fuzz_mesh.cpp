// libFuzzer target: arbitrary bytes as a mesh file (STL ASCII and binary, OBJ, legacy VTK),
// then healing and topology. See fuzz_entry.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  servodem::fuzz::run_mesh(data, size);
  return 0;
}
