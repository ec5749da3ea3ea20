#pragma once
// Asking a running program to stop cleanly: SIGINT, SIGTERM, SIGHUP and the `-timeout` alarm set
// one flag; the run loop reads it once per step and the interpreter before every command, so a run
// ends after a complete step with its log, dumps and restart file written. A second SIGINT or
// SIGTERM while a stop is pending exits at once with 128 + the signal number.

#include <csignal>
#include <stdexcept>
#include <string>

namespace servodem {

/// Why a stop was requested.
enum class StopReason : int { none = 0, interrupt = 1, terminate = 2, timeout = 3, hangup = 4 };

namespace detail {
/// The pending request (a StopReason); written by signal handlers only.
extern volatile std::sig_atomic_t stop_flag;
}  // namespace detail

/// True once a stop was requested (one load; cheap enough for every step).
inline bool stop_requested() { return detail::stop_flag != 0; }
inline StopReason stop_reason() { return static_cast<StopReason>(detail::stop_flag); }

/// Installs the SIGINT, SIGTERM, SIGHUP and SIGALRM handlers (and ignores SIGPIPE) (the program's
/// main, once). Interrupted system calls restart, so a signal never truncates a file being read.
void install_stop_handlers();

/// Arms the wall-clock limit of `-timeout`: after `seconds` [s] (> 0) the stop flag is set
/// with StopReason::timeout. Needs install_stop_handlers().
void arm_stop_timeout(double seconds);
/// The limit given to arm_stop_timeout [s] (0: none), for messages.
double stop_timeout_seconds();

/// Sets the flag as a signal would (tests) or clears it (none).
void set_stop_request(StopReason reason);

/// "SIGINT", "SIGTERM" or "the -timeout of 30 s".
std::string stop_reason_text(StopReason reason);

/// Thrown when a requested stop ends the script; main turns it into exit_code::interrupted.
/// Not an Error: nothing that adds context to errors may catch it on the way out.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace servodem
