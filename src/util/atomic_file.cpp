#include "util/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <random>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "util/error.h"

namespace servodem {

namespace {

constexpr std::size_t capacity = 1 << 20;
// NAME.tmp-PID-XXXXXXXX: the pid tells whether the writer is still alive.
constexpr std::string_view tmp_infix = ".tmp-";

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string random_suffix() {
  static std::mt19937_64 engine{std::random_device{}() ^
                                (static_cast<std::uint64_t>(::getpid()) << 32)};
  return fmt::format("{:08x}", static_cast<std::uint32_t>(engine()));
}

mode_t file_mode() {
  // The mode a plain creat() would give: 0666 less the umask.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

void remove_stale_temporaries(const std::string& path) {
  const std::string target = name_of(path);
  DIR* dir = ::opendir(folder_of(path).c_str());
  if (!dir) return;
  const std::string folder = folder_of(path);
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (is_stale_temporary(name, target)) (void)::unlink((folder + "/" + name).c_str());
  }
  ::closedir(dir);
}

// Snapshots: a folder is read once per run, at its first snapshot, and the temporaries found
// there are kept by name; each later snapshot removes those of its own target. Reading the
// folder at every snapshot cost time in proportion to the files already written (a dump
// every 400 steps into one folder: quadratic in the snapshots). A temporary left by a writer
// that dies during this run stays until a later run writes its target.
void remove_stale_snapshot_temporaries(const std::string& path) {
  static std::unordered_map<std::string, std::vector<std::string>> found;  // folder → names
  const std::string folder = folder_of(path);
  auto it = found.find(folder);
  if (it == found.end()) {
    std::vector<std::string> names;
    if (DIR* dir = ::opendir(folder.c_str())) {
      while (const dirent* e = ::readdir(dir)) {
        const std::string_view name = e->d_name;
        if (name.find(tmp_infix) != std::string_view::npos) names.emplace_back(name);
      }
      ::closedir(dir);
    }
    it = found.emplace(folder, std::move(names)).first;
  }
  std::vector<std::string>& names = it->second;
  const std::string target = name_of(path);
  for (std::size_t k = 0; k < names.size();) {
    if (is_stale_temporary(names[k], target)) {
      (void)::unlink((folder + "/" + names[k]).c_str());
      names[k] = std::move(names.back());
      names.pop_back();
    } else {
      ++k;
    }
  }
}

}  // namespace

bool is_stale_temporary(const std::string& name, const std::string& target_name) {
  const std::string prefix = target_name + std::string(tmp_infix);
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == std::string::npos || dash == 0 || rest.size() - dash - 1 != 8) return false;
  long pid = 0;
  for (std::size_t k = 0; k < dash; ++k) {
    if (rest[k] < '0' || rest[k] > '9' || pid > 1'000'000'000) return false;
    pid = pid * 10 + (rest[k] - '0');
  }
  for (std::size_t k = dash + 1; k < rest.size(); ++k)
    if (!std::isxdigit(static_cast<unsigned char>(rest[k]))) return false;
  if (pid == ::getpid()) return false;  // ours: removed by the write that made it
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

AtomicFile::AtomicFile(std::string path, std::string what, Sync sync)
    : path_(std::move(path)), what_(std::move(what)), sync_(sync) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      in_place_ = true;
      fail("it is a directory");
    }
    if (S_ISSOCK(st.st_mode)) {
      in_place_ = true;
      fail("it is a socket, not a file");
    }
    in_place_ = !S_ISREG(st.st_mode);
  }
  if (in_place_ && S_ISFIFO(st.st_mode)) {
    // A named pipe is written only when something reads it: a plain open would wait forever.
    tmp_ = path_;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0 && errno == ENXIO)
      fail("it is a FIFO (named pipe) that no program reads; writing would wait forever");
    if (fd_ < 0) fail(std::strerror(errno));
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) != 0) fail(std::strerror(errno));
  } else if (in_place_) {
    tmp_ = path_;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) fail(std::strerror(errno));
  } else {
    const std::string folder = folder_of(path_);
    for (int attempt = 0;; ++attempt) {
      tmp_ = fmt::format("{}{}{}-{}", path_, tmp_infix, ::getpid(), random_suffix());
      fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
      if (fd_ >= 0) break;
      if (errno == EEXIST && attempt < 16) continue;
      const int err = errno;
      tmp_.clear();
      fail(fmt::format("cannot create a temporary file in '{}': {}", folder, std::strerror(err)));
    }
  }
  buffer_.reserve(capacity);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) abandon();
}

void AtomicFile::write(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  if (buffer_.size() + n > capacity) flush_buffer();
  if (n >= capacity) {
    std::size_t done = 0;
    while (done < n) {
      const ssize_t k = ::write(fd_, p + done, n - done);
      if (k < 0) {
        if (errno == EINTR) continue;
        fail(fmt::format("{} (after {} bytes)", std::strerror(errno), written_));
      }
      if (k == 0) fail(fmt::format("the write stopped after {} bytes", written_));
      done += static_cast<std::size_t>(k);
      written_ += static_cast<std::size_t>(k);
    }
  } else {
    buffer_.insert(buffer_.end(), p, p + n);
  }
}

void AtomicFile::flush_buffer() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t k = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (k < 0) {
      if (errno == EINTR) continue;
      fail(fmt::format("{} (after {} bytes)", std::strerror(errno), written_));
    }
    if (k == 0) fail(fmt::format("the write stopped after {} bytes", written_));
    done += static_cast<std::size_t>(k);
    written_ += static_cast<std::size_t>(k);
  }
  buffer_.clear();
}

void AtomicFile::commit() {
  flush_buffer();
  if (sync_ == Sync::disk && ::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    fail(fmt::format("{} (while flushing to disk)", std::strerror(errno)));
  if (!in_place_ && ::fchmod(fd_, file_mode()) != 0)
    fail(fmt::format("{} (while setting the mode)", std::strerror(errno)));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    if (!in_place_) ::unlink(tmp_.c_str());
    fd_ = -1;
    fail(fmt::format("{} (while closing)", std::strerror(err)));
  }
  if (in_place_) return;
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    fail(fmt::format("cannot rename '{}' to it: {}", tmp_, std::strerror(err)));
  }
  // Make the rename itself durable (best effort: not every file system allows it).
  if (sync_ == Sync::disk) {
    const int dfd = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      (void)::fsync(dfd);
      ::close(dfd);
    }
  }
  if (sync_ == Sync::disk)
    remove_stale_temporaries(path_);
  else
    remove_stale_snapshot_temporaries(path_);
}

void AtomicFile::abandon() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!in_place_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::fail(const std::string& why) {
  abandon();
  io_error(fmt::format("cannot write {} '{}': {}{}", what_, path_, why,
                       in_place_ ? "" : fmt::format("; '{}' was left as it was", path_)));
}

void write_file_atomically(const std::string& path, std::string_view text, const std::string& what,
                           Sync sync) {
  AtomicFile file(path, what, sync);
  file.write(text);
  file.commit();
}

}  // namespace servodem
