#pragma once
// Reading a whole script from a pipe, a terminal or standard input without blocking the stop
// requests: a FIFO nobody writes to would otherwise hold open(2) or read(2) forever, and SIGTERM or
// `-timeout` could not end the program.

#include <string>

namespace servodem::util {

/// Everything readable from `fd` until end of file. Waits in slices of 100 ms and throws
/// Interrupted when a stop is requested meanwhile; a read error is an Error (io) naming `name`.
std::string read_all_interruptibly(int fd, const std::string& name);

/// Opens `path` (a FIFO or a character device) without waiting for a writer and reads it whole
/// as read_all_interruptibly does.
std::string read_pipe_interruptibly(const std::string& path);

}  // namespace servodem::util
