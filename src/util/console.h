#pragma once
// The two places a run writes text: the screen (stdout) and the log file. Every layer
// writes through one Console so `-screen none`, `-log none`, `log FILE` and `echo` apply
// uniformly, and so a failing run still leaves a flushed log.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "util/output_file.h"
#include "util/source.h"

namespace servodem {

/// `text` located at `where`: "file:line:col: text", then the source line and a caret line
/// (no trailing newline); `text` alone when the span has no file.
std::string located_text(const SourceSpan& where, std::string_view text);

class Console {
 public:
  Console() = default;
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  void set_screen(std::FILE* screen) { screen_ = screen; }  ///< nullptr: `-screen none`
  std::FILE* screen() const { return screen_; }
  /// Opens (or with append, appends to) the log file; "none" closes it. Throws an io error.
  /// `opened_at` is the `log` command's file word (nullopt: `-log` on the command line).
  void open_log(const std::string& path, bool append,
                std::optional<SourceSpan> opened_at = std::nullopt);
  /// Closes the log; throws Error(io) if its last writes fail.
  void close_log();
  bool has_log() const { return log_.is_open(); }
  /// The step named when a write to the log fails (the simulation's counter; nullptr: none).
  void set_step_source(const std::int64_t* step);
  const std::int64_t* step_source() const { return step_; }
  const std::string& log_path() const { return log_path_; }

  /// Writes to stdout. When the screen fails (closed pipe, `| head`), the run goes on without
  /// it and the log says so.
  void to_screen(std::string_view text);
  /// Writes to the log; the first failure throws Error(io), later writes are dropped.
  void to_log(std::string_view text);
  void to_both(std::string_view text) {
    to_screen(text);
    to_log(text);
  }
  /// "WARNING: …" to both, as LIGGGHTS prints warnings; also counted.
  void warning(std::string_view text);
  int warning_count() const { return warnings_; }
  /// A warning about a script word: "WARNING: file:line:col: text", the line and a caret.
  void warning_at(const SourceSpan& where, std::string_view text) {
    warning(located_text(where, text));
  }
  /// A note printed at the first use of `kind` only ("file:line:col: note: text", one line,
  /// to both); later uses of the same kind print nothing. Not counted as a warning. Returns
  /// whether it printed.
  bool note_once(std::string_view kind, const SourceSpan& where, std::string_view text);
  /// Records `kind`; true at its first use only (note_once's kinds too). For a warning once
  /// per kind: `if (console.first_use(kind)) sim.warn(text)`.
  bool first_use(std::string_view kind);
  /// The note for servodem-only syntax, once per kind (e.g. "mode adaptive", "f_ID[13..16]"):
  /// "file:line:col: note: servodem extension: LIGGGHTS 3.8 rejects this (kind)".
  bool extension_note(std::string_view kind, const SourceSpan& where);
  /// A warning that must not interrupt a thermo block: kept until flush_deferred().
  void deferred_warning(std::string text) { deferred_.push_back(std::move(text)); }
  /// Prints the deferred warnings (between thermo blocks).
  void flush_deferred();
  /// Flushes the screen and the log; a log failure throws Error(io).
  void flush();

 private:
  void screen_failed(int err);

  std::FILE* screen_ = stdout;
  OutputFile log_;
  const std::int64_t* step_ = nullptr;
  std::string log_path_;
  int warnings_ = 0;
  std::vector<std::string> deferred_;
  std::set<std::string, std::less<>> noted_;  // kinds that note_once printed
};

}  // namespace servodem
