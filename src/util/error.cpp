#include "util/error.h"

#include <fmt/format.h>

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

std::string location_string(const SourceSpan& span) {
  if (!span.valid()) return {};
  return fmt::format("{}:{}:{}", span.file->name, span.line, span.column);
}

std::string caret_excerpt(const SourceSpan& span) {
  if (!span.valid() || span.line > static_cast<int>(span.file->lines.size())) return {};
  const std::string& text = span.file->lines[static_cast<std::size_t>(span.line - 1)];
  std::string caret;
  const std::size_t col = static_cast<std::size_t>(span.column > 0 ? span.column - 1 : 0);
  for (std::size_t i = 0; i < col && i < text.size(); ++i) caret += (text[i] == '\t') ? '\t' : ' ';
  caret += '^';
  const int extra = span.length > 1 ? span.length - 1 : 0;
  for (int i = 0; i < extra && col + 1 + static_cast<std::size_t>(i) < text.size() + 1; ++i)
    caret += '~';
  return fmt::format("{}\n{}\n", text, caret);
}

std::string Error::format() const {
  std::string out;
  if (where_ && where_->valid()) {
    out = fmt::format("{}: error: {}\n", location_string(*where_), message_);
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
    out = fmt::format("error: {}\n", message_);
  }
  for (const auto& note : notes_) out += fmt::format("note: {}\n", note);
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
