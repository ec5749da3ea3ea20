#include "io/dump_thermo.h"

#include <fmt/format.h>
#include <string_view>

#include "io/dump_base.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::io {

ThermoLog::ThermoLog(const ThermoSettings& settings, const std::string& path, bool append)
    : settings_(settings), csv_(path.size() > 4 && path.substr(path.size() - 4) == ".csv") {
  check_writable(path, "thermo log");
  file_ = OutputFile(path, append, "thermo log");
  file_.set_origin(std::nullopt, "-thermo on the command line");
}

ThermoLog::~ThermoLog() = default;

std::int64_t ThermoLog::next_print(core::Simulation& sim) const {
  std::int64_t every = settings_.every;
  if (!settings_.every_variable.empty() && sim.variables)
    every = static_cast<std::int64_t>(sim.variables->evaluate_equal(settings_.every_variable));
  if (every <= 0) return sim.run_last_step;
  return std::min((sim.step / every + 1) * every, sim.run_last_step);
}

void ThermoLog::print_row(core::Simulation& sim) {
  const double cpu = sim.step == sim.run_first_step ? 0.0 : thermo_cpu_seconds(sim);
  const std::string row = format_thermo_row(sim, settings_, columns_, csv_, cpu) + '\n';
  file_.write(row);
  if (settings_.flush) file_.flush();
}

void ThermoLog::run_setup(core::Simulation& sim) {
  // The session checked the keywords when it configured the screen thermo.
  columns_.clear();
  for (const auto& k : settings_.keywords)
    columns_.push_back(
        make_thermo_column(sim, k, [](const std::string& msg) { setup_error(msg); }));
  // The multi-line layout has no header line, as in the log.
  const std::string header =
      !csv_ && settings_.multi ? std::string() : format_thermo_header(columns_, csv_) + "\n";
  // CSV: one table while the columns stay the same, so tools read a whole series.
  file_.set_step_source(&sim.step);
  if (!csv_ || header != last_header_) file_.write(header);
  last_header_ = header;
  print_row(sim);
  next_step_ = next_print(sim);
}

void ThermoLog::after_step(core::Simulation& sim) {
  if (sim.step != next_step_) return;
  print_row(sim);
  next_step_ = next_print(sim);
}

void ThermoLog::run_end(core::Simulation&) { file_.flush(); }

}  // namespace servodem::io
