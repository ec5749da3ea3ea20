#pragma once
// Where script text came from: files, physical lines and spans within them. Every token
// carries a span from the first read so any error can point at the offending word.

#include <memory>
#include <string>
#include <vector>

namespace servodem {

/// A script file (or standard input, or an in-memory test file) split into physical lines.
struct SourceFile {
  std::string name;                ///< as shown in messages, e.g. "in.servo"
  std::vector<std::string> lines;  ///< physical lines without their line terminators

  static std::shared_ptr<const SourceFile> from_text(std::string name, const std::string& text);
};

struct SourceSpan;

/// Why a word is not literally in the file: it came from a `$` substitution.
struct SubstitutionOrigin {
  std::string reference;                           ///< the text that was replaced, e.g. "${kp}"
  std::string variable;                            ///< the variable name, e.g. "kp"
  std::shared_ptr<const SourceFile> defined_file;  ///< where the variable was defined (may be null:
  int defined_line = 0;                            ///< command line, or built in)
  int defined_column = 0;
};

/// A range of characters on one physical line (1-based line and column, length in bytes).
struct SourceSpan {
  std::shared_ptr<const SourceFile> file;
  int line = 0;
  int column = 0;
  int length = 1;
  std::shared_ptr<const SubstitutionOrigin> origin;  ///< set when the text came from a `$`

  bool valid() const { return file != nullptr && line > 0; }
};

}  // namespace servodem
