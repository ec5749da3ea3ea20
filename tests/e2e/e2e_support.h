#pragma once
// End-to-end tests run the real servodem binary on scripts in a fresh temporary folder and
// look at its exit code, screen, log and files.

#include <filesystem>
#include <string>
#include <vector>

namespace e2e {

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
  std::string log;  ///< log.servodem (empty if none)
};

/// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Writes a file relative to the folder.
  void write(const std::string& name, const std::string& text) const;
  std::string read(const std::string& name) const;
  bool exists(const std::string& name) const;
  /// Copies a file from the source tree (path relative to the repo root).
  void copy_from_repo(const std::string& repo_path, const std::string& name = "") const;

 private:
  std::filesystem::path path_;
};

/// Path of the servodem binary under test.
std::string binary();
/// Path of the repo root (for examples and shared data).
std::string repo_root();
/// Path of the folder that holds the reference scenes (tests/data, with scenes/servo_plate).
std::string shared_root();

/// Runs `servodem ARGS` in `dir` with standard input from `stdin_text`.
RunResult run(const TempDir& dir, const std::vector<std::string>& args,
              const std::string& stdin_text = "");

/// One thermo block: the header's column names and the numeric rows.
struct ThermoBlock {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Column index by keyword (`KinEng`, or `f_servo[3]` for the header's `servo[3]`), -1 if
  /// missing.
  int column(const std::string& name) const;
};
/// Parses the thermo blocks of a log (lines after "Memory usage per processor" up to "Loop time").
std::vector<ThermoBlock> thermo_blocks(const std::string& log);
/// The raw row lines of the thermo blocks (for exact digit comparisons).
std::vector<std::string> thermo_row_lines(const std::string& log);

}  // namespace e2e
