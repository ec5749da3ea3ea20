#include <doctest/doctest.h>

#include "test_support.h"

using namespace servodem;
using namespace servodem::script;
using namespace servodem::script::testing;

TEST_CASE("words keep exact columns, also after an & join and with tabs") {
  const auto lines = lex("fix  grav all &\n\tgravity 9.81\n\n# only a comment\nrun 10\n");
  REQUIRE(lines.size() == 4);
  REQUIRE(lines[0].size() == 5);
  CHECK(lines[0][1].text == "grav");
  CHECK(lines[0][1].span.line == 1);
  CHECK(lines[0][1].span.column == 6);
  CHECK(lines[0][1].span.length == 4);
  CHECK(lines[0][3].text == "gravity");
  CHECK(lines[0][3].span.line == 2);
  CHECK(lines[0][3].span.column == 2);
  CHECK(lines[0][4].span.column == 10);
  CHECK(lines[1].empty());
  CHECK(lines[2].empty());
  CHECK(lines[3][0].span.line == 5);
}

TEST_CASE("& replaces itself with the next line, no space inserted; trailing blanks ignored") {
  CHECK(show(lex("run 10&  \n00\n")[0]) == "[run] [1000]");
  const auto w = lex("run 10&\n00\n")[0];
  // A word joined over two lines starts where it starts.
  CHECK(w[1].span.line == 1);
  CHECK(w[1].span.column == 5);
  CHECK(show(lex("a &\nb &\nc\n")[0]) == "[a] [b] [c]");
  // A comment after & means the line does not continue.
  CHECK(lex("a & # x\nb\n").size() == 2);
}

TEST_CASE("triple quotes may span lines and keep the line break") {
  const auto lines = lex("print \"\"\"first\nsecond\"\"\" screen no\nrun 1\n");
  REQUIRE(lines.size() == 2);
  CHECK(lines[0][1].text == "first\nsecond");
  CHECK(lines[0][1].quoted);
  CHECK(lines[0][2].span.line == 2);
  CHECK(lines[0][2].span.column == 11);
  CHECK(lines[1][0].span.line == 3);
}

TEST_CASE("CRLF line ends are accepted") { CHECK(show(lex("a b\r\nc\r\n")[1]) == "[c]"); }

TEST_CASE("lexical errors show file:line:col, the line and a caret") {
  CHECK(error_text([] { lex("print \"hello world\n"); }) ==
        "in.test:1:7: error: unbalanced quotes: this \" is never closed\n"
        "print \"hello world\n"
        "      ^\n");
  CHECK(error_text([] { lex("print 'it'x\n"); }) ==
        "in.test:1:11: error: a closing quote must be followed by a space\n"
        "print 'it'x\n"
        "          ^\n");
  CHECK(error_text([] { lex("run 10\nrun 20 &\n"); }) ==
        "in.test:2:8: error: '&' continues the last line of the file onto nothing\n"
        "run 20 &\n"
        "       ^\n");
  CHECK(error_text([] { lex("print \"\"\"never\nclosed\n"); }) ==
        "in.test:1:7: error: unbalanced quotes: this \"\"\" is never closed\n"
        "print \"\"\"never\n"
        "      ^~~\n");
  // Tabs are kept in the caret line so the caret sits under the word.
  CHECK(error_text([] { lex("\tprint\t\"x\n"); }) ==
        "in.test:1:8: error: unbalanced quotes: this \" is never closed\n"
        "\tprint\t\"x\n"
        "\t     \t^\n");
}

TEST_CASE("substitution: $x, ${name}, immediates, no rescanning, nothing inside quotes") {
  MapSubstituter s;
  s.texts = {{"x", "5"}, {"kp", "2.5"}, {"cmd", "fix 1 all"}, {"y", "$x"}, {"h", "a#b"}};
  CHECK(show(lex("v $x $xy ${kp}\n", &s)[0]) == "[v] [5] [5y] [2.5]");
  CHECK(show(lex("${cmd} gravity\n", &s)[0]) == "[fix] [1] [all] [gravity]");
  CHECK(show(lex("no ${y} rescan\n", &s)[0]) == "[no] [$x] [rescan]");
  CHECK(show(lex("p ${h} c\n", &s)[0]) == "[p] [a#b] [c]");
  CHECK(show(lex("p \"$x ${kp}\" '$x'\n", &s)[0]) == "[p] [\"$x ${kp}\"] [\"$x\"]");
  CHECK(show(lex("v $(2*PI) $(1/3:%.4f) $(10:%g)\n", &s)[0]) ==
        "[v] [6.283185307179586232] [0.3333] [10]");
  CHECK(show(lex("v $( (1+2)*(3+4) )\n", &s)[0]) == "[v] [21]");
}

