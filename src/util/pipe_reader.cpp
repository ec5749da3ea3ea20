#include "util/pipe_reader.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/error.h"
#include "util/stop_request.h"

namespace servodem::util {

namespace {

void throw_if_stop_requested(const std::string& name) {
  if (stop_requested())
    throw Interrupted(fmt::format("stopped by {} while waiting for input from '{}'",
                                  stop_reason_text(stop_reason()), name));
}

}  // namespace

std::string read_all_interruptibly(int fd, const std::string& name) {
  std::string text;
  char buffer[65536];
  for (;;) {
    throw_if_stop_requested(name);
    pollfd watched{fd, POLLIN, 0};
    // A slice short enough that a stop is answered at once to a user, long enough to cost nothing.
    const int ready = ::poll(&watched, 1, 100);
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw Error(ErrorKind::io,
                  fmt::format("cannot read input script '{}': {}", name, std::strerror(errno)));
    }
    if (ready == 0) continue;
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got > 0) {
      text.append(buffer, static_cast<std::size_t>(got));
    } else if (got == 0) {
      return text;
    } else if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) {
      throw Error(ErrorKind::io,
                  fmt::format("cannot read input script '{}': {}", name, std::strerror(errno)));
    }
  }
}

std::string read_pipe_interruptibly(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading returns at once even with no writer yet; Linux's poll
  // reports nothing until one connects, so the wait stays in read_all_interruptibly.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw Error(ErrorKind::io,
                fmt::format("cannot open input script '{}': {}", path, std::strerror(errno)));
  try {
    std::string text = read_all_interruptibly(fd, path);
    ::close(fd);
    return text;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

}  // namespace servodem::util
