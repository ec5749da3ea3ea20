#pragma once
// A single updating progress line on standard error for each `run`, only when standard error
// is a terminal: steps done of N, particle-steps per second, time left. It is never written to
// the log or the screen stream, and it steps aside (erases itself) the step before the screen
// prints a thermo row, so rows never mix with it.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "core/simulation.h"

namespace servodem::io {

class ProgressLine : public core::StepObserver {
 public:
  /// Whether the screen prints at a step (the line is erased the step before); nullopt when
  /// that is not known (the line then stays off).
  using ScreenDue = std::function<std::optional<bool>(std::int64_t)>;

  /// `out` is the stream (stderr); `enabled` false turns the line off (not a terminal).
  /// `make_screen_due(sim)` is called at each run start (only when enabled) and returns the
  /// predicate for that run, so the per-step check does not search the fixes.
  ProgressLine(std::FILE* out, bool enabled,
               std::function<ScreenDue(core::Simulation&)> make_screen_due);

  /// True when standard error is a terminal (and SERVODEM_PROGRESS is not "0").
  static bool stderr_is_terminal();

  void run_setup(core::Simulation& sim) override;
  void after_step(core::Simulation& sim) override;
  void run_end(core::Simulation& sim) override;

  /// The text of the line for `done` of `total` steps after `seconds` [s] with `particles`.
  static std::string text(std::int64_t done, std::int64_t total, double seconds,
                          std::size_t particles);

 private:
  void erase();

  std::FILE* out_;
  bool enabled_;
  std::function<ScreenDue(core::Simulation&)> make_screen_due_;
  ScreenDue screen_due_;
  bool shown_ = false;
  double delay_ = 1.0;      // seconds before the first draw, so short runs stay quiet
  double interval_ = 0.25;  // seconds between redraws
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::int64_t particle_steps_ = 0;
};

}  // namespace servodem::io
