#include <doctest/doctest.h>

#include "util/error.h"
#include "util/strings.h"

using namespace servodem;

TEST_CASE("numbers are parsed strictly") {
  CHECK(parse_double("1e-3") == doctest::Approx(1e-3));
  CHECK(parse_double("+2.") == doctest::Approx(2.0));
  CHECK(parse_double(".5") == doctest::Approx(0.5));
  CHECK_FALSE(parse_double("fast"));
  CHECK_FALSE(parse_double("1.5x"));
  CHECK_FALSE(parse_double("inf"));
  CHECK_FALSE(parse_double(""));
  CHECK(parse_integer("12") == 12);
  CHECK_FALSE(parse_integer("12.5"));
  CHECK_FALSE(parse_integer("1e3"));
}

TEST_CASE("near names are suggested for typos only") {
  const std::vector<std::string> names{"gravity", "nve/sphere", "wall/gran", "insert/pack"};
  CHECK(nearest_name("gravty", names) == "gravity");
  CHECK(nearest_name("wall/gram", names) == "wall/gran");
  CHECK(nearest_name("xyzzy", names).empty());
  CHECK(did_you_mean("nve/spher", names) == ", did you mean 'nve/sphere'?");
}

TEST_CASE("errors point at the word with a caret that keeps tabs") {
  auto file = SourceFile::from_text("in.servo", "fix\t\ts all servo kp fast\n");
  SourceSpan span{file, 1, 20, 4, nullptr};
  Error error(ErrorKind::script, "expected a number after 'kp', got 'fast'", span);
  CHECK(error.format() ==
        "in.servo:1:20: error: expected a number after 'kp', got 'fast'\n"
        "fix\t\ts all servo kp fast\n"
        "   \t\t              ^~~~\n");
  CHECK(exit_code_for(ErrorKind::io) == exit_code::io);
}

TEST_CASE("%g formatting matches printf") {
  CHECK(format_g(0.1, 15) == "0.1");
  CHECK(format_g(1.0 / 3.0, 15) == "0.333333333333333");
  CHECK(format_g(2e-5, 15) == "2e-05");
}
