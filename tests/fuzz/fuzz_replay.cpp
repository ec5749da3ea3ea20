// Replays fuzz inputs without libFuzzer (the regression test of every compiler):
//   fuzz_replay script|restart|mesh FILE_OR_FOLDER...
//   fuzz_replay make-restart-seeds FOLDER      (writes the restart seed corpus)
// Feeds each file (each file of a folder, in name order) to the same entry function as the
// fuzz target. A finding aborts, so the test fails on the first input that crashes.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entry.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "make-restart-seeds") == 0) {
    servodem::fuzz::write_restart_seeds(argv[2]);
    return 0;
  }
  const std::string kind = argc >= 2 ? argv[1] : "";
  if (argc < 3 || (kind != "script" && kind != "restart" && kind != "mesh")) {
    std::fprintf(stderr, "usage: fuzz_replay script|restart|mesh FILE_OR_FOLDER...\n");
    return 1;
  }
  std::vector<fs::path> files;
  for (int k = 2; k < argc; ++k) {
    // Absolute: the entry functions change the working directory to their sandbox.
    const fs::path p = fs::absolute(argv[k]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "fuzz_replay: cannot read %s\n", f.c_str());
      return 1;
    }
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::fprintf(stderr, "replay %s (%zu bytes)\n", f.c_str(), bytes.size());
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    if (kind == "script")
      servodem::fuzz::run_script(data, bytes.size());
    else if (kind == "restart")
      servodem::fuzz::run_restart(data, bytes.size());
    else
      servodem::fuzz::run_mesh(data, bytes.size());
  }
  std::fprintf(stderr, "fuzz_replay: %zu input(s), no finding\n", files.size());
  return 0;
}
