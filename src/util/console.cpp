#include "util/console.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>

#include "util/error.h"

namespace servodem {

Console::~Console() { close_log(); }

void Console::open_log(const std::string& path, bool append) {
  close_log();
  if (path == "none") return;
  std::FILE* file = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file) io_error(fmt::format("cannot open log file '{}': {}", path, std::strerror(errno)));
  log_ = file;
  log_path_ = path;
}

void Console::close_log() {
  if (log_) std::fclose(log_);
  log_ = nullptr;
  log_path_.clear();
}

void Console::to_screen(std::string_view text) {
  if (screen_) std::fwrite(text.data(), 1, text.size(), screen_);
}

void Console::to_log(std::string_view text) {
  if (log_) std::fwrite(text.data(), 1, text.size(), log_);
}

void Console::warning(std::string_view text) {
  ++warnings_;
  to_both(fmt::format("WARNING: {}\n", text));
}

bool Console::note_once(std::string_view kind, const SourceSpan& where, std::string_view text) {
  if (!first_use(kind)) return false;
  const std::string at = location_string(where);
  to_both(at.empty() ? fmt::format("note: {}\n", text) : fmt::format("{}: note: {}\n", at, text));
  return true;
}

bool Console::first_use(std::string_view kind) {
  if (noted_.find(kind) != noted_.end()) return false;
  noted_.emplace(kind);
  return true;
}

bool Console::extension_note(std::string_view kind, const SourceSpan& where) {
  return note_once(kind, where,
                   fmt::format("servodem extension: LIGGGHTS 3.8 rejects this ({})", kind));
}

std::string located_text(const SourceSpan& where, std::string_view text) {
  const std::string at = location_string(where);
  if (at.empty()) return std::string(text);
  std::string out = fmt::format("{}: {}\n{}", at, text, caret_excerpt(where));
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

void Console::flush_deferred() {
  for (const auto& w : deferred_) warning(w);
  deferred_.clear();
}

void Console::flush() {
  if (screen_) std::fflush(screen_);
  if (log_) std::fflush(log_);
}

}  // namespace servodem
