#include "io/dump_thermo.h"

#include <fmt/format.h>
#include <string_view>

#include "io/dump_base.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::io {

std::string format_thermo_row(core::Simulation& sim, const ThermoSettings& settings,
                              const std::vector<ThermoColumn>& columns, bool csv) {
  std::string line;
  const double natoms = static_cast<double>(sim.particles.size());
  char buffer[128];
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const ThermoColumn& c = columns[k];
    double v = c.value(sim);
    if (settings.norm && c.extensive && natoms > 0) v /= natoms;
    auto custom = settings.format_column.find(static_cast<int>(k) + 1);
    if (custom != settings.format_column.end()) {
      if (c.integer)
        std::snprintf(buffer, sizeof buffer, custom->second.c_str(), static_cast<long long>(v));
      else
        std::snprintf(buffer, sizeof buffer, custom->second.c_str(), v);
    } else if (c.integer) {
      std::string f = settings.format_int;
      const auto d = f.rfind('d');
      if (d != std::string::npos && (d == 0 || f[d - 1] != 'l')) f.insert(d, "ll");
      std::snprintf(buffer, sizeof buffer, f.c_str(), static_cast<long long>(v));
    } else {
      std::snprintf(buffer, sizeof buffer, settings.format_float.c_str(), v);
    }
    if (csv) {
      if (k) line += ',';
      std::string_view t(buffer);
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
      line += t;
    } else {
      line += buffer;
      line += ' ';
    }
  }
  return line;
}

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
  const std::string row = format_thermo_row(sim, settings_, columns_, csv_) + '\n';
  file_.write(row);
  if (settings_.flush) file_.flush();
}

void ThermoLog::run_setup(core::Simulation& sim) {
  // The session checked the keywords when it configured the screen thermo.
  columns_.clear();
  for (const auto& k : settings_.keywords)
    columns_.push_back(
        make_thermo_column(sim, k, [](const std::string& msg) { setup_error(msg); }));
  std::string header;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const ThermoColumn& c = columns_[k];
    if (csv_)
      header += (k ? "," : "") + c.header;
    else
      header += c.integer ? fmt::format("{:>8} ", c.header) : fmt::format("{:>14} ", c.header);
  }
  // CSV: one table while the columns stay the same, so tools read a whole series.
  file_.set_step_source(&sim.step);
  if (!csv_ || header != last_header_) file_.write(header + "\n");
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
