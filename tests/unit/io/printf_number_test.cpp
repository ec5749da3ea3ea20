#include <doctest/doctest.h>

#include "io/printf_number.h"

using servodem::io::check_printf_number;
using servodem::io::NumberKind;
using servodem::io::printf_number;

TEST_CASE("printf_number gives integer conversions a 64-bit integer and float ones a double") {
  CHECK(printf_number("%8d", 12345678901.0) == "12345678901");
  CHECK(printf_number("%ld", 42.0) == "42");
  CHECK(printf_number("%5.2f%%", 3.14159) == " 3.14%");
  CHECK(printf_number("%14.8g", 0.1) == "           0.1");
}

TEST_CASE("check_printf_number wants exactly one number conversion of the column's kind") {
  CHECK(check_printf_number("%d", NumberKind::integer, "dump").empty());
  CHECK(check_printf_number("x=%.3e %%", NumberKind::floating, "dump").empty());
  CHECK(check_printf_number("%g %g", NumberKind::any, "thermo") ==
        "a thermo format needs exactly one printf conversion, '%g %g' has 2");
  CHECK(check_printf_number("none", NumberKind::any, "thermo") ==
        "a thermo format needs exactly one printf conversion, 'none' has 0");
  CHECK(check_printf_number("%*d", NumberKind::any, "thermo") ==
        "a thermo format needs a number conversion (%d, %g, %f, %e), got '%*d'");
  CHECK(check_printf_number("%hd", NumberKind::integer, "thermo") ==
        "a thermo format may use only the 'l' length modifier, got '%hd'");
  CHECK(check_printf_number("%f", NumberKind::integer, "dump") ==
        "an integer dump format needs an integer conversion (%d), got '%f'");
}
