#pragma once
// The one line that updates in place on a terminal's standard error (io/progress.h draws it).
// Any other output while it shows would land on it, so every writer clears it first: the
// console before the screen or a warning, main before an error, and the signal handlers
// (hence a sig_atomic_t flag and write(2), which are async-signal-safe).

#include <csignal>

namespace servodem {

namespace detail {
/// 1 while the status line shows on standard error.
extern volatile std::sig_atomic_t status_line_shown;
}  // namespace detail

/// Records that the status line was drawn (true) or erased (false) by its owner.
inline void set_status_line_shown(bool shown) { detail::status_line_shown = shown ? 1 : 0; }
inline bool status_line_shown() { return detail::status_line_shown != 0; }

/// Erases the status line ("\r\033[K" on standard error) if it shows; cheap otherwise.
/// Async-signal-safe: write(2) only, no stdio.
void clear_status_line();

}  // namespace servodem
