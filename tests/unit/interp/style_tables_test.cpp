// The style tables: every kind has one, and the LIGGGHTS 3.8 names beside each are styles the
// table does not have (a name in both would never reach the "does not yet" message).
#include <doctest/doctest.h>

#include <algorithm>

#include "compute/compute_styles.h"
#include "compute/peratom_input.h"
#include "core/region_styles.h"
#include "fix/fix_styles.h"
#include "io/dump_styles.h"
#include "pair/pair_styles.h"
#include "util/error.h"

namespace servodem {
namespace {

template <class Factory>
void check_disjoint(const script::StyleTable<Factory>& table,
                    const std::vector<std::string>& liggghts_only) {
  CHECK(!table.empty());
  for (const auto& name : liggghts_only) {
    CAPTURE(name);
    CHECK(table.count(name) == 0);
  }
  for (const auto& row : table) {  // not a structured binding: clang 14 cannot capture those
    CAPTURE(row.first);
    CHECK(static_cast<bool>(row.second));
  }
}

TEST_CASE("each style kind has a table, disjoint from its LIGGGHTS 3.8 list") {
  check_disjoint(pair::pair_styles(), pair::liggghts_only_pair_styles());
  check_disjoint(fix::fix_styles(), fix::liggghts_only_fix_styles());
  check_disjoint(compute::compute_styles(), compute::liggghts_only_compute_styles());
  check_disjoint(core::region_styles(), core::liggghts_only_region_styles());
  check_disjoint(io::dump_styles(), io::liggghts_only_dump_styles());
}

TEST_CASE("a per-particle input is a field, c_ID[i], f_ID[i] or v_name, told apart once") {
  using Kind = compute::PeratomInput::Kind;
  CHECK(compute::classify_peratom_input("vx").kind == Kind::field);
  const auto c = compute::classify_peratom_input("c_stress[3]");
  CHECK(c.kind == Kind::compute);
  CHECK(c.name == "stress");
  CHECK(c.index == 3);
  CHECK(compute::classify_peratom_input("f_wall[1]").kind == Kind::fix);
  const auto v = compute::classify_peratom_input("v_ke[2]");
  CHECK(v.kind == Kind::variable);
  CHECK(v.name == "ke[2]");  // a variable name is taken whole, as before
  CHECK_FALSE(compute::classify_peratom_input("c_a[0]").well_formed);
  CHECK(compute::classify_peratom_input("speed").kind == Kind::other);
}

TEST_CASE("at_location points an error without a location at the word, keeping its notes") {
  SourceSpan at;
  at.line = 3;
  try {
    at_location(at, [] { throw Error(ErrorKind::io, "cannot read 'x'", std::nullopt, {"hint"}); });
    FAIL("no error");
  } catch (const Error& e) {
    REQUIRE(e.where());
    CHECK(e.where()->line == 3);
    CHECK(e.notes() == std::vector<std::string>{"hint"});
  }
  SourceSpan inner;
  inner.line = 7;
  try {
    at_location(at, [&] { throw Error(ErrorKind::script, "bad", inner); });
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.where()->line == 7);  // a located error passes through
  }
  CHECK(at_location(at, [] { return 5; }) == 5);
}

}  // namespace
}  // namespace servodem
