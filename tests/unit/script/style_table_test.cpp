// Style tables and references: the lookup every kind of style shares, and the c_ID[i] split.
#include <doctest/doctest.h>

#include "script/reference.h"
#include "script/style_table.h"
#include "test_support.h"

using namespace servodem;
using namespace servodem::script;
using namespace servodem::script::testing;

namespace {

using Table = StyleTable<std::function<int()>>;
const Table table = {{"block", [] { return 1; }}, {"sphere", [] { return 2; }}};
const std::vector<std::string> liggghts = {"cone"};

}  // namespace

TEST_CASE("read_style finds the row and consumes the word") {
  Line l("region r sphere 0 0 0 1");
  l.args.next("an ID");
  CHECK(read_style(l.args, "a region style", "region", table, liggghts)() == 2);
  CHECK(l.args.peek().text == "0");
}

TEST_CASE("an unknown style: did you mean, or what LIGGGHTS 3.8 has, and the allowed list") {
  {
    Line l("region r blok 0 1");
    l.args.next("an ID");
    CHECK(error_text([&] { read_style(l.args, "a region style", "region", table, liggghts); }) ==
          "in.test:1:10: error: expected a region style after 'r', got 'blok', did you mean "
          "'block'?\n"
          "region r blok 0 1\n"
          "         ^~~~\n"
          "note: allowed: block, sphere\n");
  }
  {
    Line l("region r cone 0 1");
    l.args.next("an ID");
    CHECK(error_message([&] { read_style(l.args, "a region style", "region", table, liggghts); }) ==
          "LIGGGHTS 3.8 has 'region cone'; servodem does not yet");
  }
  {
    Line l("delete_atoms group all");
    CHECK(error_message([&] {
            unknown_style(l.args.command(), "unknown command 'delete_atoms'", "", {"run"},
                          {"delete_atoms"});
          }) == "LIGGGHTS 3.8 has 'delete_atoms'; servodem does not yet");
  }
  {
    Line l("region r");
    l.args.next("an ID");
    CHECK(error_message([&] { read_style(l.args, "a region style", "region", table, liggghts); }) ==
          "expected a region style after 'r', got end of line");
  }
}

TEST_CASE("parse_reference splits c_ID, c_ID[i], f_ID[i] and v_name") {
  CHECK_FALSE(parse_reference("vx"));
  CHECK_FALSE(parse_reference("x_a"));
  auto r = parse_reference("c_stress[2]");
  REQUIRE(r);
  CHECK(r->prefix == 'c');
  CHECK(r->id == "stress");
  CHECK(r->index == 2);
  CHECK(r->well_formed);
  r = parse_reference("f_servo");
  REQUIRE(r);
  CHECK(r->prefix == 'f');
  CHECK(r->id == "servo");
  CHECK(r->index == 0);
  r = parse_reference("v_e");
  REQUIRE(r);
  CHECK(r->prefix == 'v');
  CHECK(r->id == "e");
  for (const char* bad : {"c_a[0]", "c_a[x]", "c_a[2", "c_a[]"}) {
    CAPTURE(bad);
    r = parse_reference(bad);
    REQUIRE(r);
    CHECK_FALSE(r->well_formed);
  }
  r = parse_reference("c_");
  REQUIRE(r);
  CHECK(r->id.empty());  // the caller says what an empty ID means
}
