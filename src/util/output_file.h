#pragma once
// A text output file (the log, `-thermo`/`thermo_log`, `fix print`, dumps) whose every write,
// flush and close is checked. The first failure throws Error(io) naming the file, the script
// line that opened it and the step, so a full disk ends the run with exit 5 instead of leaving
// a silently cut file.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "util/source.h"

namespace servodem {

class OutputFile {
 public:
  OutputFile() = default;
  /// Opens `path` for writing (truncated) or appending. `what` names it in messages ("log
  /// file", "thermo log"). Throws Error(io) "cannot open WHAT 'PATH': reason".
  OutputFile(std::string path, bool append, std::string what);
  /// Closes without throwing (a failure then is the caller's to find with close()).
  ~OutputFile();
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Where the file was asked for: the script word (errors point at it) or, without one, a
  /// phrase such as "-log on the command line".
  void set_origin(std::optional<SourceSpan> opened_at, std::string origin = {});
  /// What messages call the file ("fix pr print file").
  void set_what(std::string what) { what_ = std::move(what); }
  /// The step counter named in messages (the simulation's; nullptr: none).
  void set_step_source(const std::int64_t* step) { step_ = step; }

  bool is_open() const { return file_ != nullptr; }
  /// Whether a write failed (later writes are dropped; the error was thrown once).
  bool failed() const { return failed_; }
  const std::string& path() const { return path_; }
  /// The stream, for printf-style writers; check() after using it.
  std::FILE* handle() const { return file_; }

  /// Writes `text`; throws Error(io) on the first failure.
  void write(std::string_view text);
  /// Writes `n` bytes.
  void write(const void* data, std::size_t n);
  /// Throws if the stream is in error (after direct use of handle()).
  void check();
  void flush();
  /// Flushes and closes; throws Error(io) if either fails.
  void close();
  /// Closes and ignores failures (error paths, destructors).
  void close_quietly();

 private:
  [[noreturn]] void fail(int err, const char* during);

  std::FILE* file_ = nullptr;
  std::string path_, what_;
  std::optional<SourceSpan> opened_at_;
  std::string origin_;
  const std::int64_t* step_ = nullptr;
  bool failed_ = false;
};

}  // namespace servodem
