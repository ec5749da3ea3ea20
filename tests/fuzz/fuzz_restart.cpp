// libFuzzer target: arbitrary bytes as a restart file (framing, checksums, every section
// reader, the fixes' restart state). See fuzz_entry.h.
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  servodem::fuzz::run_restart(data, size);
  return 0;
}
