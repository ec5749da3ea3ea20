#pragma once
// The restart tests' shared helper: a simulation's restart file as bytes, written through the
// real writer to a temporary file (removed again), so tests can cut, flip and splice it.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "io/restart.h"

namespace servodem::testing {

/// A name in the temp folder unique to this process.
inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "." + std::to_string(::getpid())))
      .string();
}

/// The bytes of a restart file of `sim` (program version "servodem test").
inline std::vector<std::uint8_t> image_of(const core::Simulation& sim) {
  const std::string path = temp_path("restart_image");
  io::write_restart_file(path, io::collect_restart_state(sim, "servodem test"));
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
  std::filesystem::remove(path);
  return bytes;
}

}  // namespace servodem::testing
