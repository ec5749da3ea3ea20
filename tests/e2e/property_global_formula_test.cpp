// fix property/global values in formulas as LIGGGHTS 3.8 reads them: f_ID of a scalar,
// f_ID[i] of a vector style, f_ID[i][j] (row i, column j) of a matrix style; every other
// combination is a located error. The same digits as LIGGGHTS: the property_global_formulas
// case of the compatibility suite (tests/liggghts/cases_property.py).
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"

namespace {

const char* const scene = R"X(units si
atom_style granular
region box block 0 1 0 1 0 1 units box
create_box 2 box
fix m1 all property/global youngsModulus peratomtype 5e6 7e6
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.8 0.8 0.7
fix k all property/global kfactor scalar 2.5
fix tab all property/global table matrix 3 1 2 3 4 5 6
)X";

e2e::RunResult run_line(const std::string& line) {
  e2e::TempDir dir;
  dir.write("in.p", std::string(scene) + line + "\n");
  return e2e::run(dir, {"-in", "in.p", "-log", "none"});
}

}  // namespace

TEST_CASE("property/global values read in formulas: f_ID, f_ID[i] and f_ID[i][j]") {
  const auto r = run_line(
      "print \"v $(f_k) $(f_m1[2]) $(f_m3[1][2]) $(f_tab[2][1]) "
      "$(f_tab[1][3]*f_k)\"");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK_MESSAGE(r.out.find("v 2.5 7000000 0.80000000000000004441 4 7.5\n") != std::string::npos,
                r.out);
}

TEST_CASE("property/global values in formulas: a wrong form is an error at the reference") {
  struct Bad {
    const char* formula;
    const char* message;
  };
  const Bad cases[] = {
      {"f_m3[1]",
       "fix 'm3' holds a matrix: give f_m3[i][j] (LIGGGHTS: mismatched fix in variable formula)"},
      {"f_m1[1][1]",
       "fix 'm1' has no global array: f_m1[i][j] needs a property/global matrix or "
       "peratomtypepair"},
      {"f_tab[3][1]", "fix 'tab' array is accessed out of range ([3][1] of 2 x 3)"},
      {"f_tab[1][0]", "column index of 'f_tab' must be 1 or more"},
      {"f_k[1]", "fix 'k' vector is accessed out of range ([1] of 0)"},
  };
  for (const Bad& c : cases) {
    CAPTURE(c.formula);
    const auto r = run_line(std::string("variable q equal ") + c.formula + "\nprint \"${q}\"");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(std::string("in.p:9:18: error: ") + c.message) == 0);
    if (r.err.find(c.message) == std::string::npos) MESSAGE(r.err);
  }
}
