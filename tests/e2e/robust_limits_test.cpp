// Formulas that once overflowed the stack (issue 10, found with 1 MB lines): deep nesting, long
// operator chains and long chains of variables are clear script errors at the limit, and
// formulas just inside the limits give the right value. tests/fuzz/regressions/script holds
// the inputs that crashed.
#include <doctest/doctest.h>

#include <string>

#include "e2e_support.h"
#include "scenes.h"

namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int k = 0; k < n; ++k) out += s;
  return out;
}

std::string sum_of_ones(int terms) {
  std::string out = "1";
  for (int k = 1; k < terms; ++k) out += "+1";
  return out;
}

e2e::RunResult run_script(const std::string& text) {
  e2e::TempDir dir;
  dir.write("in.x", text);
  return e2e::run(dir, {"-in", "in.x", "-log", "none", "-echo", "none"});
}

}  // namespace

TEST_CASE("200 levels of parentheses evaluate, 201 are an error at the 201st") {
  const e2e::RunResult ok =
      run_script("print \"v=$(" + repeat("(", 200) + "7" + repeat(")", 200) + ")\"\n");
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("v=7\n") != std::string::npos);
  const e2e::RunResult bad =
      run_script("variable e equal " + repeat("(", 201) + "7" + repeat(")", 201) + "\n");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("in.x:1:218: error: formula nested too deeply (more than 200 levels of "
                     "parentheses, signs and function calls)") != std::string::npos);
}

TEST_CASE("a chain of 2000 operations evaluates, one more is an error") {
  const e2e::RunResult ok =
      run_script("variable e equal " + sum_of_ones(2000) + "\nprint \"sum=${e}\"\n");
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("sum=2000\n") != std::string::npos);
  const e2e::RunResult bad = run_script("variable e equal " + sum_of_ones(2002) + "\n");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("error: formula too long: more than 2000 operations in a chain; split it "
                     "over several variables") != std::string::npos);
}

TEST_CASE("a long chain of variables referring to each other is an error, not a crash") {
  std::string text = "variable v0 equal 0\n";
  for (int k = 1; k <= 5000; ++k)
    text += "variable v" + std::to_string(k) + " equal v_v" + std::to_string(k - 1) + "+1\n";
  const e2e::RunResult short_chain = run_script(text + "print \"v500=${v500}\"\n");
  CHECK(short_chain.exit_code == 0);
  CHECK(short_chain.out.find("v500=500\n") != std::string::npos);
  const e2e::RunResult long_chain = run_script(text + "print \"${v5000}\"\n");
  CHECK(long_chain.exit_code == 2);
  CHECK(long_chain.err.find("error: formulas nested too deeply (variables referring to "
                            "variables?)") != std::string::npos);
}

TEST_CASE("a 1 MB line is an ordinary line") {
  const std::string big(1 << 20, 'x');
  const e2e::RunResult r =
      run_script("variable s string " + big + "\nprint \"${s}\" screen yes\nprint done\n");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find(big + "\ndone\n") != std::string::npos);
}

TEST_CASE("sparse atom ids (1 and 4e9) read, run and continue from a restart file") {
  e2e::TempDir dir;
  dir.write("two.data", R"(two spheres numbered far apart

2 atoms
1 atom types

0 1 xlo xhi
0 1 ylo yhi
0 1 zlo zhi

Atoms

1 1 0.1 2500 0.5 0.5 0.5
4000000000 1 0.1 2500 0.59 0.5 0.5
)");
  const std::string head = R"(atom_style granular
atom_modify map array
boundary f f f
units si
)";
  const std::string physics = scenes::contact_block() + R"(timestep 1e-5
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo_modify format float %.17g
thermo 10
)";
  dir.write("in.full", head + "read_data two.data\n" + physics + "run 40\n");
  dir.write("in.first", head + "read_data two.data\n" + physics + "run 20\nwrite_restart r.*\n");
  dir.write("in.second", head + "read_restart r.20\n" + physics + "run 20\n");
  const auto full = e2e::run(dir, {"-in", "in.full", "-log", "log.full"});
  REQUIRE_MESSAGE(full.exit_code == 0, full.err);
  REQUIRE(e2e::run(dir, {"-in", "in.first", "-log", "none"}).exit_code == 0);
  const auto second = e2e::run(dir, {"-in", "in.second", "-log", "log.second"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  // The overlapping pair pushes apart; the continued run gives the same last row.
  const std::string a = dir.read("log.full"), b = dir.read("log.second");
  const auto last_row = [](const std::string& log) {
    const auto at = log.find("\n      40 ");
    return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at + 1) - at);
  };
  CHECK_FALSE(last_row(a).empty());
  CHECK(last_row(a) == last_row(b));

  dir.write("bad.data", R"(t

1 atoms
1 atom types

0 1 xlo xhi
0 1 ylo yhi
0 1 zlo zhi

Atoms

1.5 1 0.1 2500 0.5 0.5 0.5
)");
  dir.write("in.bad", head + "read_data bad.data\n");
  const auto bad = e2e::run(dir, {"-in", "in.bad", "-log", "none"});
  CHECK(bad.exit_code != 0);
  CHECK(bad.err.find("bad.data:12: expected an integer atom id, got '1.5'") != std::string::npos);
}
