// Thermo text as LIGGGHTS 3.8 prints it: the header names, the one-line and multi-line row
// layouts, and the printf formats `thermo_modify format` sets (checked before any use, so a
// user format can never make snprintf read an argument that is not there).

#include <fmt/format.h>
#include <string_view>

#include "io/printf_number.h"
#include "io/thermo.h"

namespace servodem::io {

namespace {

// LIGGGHTS' defaults: one-line floats %14.8g and integers %8d; multi-line %14.4f and %14d.
constexpr const char* float_one = "%14.8g";
constexpr const char* int_one = "%8d";
constexpr const char* float_multi = "%14.4f";
constexpr const char* int_multi = "%14d";

}  // namespace

std::string thermo_reference_header(const std::string& keyword) { return keyword.substr(2, 8); }

std::string check_thermo_format(const std::string& format, bool integer) {
  return check_printf_number(format, integer ? NumberKind::integer : NumberKind::any, "thermo");
}

std::string format_thermo_header(const std::vector<ThermoColumn>& columns, bool csv) {
  std::string header;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const ThermoColumn& c = columns[k];
    if (csv)
      header += (k ? "," : "") + c.header;
    else
      header += c.integer ? fmt::format("{:>8} ", c.header) : fmt::format("{:>14} ", c.header);
  }
  return header;
}

std::string format_thermo_row(core::Simulation& sim, const ThermoSettings& settings,
                              const std::vector<ThermoColumn>& columns, bool csv, double cpu) {
  const bool multi = settings.multi && !csv;
  std::string line;
  if (multi)
    line = fmt::format("---------------- Step {:8} ----- CPU = {:11.4f} (sec) ----------------",
                       sim.step, cpu);
  const double natoms = static_cast<double>(sim.particles.size());
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const ThermoColumn& c = columns[k];
    double v = c.value(sim);
    if (settings.norm && c.extensive && natoms > 0) v /= natoms;
    std::string format;
    if (auto custom = settings.format_column.find(static_cast<int>(k) + 1);
        custom != settings.format_column.end())
      format = custom->second;
    else if (c.integer)
      format = !settings.format_int.empty() ? settings.format_int : multi ? int_multi : int_one;
    else
      format = !settings.format_float.empty() ? settings.format_float
               : multi                        ? float_multi
                                              : float_one;
    // Integer columns hold whole numbers; a float format shows them as such.
    const std::string text = printf_number(format, v);
    if (csv) {
      if (k) line += ',';
      std::string_view t(text);
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
      line += t;
    } else if (multi) {
      if (k % 3 == 0) line += '\n';
      line += fmt::format("{:<8} = {} ", c.header, text);
    } else {
      line += text;
      line += ' ';
    }
  }
  return line;
}

}  // namespace servodem::io
