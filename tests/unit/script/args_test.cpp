#include <doctest/doctest.h>

#include "script/args.h"
#include "test_support.h"

using namespace servodem;
using namespace servodem::script;
using namespace servodem::script::testing;

TEST_CASE("ArgReader reads typed values in order") {
  Line l("fix s all servo kp 1.5 steps 20 ctrlPV force com 0 0 0.15 target v_ft yes");
  CHECK(l.args.next("an ID").text == "s");
  CHECK(l.args.remaining() == 15);
  l.args.next("a group");
  l.args.next("a style");
  CHECK(l.args.accept("kp"));
  CHECK_FALSE(l.args.accept("kp"));
  CHECK(l.args.number() == 1.5);
  CHECK(l.args.peek_is("steps"));
  l.args.next("steps");
  CHECK(l.args.integer() == 20);
  l.args.next("ctrlPV");
  CHECK(l.args.choice("a mode", {"force", "torque"}) == "force");
  l.args.next("com");
  const Vec3 com = l.args.vec3();
  CHECK(com == Vec3(0, 0, 0.15));
  l.args.next("target");
  const auto target = l.args.number_or_variable();
  CHECK(target.is_variable());
  CHECK(target.variable == "ft");
  CHECK(l.args.yes_no());
  CHECK(l.args.done());
  l.args.expect_end();
  l.args.rewind_to(3);
  CHECK(l.args.peek().text == "kp");
  CHECK(l.args.previous().text == "servo");
}

TEST_CASE("ArgReader errors name what was expected, after which word, and what came") {
  CHECK(error_text([] {
          Line l("fix s all servo kp fast");
          l.args.rewind_to(4);
          l.args.number();
        }) ==
        "in.test:1:20: error: expected a number after 'kp', got 'fast'\n"
        "fix s all servo kp fast\n"
        "                   ^~~~\n");
  CHECK(error_text([] {
          Line l("run 12.5");
          l.args.integer("a step count");
        }) ==
        "in.test:1:5: error: expected a step count after 'run', got '12.5'\n"
        "run 12.5\n"
        "    ^~~~\n");
  CHECK(error_text([] {
          Line l("timestep");
          l.args.number("a time step");
        }) ==
        "in.test:1:9: error: expected a time step after 'timestep', got end of line\n"
        "timestep\n"
        "        ^\n");
  CHECK(error_text([] {
          Line l("fix s all servo ctrlPV forse");
          l.args.rewind_to(4);
          l.args.choice("a controlled quantity", {"force", "torque"});
        }) ==
        "in.test:1:24: error: expected a controlled quantity after 'ctrlPV', got 'forse', did "
        "you mean 'force'?\n"
        "fix s all servo ctrlPV forse\n"
        "                       ^~~~~\n"
        "note: allowed: force, torque\n");
  CHECK(error_text([] {
          Line l("timestep 1e-5 extra");
          l.args.number();
          l.args.expect_end();
        }) ==
        "in.test:1:15: error: unexpected 'extra' after '1e-5'\n"
        "timestep 1e-5 extra\n"
        "              ^~~~~\n");
  CHECK(error_text([] {
          Line l("fix g all gravity 9.81 vector 0 x 1");
          l.args.rewind_to(5);
          l.args.vec3("a direction component");
        }) ==
        "in.test:1:33: error: expected a direction component after '0', got 'x'\n"
        "fix g all gravity 9.81 vector 0 x 1\n"
        "                                ^\n");
  CHECK(error_text([] {
          Line l("fix g all gravity g9");
          l.args.rewind_to(3);
          l.args.number_or_variable("the acceleration");
        }) ==
        "in.test:1:19: error: expected the acceleration after 'gravity', got 'g9'\n"
        "fix g all gravity g9\n"
        "                  ^~\n");
  CHECK(error_text([] {
          Line l("thermo_modify flush maybe");
          l.args.next("x");
          l.args.yes_no();
        }) ==
        "in.test:1:21: error: expected 'yes' or 'no' after 'flush', got 'maybe'\n"
        "thermo_modify flush maybe\n"
        "                    ^~~~~\n"
        "note: allowed: yes, no\n");
}

TEST_CASE("an argument error on a substituted word adds where the variable came from") {
  auto file =
      SourceFile::from_text("in.servo", "variable kp string fast\nfix s all servo kp ${kp}\n");
  MapSubstituter s;
  s.texts = {{"kp", "fast"}};
  struct DefinedSubstituter : MapSubstituter {
    std::shared_ptr<const SourceFile> file;
    std::optional<Value> variable_text(std::string_view n, const SourceSpan& w) override {
      auto v = MapSubstituter::variable_text(n, w);
      if (v) *v = Value{v->text, file, 1, 10};
      return v;
    }
  } d;
  d.texts = s.texts;
  d.file = file;
  LineReader reader(file);
  LogicalLine line;
  reader.next(line);
  reader.next(line);
  auto words = words_of(line, &d);
  ArgReader args(words[0], {words.begin() + 1, words.end()});
  args.rewind_to(4);
  CHECK(error_text([&] { args.number(); }) ==
        "in.servo:2:20: error: expected a number after 'kp', got 'fast'\n"
        "fix s all servo kp ${kp}\n"
        "                   ^~~~~\n"
        "note: expanded from '${kp}'; variable 'kp' defined at in.servo:1:10\n");
}

TEST_CASE("a number with trailing number characters is read as LIGGGHTS reads it, with a warning") {
  // LIGGGHTS 3.8 accepts a word made of 0-9 . + - e E and reads its leading number (atof).
  Line l("timestep 9.-5 2.5e-3 1.5.2");
  CHECK(l.args.number("a time step") == 9.0);
  CHECK(l.args.number() == 2.5e-3);  // a whole number: no warning
  CHECK(l.args.number() == 1.5);
  const auto warnings = l.args.take_warnings();
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].first.column == 10);
  CHECK(warnings[0].second ==
        "'9.-5' is read as 9 (a time step), as LIGGGHTS 3.8 reads the leading number of a word "
        "and ignores '-5'; did you mean 9.e-5?");
  CHECK(warnings[1].second.find("'1.5.2' is read as 1.5") == 0);
  CHECK(warnings[1].second.find("did you mean") == std::string::npos);
  CHECK(l.args.take_warnings().empty());
  // Other letters, or no leading number, stay errors (LIGGGHTS: "Expected floating point").
  for (const char* word : {"1e-7x", "abc", "-", "e5", "nan"}) {
    CAPTURE(word);
    Line bad(std::string("timestep ") + word);
    CHECK(error_message([&] { bad.args.number("a time step"); }).find("expected a time step") == 0);
  }
}
