#include "io/progress.h"

#include <fmt/format.h>
#include <unistd.h>
#include <cstdlib>

#include "util/status_line.h"

namespace servodem::io {

ProgressLine::ProgressLine(std::FILE* out, bool enabled,
                           std::function<ScreenDue(core::Simulation&)> make_screen_due)
    : out_(out), enabled_(enabled), make_screen_due_(std::move(make_screen_due)) {
  // SERVODEM_PROGRESS_DELAY (seconds) lets tests see the line in short runs.
  if (const char* d = std::getenv("SERVODEM_PROGRESS_DELAY")) delay_ = std::atof(d);
}

bool ProgressLine::stderr_is_terminal() {
  if (const char* p = std::getenv("SERVODEM_PROGRESS"); p && std::string(p) == "0") return false;
  return ::isatty(STDERR_FILENO) == 1;
}

std::string ProgressLine::text(std::int64_t done, std::int64_t total, double seconds,
                               std::size_t particles) {
  const double pct =
      total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  const double rate =
      seconds > 0 ? static_cast<double>(done) * static_cast<double>(particles) / seconds : 0.0;
  const double left =
      done > 0 ? seconds / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  const long s = static_cast<long>(left + 0.5);
  return fmt::format("step {}/{} ({:.1f}%)  {:.3g} particle-steps/s  {}:{:02}:{:02} left", done,
                     total, pct, rate, s / 3600, (s / 60) % 60, s % 60);
}

void ProgressLine::erase() {
  if (!shown_) return;
  shown_ = false;
  if (out_ == stderr) return clear_status_line();  // unless another writer cleared it already
  std::fputs("\r\033[K", out_);
  std::fflush(out_);
}

void ProgressLine::run_setup(core::Simulation& sim) {
  screen_due_ = enabled_ && make_screen_due_ ? make_screen_due_(sim) : ScreenDue{};
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_;
  shown_ = false;
}

void ProgressLine::after_step(core::Simulation& sim) {
  if (!enabled_) return;
  if (sim.step >= sim.run_last_step) return erase();
  const auto due = screen_due_ ? screen_due_(sim.step + 1) : std::optional<bool>(false);
  if (!due) return;
  if (*due) return erase();  // the screen prints next step: step aside now
  const auto now = std::chrono::steady_clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  if (since_start < delay_) return;
  if (shown_ && std::chrono::duration<double>(now - last_draw_).count() < interval_) return;
  last_draw_ = now;
  const std::string line =
      text(sim.step - sim.run_first_step, sim.run_last_step - sim.run_first_step, since_start,
           sim.particles.size());
  std::fprintf(out_, "\r%s\033[K", line.c_str());
  std::fflush(out_);
  shown_ = true;
  // Every other writer (the console, errors, the signal handlers) now clears it first.
  if (out_ == stderr) set_status_line_shown(true);
}

void ProgressLine::run_end(core::Simulation&) { erase(); }

}  // namespace servodem::io
