// Thermo text as LIGGGHTS 3.8 prints it: the header names, the one-line and multi-line row
// layouts, and the printf formats `thermo_modify format` sets (checked before any use, so a
// user format can never make snprintf read an argument that is not there).

#include <fmt/format.h>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "io/thermo.h"

namespace servodem::io {

namespace {

// LIGGGHTS' defaults: one-line floats %14.8g and integers %8d; multi-line %14.4f and %14d.
constexpr const char* float_one = "%14.8g";
constexpr const char* int_one = "%8d";
constexpr const char* float_multi = "%14.4f";
constexpr const char* int_multi = "%14d";

struct Conversion {
  std::size_t count = 0;    // conversions other than %%
  std::size_t letter = 0;   // position of the first conversion's letter
  bool has_length = false;  // the first has an h/l/L/q/j/z/t length modifier
};

Conversion scan(const std::string& f) {
  Conversion c;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k] != '%') continue;
    if (k + 1 < f.size() && f[k + 1] == '%') {
      ++k;
      continue;
    }
    std::size_t j = k + 1;
    while (j < f.size() && std::strchr("-+ #0123456789.", f[j])) ++j;
    bool length = false;
    while (j < f.size() && std::strchr("hlLqjzt", f[j])) {
      length = true;
      ++j;
    }
    if (c.count == 0) {
      c.letter = j;
      c.has_length = length;
    }
    ++c.count;
    k = j;
  }
  return c;
}

bool is_integer_conversion(char ch) { return ch != 0 && std::strchr("diouxX", ch); }
bool is_float_conversion(char ch) { return ch != 0 && std::strchr("eEfFgGaA", ch); }

// Prints one value with a checked format: integer conversions get a 64-bit argument (the
// length modifier widened to ll, as LIGGGHTS widens %d to its bigint format), float ones a
// double, whatever kind of column the format was given to.
std::string print_value(const std::string& format, double v) {
  const Conversion c = scan(format);
  const char letter = c.letter < format.size() ? format[c.letter] : 0;
  char buffer[256];
  if (is_integer_conversion(letter)) {
    std::string f = format;
    if (!c.has_length) f.insert(c.letter, "ll");
    std::snprintf(buffer, sizeof buffer, f.c_str(), static_cast<long long>(v));
  } else {
    std::snprintf(buffer, sizeof buffer, format.c_str(), v);
  }
  return buffer;
}

}  // namespace

std::string thermo_reference_header(const std::string& keyword) { return keyword.substr(2, 8); }

std::string check_thermo_format(const std::string& format, bool integer) {
  const Conversion c = scan(format);
  if (c.count != 1)
    return fmt::format("a thermo format needs exactly one printf conversion, '{}' has {}", format,
                       c.count);
  const char letter = c.letter < format.size() ? format[c.letter] : 0;
  if (integer && !is_integer_conversion(letter))
    return fmt::format("an int thermo format needs an integer conversion (%d), got '{}'", format);
  if (!is_integer_conversion(letter) && !is_float_conversion(letter))
    return fmt::format("a thermo format needs a number conversion (%d, %g, %f, %e), got '{}'",
                       format);
  if (c.has_length && format[c.letter - 1] != 'l')
    return fmt::format("a thermo format may use only the 'l' length modifier, got '{}'", format);
  return "";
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
    const std::string text = print_value(format, v);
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
