#include "e2e_support.h"

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace e2e {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path p = fs::temp_directory_path() / ("servodem-e2e-" + std::to_string(rd()));
    if (fs::create_directory(p)) {
      path_ = p;
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void TempDir::write(const std::string& name, const std::string& text) const {
  fs::create_directories((path_ / name).parent_path());
  std::ofstream(path_ / name, std::ios::binary) << text;
}

std::string TempDir::read(const std::string& name) const {
  std::ifstream in(path_ / name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool TempDir::exists(const std::string& name) const { return fs::exists(path_ / name); }

void TempDir::copy_from_repo(const std::string& repo_path, const std::string& name) const {
  const fs::path src = fs::path(repo_root()) / repo_path;
  const fs::path dst = path_ / (name.empty() ? src.filename().string() : name);
  fs::create_directories(dst.parent_path());
  fs::copy_file(src, dst, fs::copy_options::overwrite_existing);
}

std::string binary() { return SERVODEM_BINARY; }
std::string repo_root() { return SERVODEM_SOURCE_DIR; }
std::string shared_root() {
  // The public reference scenes (servo_plate with LIGGGHTS 3.8's results) live in the
  // repository, so these tests run from a fresh clone (and fail, not skip, if it is broken).
  return (fs::path(SERVODEM_SOURCE_DIR) / "tests" / "data").string();
}

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

RunResult run(const TempDir& dir, const std::vector<std::string>& args,
              const std::string& stdin_text) {
  const fs::path in = dir.path() / ".stdin", out = dir.path() / ".stdout",
                 err = dir.path() / ".stderr";
  std::ofstream(in, std::ios::binary) << stdin_text;
  std::fflush(nullptr);  // the child must not repeat our buffered output
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.path().c_str()) != 0) _exit(127);
    if (!freopen(in.c_str(), "r", stdin) || !freopen(out.c_str(), "w", stdout) ||
        !freopen(err.c_str(), "w", stderr))
      _exit(127);
    std::vector<char*> argv;
    std::string bin = binary();
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  if (fs::exists(dir.path() / "log.servodem")) r.log = slurp(dir.path() / "log.servodem");
  return r;
}

int ThermoBlock::column(const std::string& name) const {
  // The header names c_/f_/v_ keywords as LIGGGHTS does: up to 8 characters after the prefix.
  const bool reference =
      name.size() > 2 && name[1] == '_' && (name[0] == 'c' || name[0] == 'f' || name[0] == 'v');
  const std::string header = reference ? name.substr(2, 8) : name;
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == header) return static_cast<int>(k);
  return -1;
}

std::vector<ThermoBlock> thermo_blocks(const std::string& log) {
  std::vector<ThermoBlock> blocks;
  std::istringstream in(log);
  std::string line;
  bool header_next = false, in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("Memory usage per processor", 0) == 0) {
      header_next = true;
      continue;
    }
    if (header_next) {
      ThermoBlock b;
      std::istringstream w(line);
      std::string name;
      while (w >> name) b.columns.push_back(name);
      blocks.push_back(b);
      header_next = false;
      in_block = true;
      continue;
    }
    if (in_block) {
      if (line.rfind("Loop time", 0) == 0) {
        in_block = false;
        continue;
      }
      std::istringstream w(line);
      std::vector<double> row;
      double v;
      while (w >> v) row.push_back(v);
      // Messages printed during the run (insertion reports, warnings) are not rows.
      if (row.size() == blocks.back().columns.size() && w.eof()) blocks.back().rows.push_back(row);
    }
  }
  return blocks;
}

std::vector<std::string> thermo_row_lines(const std::string& log) {
  std::vector<std::string> rows;
  std::istringstream in(log);
  std::string line;
  bool header_next = false, in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("Memory usage per processor", 0) == 0) {
      header_next = true;
    } else if (header_next) {
      header_next = false;
      in_block = true;
    } else if (in_block) {
      if (line.rfind("Loop time", 0) == 0)
        in_block = false;
      else if (line.rfind("INFO:", 0) != 0 && line.rfind(" - a total of", 0) != 0 &&
               line.rfind("WARNING:", 0) != 0)
        rows.push_back(line);  // not a message printed during the run
    }
  }
  return rows;
}

}  // namespace e2e
