#include "script/args.h"

#include <fmt/format.h>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::script {

ArgReader::ArgReader(const Word& command, std::vector<Word> args)
    : command_(&command), args_(std::move(args)) {}

const Word& ArgReader::peek() const { return args_[pos_]; }

bool ArgReader::peek_is(std::string_view keyword) const {
  return !done() && args_[pos_].text == keyword;
}

bool ArgReader::accept(std::string_view keyword) {
  if (!peek_is(keyword)) return false;
  ++pos_;
  return true;
}

const Word& ArgReader::previous() const { return pos_ == 0 ? *command_ : args_[pos_ - 1]; }

void ArgReader::fail(const Word& at, const std::string& message) const {
  script_error(at.span, message);
}

void ArgReader::fail_expected(std::string_view what) const {
  const Word& prev = previous();
  if (done()) {
    // Point just past the previous word: that is where the missing word belongs.
    SourceSpan at = prev.span;
    if (!at.origin) {
      at.column += at.length;
      at.length = 1;
    }
    script_error(at, fmt::format("expected {} after '{}', got end of line", what, prev.text));
  }
  script_error(peek().span,
               fmt::format("expected {} after '{}', got '{}'", what, prev.text, peek().text));
}

const Word& ArgReader::next(std::string_view what) {
  if (done()) fail_expected(what);
  return args_[pos_++];
}

double ArgReader::number(std::string_view what) {
  if (done()) fail_expected(what);
  const Word& w = peek();
  const auto value = parse_double(w.text);
  if (value) {
    ++pos_;
    return *value;
  }
  // LIGGGHTS reads the leading number and ignores the rest: so do we, and say so.
  const auto leading = parse_leading_double(w.text);
  if (!leading) fail_expected(what);
  const std::string read = w.text.substr(0, leading->used);
  const std::string rest = w.text.substr(leading->used);
  std::string intended;
  if ((rest.front() == '-' || rest.front() == '+') && rest.size() > 1 &&
      parse_integer(rest.substr(1)))
    intended = fmt::format("; did you mean {}e{}?", read, rest);
  warnings_.push_back(
      {w.span, fmt::format("'{}' is read as {} ({}), as LIGGGHTS 3.8 reads the "
                           "leading number of a word and ignores '{}'{}",
                           w.text, format_g(leading->value, 15), what, rest, intended)});
  ++pos_;
  return leading->value;
}

long long ArgReader::integer(std::string_view what) {
  if (done()) fail_expected(what);
  const auto value = parse_integer(peek().text);
  if (!value) fail_expected(what);
  ++pos_;
  return *value;
}

std::string ArgReader::choice(std::string_view what, const std::vector<std::string>& allowed) {
  if (done()) fail_expected(what);
  for (const auto& a : allowed) {
    if (peek().text == a) {
      ++pos_;
      return a;
    }
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const Word& prev = previous();
  throw Error(ErrorKind::script,
              fmt::format("expected {} after '{}', got '{}'{}", what, prev.text, peek().text,
                          did_you_mean(peek().text, allowed)),
              peek().span, {"allowed: " + list});
}

bool ArgReader::yes_no(std::string_view what) { return choice(what, {"yes", "no"}) == "yes"; }

Vec3 ArgReader::vec3(std::string_view what) {
  Vec3 v;
  v.x = number(what);
  v.y = number(what);
  v.z = number(what);
  return v;
}

NumberOrVariable ArgReader::number_or_variable(std::string_view what) {
  if (done()) fail_expected(what);
  NumberOrVariable out;
  const Word& w = peek();
  out.span = w.span;
  if (w.text.size() > 2 && w.text.compare(0, 2, "v_") == 0) {
    out.variable = w.text.substr(2);
  } else if (const auto value = parse_double(w.text)) {
    out.value = *value;
  } else {
    fail_expected(what);
  }
  ++pos_;
  return out;
}

void ArgReader::expect_end() const {
  if (done()) return;
  script_error(peek().span,
               fmt::format("unexpected '{}' after '{}'", peek().text, previous().text));
}

}  // namespace servodem::script
