#include "util/output_file.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <utility>

#include "util/error.h"

namespace servodem {

OutputFile::OutputFile(std::string path, bool append, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  file_ = std::fopen(path_.c_str(), append ? "a" : "w");
  if (!file_) io_error(fmt::format("cannot open {} '{}': {}", what_, path_, std::strerror(errno)));
}

OutputFile::~OutputFile() { close_quietly(); }

OutputFile::OutputFile(OutputFile&& other) noexcept { *this = std::move(other); }

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this == &other) return *this;
  close_quietly();
  file_ = std::exchange(other.file_, nullptr);
  path_ = std::move(other.path_);
  what_ = std::move(other.what_);
  opened_at_ = std::move(other.opened_at_);
  origin_ = std::move(other.origin_);
  step_ = other.step_;
  failed_ = other.failed_;
  return *this;
}

void OutputFile::set_origin(std::optional<SourceSpan> opened_at, std::string origin) {
  if (opened_at && !opened_at->valid()) opened_at.reset();
  opened_at_ = std::move(opened_at);
  origin_ = std::move(origin);
}

void OutputFile::fail(int err, const char* during) {
  failed_ = true;
  // The stream is useless now; closing it releases the descriptor (its error is the same).
  close_quietly();
  std::string message =
      fmt::format("cannot write {} '{}': {} ({})", what_, path_,
                  err != 0 ? std::strerror(err) : "the write stopped short", during);
  if (step_) message += fmt::format(" at step {}", *step_);
  std::vector<std::string> notes;
  if (!opened_at_ && !origin_.empty())
    notes.push_back(fmt::format("the file was given by {}", origin_));
  if (opened_at_) notes.push_back("the file was opened by the line shown");
  throw Error(ErrorKind::io, message, opened_at_, std::move(notes));
}

void OutputFile::write(std::string_view text) { write(text.data(), text.size()); }

void OutputFile::write(const void* data, std::size_t n) {
  if (!file_ || failed_) return;
  errno = 0;
  if (std::fwrite(data, 1, n, file_) != n || std::ferror(file_)) fail(errno, "while writing");
}

void OutputFile::check() {
  if (file_ && !failed_ && std::ferror(file_)) fail(errno, "while writing");
}

void OutputFile::flush() {
  if (!file_ || failed_) return;
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail(errno, "while flushing");
}

void OutputFile::close() {
  if (!file_ || failed_) return;
  flush();
  std::FILE* f = std::exchange(file_, nullptr);
  errno = 0;
  if (std::fclose(f) != 0) fail(errno, "while closing");
}

void OutputFile::close_quietly() {
  if (file_) std::fclose(std::exchange(file_, nullptr));
}

}  // namespace servodem
