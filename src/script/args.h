#pragma once
// The typed argument reader every command uses. It walks the words after the command word and
// throws script errors that point at the offending word, worded as
//   in.servo:14:57: error: expected a number after 'kp', got 'fast'

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "script/word.h"
#include "util/vec3.h"

namespace servodem::script {

/// A number written literally, or a `v_name` reference evaluated later.
struct NumberOrVariable {
  double value = 0;      ///< the number (unused when is_variable())
  std::string variable;  ///< the variable name without `v_`, or empty
  SourceSpan span;       ///< the word
  bool is_variable() const { return !variable.empty(); }
};

class ArgReader {
 public:
  ArgReader(const Word& command, std::vector<Word> args);

  bool done() const { return pos_ >= args_.size(); }
  std::size_t remaining() const { return args_.size() - pos_; }
  std::size_t position() const { return pos_; }
  void rewind_to(std::size_t position) { pos_ = position; }
  const std::vector<Word>& words() const { return args_; }  ///< all arguments
  const Word& command() const { return *command_; }

  const Word& peek() const;  ///< precondition !done()
  bool peek_is(std::string_view keyword) const;
  /// Consumes the next word if it equals `keyword`.
  bool accept(std::string_view keyword);
  /// The next word; "expected <what> after '<previous>', got end of line" when there is none.
  const Word& next(std::string_view what);
  /// The last consumed word (the command word before any is consumed).
  const Word& previous() const;

  /// "expected <what> after 'kp', got 'fast'". A word of number characters that is no whole
  /// number ("9.-5") gives its leading number, as LIGGGHTS reads it, and a warning.
  double number(std::string_view what = "a number");
  /// Warnings about words read so far (located); the interpreter prints them after the command.
  std::vector<std::pair<SourceSpan, std::string>> take_warnings() { return std::move(warnings_); }
  /// Like number() but rejects `12.5` and `1e3`.
  long long integer(std::string_view what = "an integer");
  /// One of `allowed`; a near miss adds "did you mean", and a note lists the allowed words.
  std::string choice(std::string_view what, const std::vector<std::string>& allowed);
  /// `yes` or `no`.
  bool yes_no(std::string_view what = "'yes' or 'no'");
  /// Three numbers, e.g. a vector or point (each error names `what`).
  Vec3 vec3(std::string_view what = "a number");
  /// A number or `v_name`.
  NumberOrVariable number_or_variable(std::string_view what = "a number or v_name");
  /// "unexpected '<word>' after '<previous>'" if words are left.
  void expect_end() const;

  [[noreturn]] void fail(const Word& at, const std::string& message) const;
  /// "expected <what> after '<previous>', got '<next word>'" (or "got end of line").
  [[noreturn]] void fail_expected(std::string_view what) const;

 private:
  const Word* command_;
  std::vector<Word> args_;
  std::size_t pos_ = 0;
  std::vector<std::pair<SourceSpan, std::string>> warnings_;
};

}  // namespace servodem::script
