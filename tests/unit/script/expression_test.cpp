#include <doctest/doctest.h>

#include "test_support.h"

using namespace servodem;
using namespace servodem::script;
using namespace servodem::script::testing;

namespace {
double eval(const std::string& text) {
  MapVariables vars;
  vars.values = {{"a", 2.0}};
  FakeContext ctx;
  auto file = SourceFile::from_text("f", text);
  return Expression::parse(text, SourceSpan{file, 1, 1, 1, nullptr}, FormulaKind::equal)
      .evaluate(ctx, vars);
}
}  // namespace

TEST_CASE("LIGGGHTS associativity and the x^0 decision") {
  CHECK(eval("2^3^2") == 64.0);
  CHECK(eval("-2^2") == 4.0);
  CHECK(eval("0^0") == 1.0);
  CHECK(eval("2-3-4") == -5.0);
  CHECK(eval("16/4/2") == 2.0);
}

TEST_CASE("references reach the context") {
  CHECK(eval("c_ke") == 7.0);
  CHECK(eval("c_ke[3]") == 3.0);
  CHECK(eval("x[2]") == doctest::Approx(0.2));
  CHECK(eval("step*v_a") == 200.0);
}

TEST_CASE("atom-style formulas evaluate per particle") {
  MapVariables vars;
  vars.values = {{"a", 2.0}};
  FakeContext ctx;
  auto file = SourceFile::from_text("f", "");
  std::vector<double> out;
  auto e = Expression::parse("x*v_a + radius + step", SourceSpan{file, 1, 1, 1, nullptr},
                             FormulaKind::atom);
  e.evaluate_atoms(ctx, vars, out);
  REQUIRE(out.size() == 3);
  CHECK(out[0] == doctest::Approx(0.1 * 2 + 0.01 + 100));
  CHECK(out[2] == doctest::Approx(0.3 * 2 + 0.03 + 100));
  auto r = Expression::parse("c_rad*2 + (id > 2)", SourceSpan{file, 1, 1, 1, nullptr},
                             FormulaKind::atom);
  r.evaluate_atoms(ctx, vars, out);
  CHECK(out[1] == doctest::Approx(0.04));
  CHECK(out[2] == doctest::Approx(1.06));
  auto bad = Expression::parse("x + vx", SourceSpan{file, 1, 1, 1, nullptr}, FormulaKind::atom);
  CHECK(error_message([&] { bad.evaluate_atoms(ctx, vars, out); }) ==
        "unknown particle field or thermo keyword 'vx'");
}

TEST_CASE("random() and normal() are deterministic per seed and continue their stream") {
  MapVariables vars;
  FakeContext ctx;
  auto file = SourceFile::from_text("f", "");
  auto a =
      Expression::parse("random(0,1,4711)", SourceSpan{file, 1, 1, 1, nullptr}, FormulaKind::equal);
  auto b =
      Expression::parse("random(0,1,4711)", SourceSpan{file, 1, 1, 1, nullptr}, FormulaKind::equal);
  const double a1 = a.evaluate(ctx, vars), a2 = a.evaluate(ctx, vars);
  CHECK(a1 != a2);
  CHECK(b.evaluate(ctx, vars) == a1);
  CHECK(b.evaluate(ctx, vars) == a2);
  CHECK(a1 >= 0.0);
  CHECK(a1 < 1.0);
  FormulaRandom g(1);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = g.normal();
    sum += x;
    sum2 += x * x;
  }
  CHECK(sum / 20000 == doctest::Approx(0.0).epsilon(0.03));
  CHECK(sum2 / 20000 == doctest::Approx(1.0).epsilon(0.03));
  // Pinned digits: the same script prints the same numbers on every platform.
  FormulaRandom pinned(12345);
  CHECK(format_g(pinned.uniform(), 17) == "0.74380816315658937");
  CHECK(format_g(pinned.normal(), 17) == "0.51390744603574656");
}

TEST_CASE("formula errors inside a quoted variable definition point at the character") {
  const auto words = lex("variable r equal \"2*(v_a+\"\n").at(0);
  CHECK(error_text([&] { Expression::parse(line_from_word(words[3]), FormulaKind::equal); }) ==
        "in.test:1:26: error: unexpected end of formula: expected a number, a name or '('\n"
        "variable r equal \"2*(v_a+\"\n"
        "                         ^\n");
  CHECK(error_text([&] {
          MapVariables vars;
          vars.values = {{"a", 0.0}};
          FakeContext ctx;
          const auto w = lex("variable r equal \"1/v_a\"\n").at(0);
          Expression::parse(line_from_word(w[3]), FormulaKind::equal).evaluate(ctx, vars);
        }) ==
        "in.test:1:20: error: division by zero\n"
        "variable r equal \"1/v_a\"\n"
        "                   ^\n");
}
