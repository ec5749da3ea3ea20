// Every example in grammar/lexical.md and grammar/expressions.md must hold.

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "test_support.h"

using namespace servodem;
using namespace servodem::script;
using namespace servodem::script::testing;

namespace {

struct Example {
  std::string input, relation, expected;
  int line = 0;
};

std::vector<Example> examples_of(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::vector<Example> out;
  std::string line;
  bool inside = false;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) {
      inside = line == "```examples";
      continue;
    }
    if (!inside || line.empty()) continue;
    Example e;
    e.line = number;
    for (const char* rel : {" => ", " -> ", " !! "}) {
      const auto at = line.find(rel);
      if (at == std::string::npos) continue;
      e.input = line.substr(0, at);
      e.relation = std::string(rel).substr(1, 2);
      e.expected = line.substr(at + 4);
      break;
    }
    REQUIRE_MESSAGE(!e.relation.empty(), path << ":" << number << ": not an example: " << line);
    out.push_back(e);
  }
  return out;
}

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && (s[i + 1] == 'n' || s[i + 1] == 't')) {
      out += s[i + 1] == 'n' ? '\n' : '\t';
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

TEST_CASE("every example in grammar/lexical.md holds") {
  const auto examples = examples_of(std::string(SERVODEM_SOURCE_DIR) + "/grammar/lexical.md");
  CHECK(examples.size() >= 20);
  MapSubstituter subst;
  subst.texts = {{"a", "1.5"}, {"name", "kp"}, {"ref", "$a"}};
  for (const auto& e : examples) {
    INFO("lexical.md:" << e.line << ": " << e.input);
    const std::string input = unescape(e.input);
    if (e.relation == "=>") {
      const auto lines = lex(input, &subst);
      REQUIRE(lines.size() == 1);
      CHECK(show(lines[0]) == unescape(e.expected));
    } else {
      std::string got;
      try {
        lex(input, &subst);
        got = "no error";
      } catch (const Error& err) {
        got = std::to_string(err.where()->line) + ":" + std::to_string(err.where()->column) + ": " +
              err.message();
      }
      CHECK(got == e.expected);
    }
  }
}

TEST_CASE("every example in grammar/expressions.md holds") {
  const auto examples = examples_of(std::string(SERVODEM_SOURCE_DIR) + "/grammar/expressions.md");
  CHECK(examples.size() >= 40);
  MapVariables vars;
  vars.values = {{"a", 2.0}, {"b", 3.0}};
  FakeContext context;
  auto file = SourceFile::from_text("formula", "");
  for (const auto& e : examples) {
    INFO("expressions.md:" << e.line << ": " << e.input);
    auto line_file = SourceFile::from_text("formula", e.input);
    LogicalLine line;
    LineReader(line_file).next(line);
    if (e.relation == "=>") {
      Expression x = Expression::parse(line, FormulaKind::equal);
      CHECK(format_g(x.evaluate(context, vars), 15) == e.expected);
    } else if (e.relation == "->") {
      CHECK(Expression::parse(line, FormulaKind::equal).to_string() == e.expected);
    } else {
      std::string got;
      try {
        Expression x = Expression::parse(line, FormulaKind::equal);
        x.evaluate(context, vars);
        got = "no error";
      } catch (const Error& err) {
        got = std::to_string(err.where()->column) + ": " + err.message();
      }
      CHECK(got == e.expected);
    }
  }
}
