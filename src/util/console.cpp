#include "util/console.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>

#include "util/error.h"
#include "util/status_line.h"

namespace servodem {

Console::~Console() { log_.close_quietly(); }

void Console::open_log(const std::string& path, bool append, std::optional<SourceSpan> opened_at) {
  close_log();
  if (path == "none") return;
  log_ = OutputFile(path, append, "log file");
  log_.set_origin(std::move(opened_at), "-log on the command line");
  log_.set_step_source(step_);
  log_path_ = path;
}

void Console::close_log() {
  log_path_.clear();
  OutputFile closing = std::move(log_);
  log_ = OutputFile();
  closing.close();
}

void Console::set_step_source(const std::int64_t* step) {
  step_ = step;
  log_.set_step_source(step);
}

void Console::to_screen(std::string_view text) {
  if (!screen_) return;
  clear_status_line();  // the screen and a terminal's stderr share one line
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), screen_) != text.size() || std::ferror(screen_))
    screen_failed(errno);
}

void Console::screen_failed(int err) {
  // A closed terminal or pipe (`| head`) must not end a long run: go on with the log alone.
  screen_ = nullptr;
  to_log(
      fmt::format("WARNING: the screen output failed ({}); the run goes on, writing the "
                  "log only\n",
                  err != 0 ? std::strerror(err) : "write error"));
}

void Console::to_log(std::string_view text) { log_.write(text); }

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
  errno = 0;
  if (screen_ && std::fflush(screen_) != 0) screen_failed(errno);
  log_.flush();
}

}  // namespace servodem
