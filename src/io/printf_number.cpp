#include "io/printf_number.h"

#include <fmt/format.h>
#include <cstdio>
#include <cstring>

namespace servodem::io {

namespace {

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

}  // namespace

std::string printf_number(const std::string& format, double v) {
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

std::string check_printf_number(const std::string& format, NumberKind kind,
                                const std::string& what) {
  const Conversion c = scan(format);
  if (c.count != 1)
    return fmt::format("a {} format needs exactly one printf conversion, '{}' has {}", what, format,
                       c.count);
  const char letter = c.letter < format.size() ? format[c.letter] : 0;
  if (kind == NumberKind::integer && !is_integer_conversion(letter))
    return fmt::format("an integer {} format needs an integer conversion (%d), got '{}'", what,
                       format);
  if (kind == NumberKind::floating && !is_float_conversion(letter))
    return fmt::format("a floating-point {} format needs a %g, %f or %e conversion, got '{}'", what,
                       format);
  if (!is_integer_conversion(letter) && !is_float_conversion(letter))
    return fmt::format("a {} format needs a number conversion (%d, %g, %f, %e), got '{}'", what,
                       format);
  if (c.has_length && format[c.letter - 1] != 'l')
    return fmt::format("a {} format may use only the 'l' length modifier, got '{}'", what, format);
  return "";
}

}  // namespace servodem::io
