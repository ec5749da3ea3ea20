#include "util/stop_request.h"

#include <fmt/format.h>
#include <sys/time.h>
#include <unistd.h>
#include <cmath>

#include "util/status_line.h"

namespace servodem {

namespace detail {
volatile std::sig_atomic_t stop_flag = 0;
}  // namespace detail

namespace {

double timeout_seconds = 0;

void write_stderr(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  // Nothing to do if stderr is gone; the exit status still tells.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text, n);
}

// Only async-signal-safe calls here: a flag store, write(2) and _exit(2). Each message starts
// on a line of its own: over an erased progress line, else after a newline.
extern "C" void on_stop_signal(int signo) {
  if (signo == SIGALRM) {
    if (detail::stop_flag == 0) detail::stop_flag = static_cast<int>(StopReason::timeout);
    return;
  }
  if (status_line_shown())
    clear_status_line();
  else
    write_stderr("\n");
  if (detail::stop_flag != 0) {
    write_stderr(signo == SIGINT   ? "servodem: second interrupt (SIGINT): exiting at once\n"
                 : signo == SIGHUP ? "servodem: SIGHUP while stopping: exiting at once\n"
                                   : "servodem: SIGTERM while stopping: exiting at once\n");
    ::_exit(128 + signo);
  }
  detail::stop_flag = static_cast<int>(signo == SIGINT   ? StopReason::interrupt
                                       : signo == SIGHUP ? StopReason::hangup
                                                         : StopReason::terminate);
  write_stderr(signo == SIGINT
                   ? "servodem: SIGINT: stopping after this step (interrupt again to exit at "
                     "once)\n"
               : signo == SIGHUP ? "servodem: SIGHUP: stopping after this step\n"
                                 : "servodem: SIGTERM: stopping after this step\n");
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  // A closed terminal (SIGHUP) stops like SIGTERM, with the final restart file.
  for (int signo : {SIGINT, SIGTERM, SIGHUP, SIGALRM}) sigaction(signo, &action, nullptr);
  // A closed stdout (`| head`) must not kill the run: writes fail with EPIPE instead, and the
  // console goes on with the log alone.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, nullptr);
}

void arm_stop_timeout(double seconds) {
  timeout_seconds = seconds;
  itimerval timer{};
  const double whole = std::floor(seconds);
  timer.it_value.tv_sec = static_cast<time_t>(whole);
  timer.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
  if (timer.it_value.tv_sec == 0 && timer.it_value.tv_usec == 0) timer.it_value.tv_usec = 1;
  setitimer(ITIMER_REAL, &timer, nullptr);
}

double stop_timeout_seconds() { return timeout_seconds; }

void set_stop_request(StopReason reason) { detail::stop_flag = static_cast<int>(reason); }

std::string stop_reason_text(StopReason reason) {
  switch (reason) {
    case StopReason::interrupt:
      return "SIGINT";
    case StopReason::terminate:
      return "SIGTERM";
    case StopReason::hangup:
      return "SIGHUP";
    case StopReason::timeout:
      return fmt::format("the -timeout of {:g} s", timeout_seconds);
    case StopReason::none:
      break;
  }
  return "no request";
}

}  // namespace servodem
