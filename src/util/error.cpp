#include "util/error.h"

#include <fmt/format.h>

#include <string_view>

namespace servodem {

int exit_code_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::script:
      return exit_code::script;
    case ErrorKind::setup:
      return exit_code::setup;
    case ErrorKind::runtime:
      return exit_code::runtime;
    case ErrorKind::io:
      return exit_code::io;
  }
  return exit_code::internal;
}

Error::Error(ErrorKind kind, std::string message, std::optional<SourceSpan> where,
             std::vector<std::string> notes)
    : std::runtime_error(message),
      kind_(kind),
      message_(std::move(message)),
      where_(std::move(where)),
      notes_(std::move(notes)) {}

namespace {

// Control bytes (a NUL, a terminal escape sequence) shown as \xNN, so an error never sends a
// script's raw escape sequences to the terminal; tabs (and newlines where kept) stay.
bool is_control(unsigned char c, bool keep_newline) {
  return (c < 0x20 && c != '\t' && !(keep_newline && c == '\n')) || c == 0x7f;
}

}  // namespace

std::string printable(std::string_view text, bool keep_newline) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (is_control(c, keep_newline))
      out += fmt::format("\\x{:02x}", c);
    else
      out += ch;
  }
  return out;
}

std::string location_string(const SourceSpan& span) {
  if (!span.valid()) return {};
  return fmt::format("{}:{}:{}", span.file->name, span.line, span.column);
}

std::string caret_excerpt(const SourceSpan& span) {
  if (!span.valid() || span.line > static_cast<int>(span.file->lines.size())) return {};
  const std::string& text = span.file->lines[static_cast<std::size_t>(span.line - 1)];
  std::string caret;
  const std::size_t col = static_cast<std::size_t>(span.column > 0 ? span.column - 1 : 0);
  // An escaped byte takes four columns on the screen.
  const auto width = [](char c) {
    return is_control(static_cast<unsigned char>(c), false) ? 4 : 1;
  };
  for (std::size_t i = 0; i < col && i < text.size(); ++i)
    caret += (text[i] == '\t') ? std::string(1, '\t') : std::string(width(text[i]), ' ');
  caret += '^';
  const int extra = span.length > 1 ? span.length - 1 : 0;
  for (int i = 0; i < extra && col + 1 + static_cast<std::size_t>(i) < text.size() + 1; ++i) {
    const std::size_t at = col + 1 + static_cast<std::size_t>(i);
    caret += std::string(at < text.size() ? width(text[at]) : 1, '~');
  }
  return fmt::format("{}\n{}\n", printable(text, false), caret);
}

std::string Error::format() const {
  std::string out;
  if (where_ && where_->valid()) {
    out = fmt::format("{}: error: {}\n", printable(location_string(*where_), false),
                      printable(message_, true));
    out += caret_excerpt(*where_);
    if (const auto& origin = where_->origin) {
      if (origin->defined_file)
        out += fmt::format("note: expanded from '{}'; variable '{}' defined at {}:{}:{}\n",
                           origin->reference, origin->variable, origin->defined_file->name,
                           origin->defined_line, origin->defined_column);
      else
        out += fmt::format("note: expanded from '{}'; variable '{}' set on the command line\n",
                           origin->reference, origin->variable);
    }
  } else {
    out = fmt::format("error: {}\n", printable(message_, true));
  }
  for (const auto& note : notes_) out += fmt::format("note: {}\n", printable(note, true));
  return out;
}

void script_error(const SourceSpan& where, const std::string& message) {
  throw Error(ErrorKind::script, message, where);
}
void setup_error(const std::string& message, std::optional<SourceSpan> where) {
  throw Error(ErrorKind::setup, message, std::move(where));
}
void runtime_error(const std::string& message) { throw Error(ErrorKind::runtime, message); }
void io_error(const std::string& message) { throw Error(ErrorKind::io, message); }

}  // namespace servodem