TEST_CASE("a substituted word points at its $ reference and carries its origin") {
  MapSubstituter s;
  s.texts = {{"kp", "fast"}};
  const auto w = lex("fix s all servo kp ${kp} ctrlPV force\n", &s)[0];
  REQUIRE(w.size() == 8);
  CHECK(w[5].text == "fast");
  CHECK(w[5].span.column == 20);
  CHECK(w[5].span.length == 5);
  REQUIRE(w[5].span.origin);
  CHECK(w[5].span.origin->reference == "${kp}");
  CHECK(w[5].span.origin->variable == "kp");
  // Literal words after the substitution keep their own columns.
  CHECK(w[6].span.column == 26);
  // Two words from one reference both point at it.
  s.texts = {{"two", "a b"}};
  const auto v = lex("x ${two}\n", &s)[0];
  CHECK(v[1].span.column == 3);
  CHECK(v[2].span.column == 3);
  CHECK(v[2].span.length == 6);
}

TEST_CASE("substitution errors point at the reference") {
  MapSubstituter s;
  s.texts = {{"radius", "1"}};
  CHECK(error_text([&] { lex("set type 1 diameter ${raduis}\n", &s); }) ==
        "in.test:1:21: error: unknown variable 'raduis' in '${raduis}', did you mean 'radius'?\n"
        "set type 1 diameter ${raduis}\n"
        "                    ^~~~~~~~~\n");
  CHECK(error_text([&] { lex("print ${x\n", &s); }) ==
        "in.test:1:7: error: missing '}' after '${x'\n"
        "print ${x\n"
        "      ^~~\n");
  CHECK(error_text([&] { lex("print $(1+2\n", &s); }) ==
        "in.test:1:7: error: missing ')' to close the immediate formula '$('\n"
        "print $(1+2\n"
        "      ^~~~~\n");
  CHECK(error_text([&] { lex("print $(1/0)\n", &s); }) ==
        "in.test:1:10: error: division by zero\n"
        "print $(1/0)\n"
        "         ^\n");
  CHECK(error_text([&] { lex("print $\n", &s); }) ==
        "in.test:1:7: error: '$' must be followed by a variable name, '{' or '('\n"
        "print $\n"
        "      ^\n");
  CHECK(error_text([&] { lex("print $()\n", &s); }) ==
        "in.test:1:7: error: empty immediate formula '$()'\n"
        "print $()\n"
        "      ^~~\n");
  // A formula error after an & join points into the second physical line.
  CHECK(error_text([&] { lex("print $(1+&\n sqr(2))\n", &s); }) ==
        "in.test:2:2: error: unknown function 'sqr', did you mean 'sqrt'?\n"
        " sqr(2))\n"
        " ^~~\n");
}

TEST_CASE("line_from_word maps a quoted word's characters to their columns") {
  const auto w = lex("print \"a ${b\"\n")[0];
  LogicalLine l = line_from_word(w[1]);
  CHECK(l.text == "a ${b");
  MapSubstituter s;
  CHECK(error_text([&] { substitute(l, s); }) ==
        "in.test:1:10: error: missing '}' after '${b'\n"
        "print \"a ${b\"\n"
        "         ^~~\n");
}

TEST_CASE("file readers: in memory and on disk, a missing file names its path") {
  MemoryFileReader memory;
  memory.add("in.a", "run 1\n");
  CHECK(memory.read("in.a")->lines.at(0) == "run 1");
  CHECK(error_text([&] { memory.read("in.missing"); }) ==
        "error: cannot open input script 'in.missing': No such file or directory\n");
  DiskFileReader disk;
  CHECK(error_text([&] { disk.read("/nonexistent/in.x"); }) ==
        "error: cannot open input script '/nonexistent/in.x': No such file or directory\n");
  const auto self = disk.read(std::string(SERVODEM_SOURCE_DIR) + "/grammar/lexical.md");
  CHECK(self->lines.at(0) == "# Lexical rules of servodem scripts");
}
