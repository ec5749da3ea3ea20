#pragma once
// Errors for the whole program. Each kind maps to its own exit code (see man/servodem.1).
// A script error points at a word of the script; a setup error names the command that
// defined the offending object; runtime and I/O errors say what happened and where.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "util/source.h"

namespace servodem {

enum class ErrorKind { script, setup, runtime, io };

/// Process exit codes, documented in man/servodem.1.
namespace exit_code {
inline constexpr int success = 0;
inline constexpr int usage = 1;        ///< bad command line
inline constexpr int script = 2;       ///< the script has a syntax or argument error
inline constexpr int setup = 3;        ///< the script is well formed but the setup is inconsistent
inline constexpr int runtime = 4;      ///< the simulation failed while running (NaN, lost atoms…)
inline constexpr int io = 5;           ///< a file could not be read or written
inline constexpr int interrupted = 6;  ///< stopped by SIGINT or SIGTERM
inline constexpr int internal = 70;    ///< a bug in servodem
}  // namespace exit_code

int exit_code_for(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, std::optional<SourceSpan> where = std::nullopt,
        std::vector<std::string> notes = {});

  ErrorKind kind() const { return kind_; }
  const std::string& message() const { return message_; }
  const std::optional<SourceSpan>& where() const { return where_; }
  const std::vector<std::string>& notes() const { return notes_; }
  Error& add_note(std::string note) {
    notes_.push_back(std::move(note));
    return *this;
  }

  /// `file:line:col: error: message`, the physical line, a caret line and notes.
  std::string format() const;

 private:
  ErrorKind kind_;
  std::string message_;
  std::optional<SourceSpan> where_;
  std::vector<std::string> notes_;
};

/// Shorthands that read like the failure they describe.
[[noreturn]] void script_error(const SourceSpan& where, const std::string& message);
[[noreturn]] void setup_error(const std::string& message,
                              std::optional<SourceSpan> where = std::nullopt);
[[noreturn]] void runtime_error(const std::string& message);
[[noreturn]] void io_error(const std::string& message);

/// Runs `f`; an Error it throws without a location is thrown again at `where`, its message
/// after `prefix` and its notes kept (a file that cannot be read points at the word that named
/// it). One with a location passes.
template <typename F>
auto at_location(const SourceSpan& where, F&& f, const std::string& prefix = "") {
  try {
    return f();
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(e.kind(), prefix + e.message(), where, e.notes());
  }
}

/// `text` with control bytes (NUL, ESC, DEL; not tabs, nor newlines if `keep_newline`) shown
/// as \xNN: what a script contains reaches the terminal as text, never as escape sequences.
std::string printable(std::string_view text, bool keep_newline = false);

/// The source line and a caret line under `span`, tabs kept so the caret aligns.
std::string caret_excerpt(const SourceSpan& span);

/// `file:line:col` of a span (or "" when it has none).
std::string location_string(const SourceSpan& span);

}  // namespace servodem
