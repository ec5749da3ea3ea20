#include "util/status_line.h"

#include <unistd.h>

namespace servodem {

namespace detail {
volatile std::sig_atomic_t status_line_shown = 0;
}  // namespace detail

void clear_status_line() {
  if (detail::status_line_shown == 0) return;
  detail::status_line_shown = 0;
  static const char erase[] = "\r\033[K";
  // Nothing to do if stderr is gone.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, erase, sizeof erase - 1);
}

}  // namespace servodem
