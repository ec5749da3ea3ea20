#pragma once
// The lexical layer of LIGGGHTS-style scripts (see grammar/lexical.md): physical lines are
// joined into logical lines (`&`, multi-line triple quotes), comments are stripped, `$`
// references are substituted and the result is split into words. Every character of a logical
// line remembers its physical line and column so words keep exact spans.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script/word.h"
#include "util/source.h"

namespace servodem::script {

/// Reads script files by name; tests use MemoryFileReader so they need no disk.
class FileReader {
 public:
  virtual ~FileReader() = default;
  /// The file's lines; throws an io error naming `path` when it cannot be read.
  virtual std::shared_ptr<const SourceFile> read(const std::string& path) = 0;
};

/// Reads from the file system, relative to the working directory (as LIGGGHTS does).
class DiskFileReader : public FileReader {
 public:
  std::shared_ptr<const SourceFile> read(const std::string& path) override;
};

/// In-memory files for tests; a missing name fails exactly as a missing file on disk.
class MemoryFileReader : public FileReader {
 public:
  void add(const std::string& path, const std::string& text) { files_[path] = text; }
  std::shared_ptr<const SourceFile> read(const std::string& path) override;

 private:
  std::map<std::string, std::string> files_;
};

/// The io error for a script file that cannot be opened: "cannot open input script 'x': why".
[[noreturn]] void cannot_open_script(const std::string& path, const std::string& why);

/// Where one character of a logical line came from.
struct CharOrigin {
  int line = 0;    ///< 1-based physical line
  int column = 0;  ///< 1-based column
  int length = 1;  ///< >1 for characters produced by a `$` reference: the reference's length
  std::shared_ptr<const SubstitutionOrigin> origin;  ///< set for substituted characters
};

/// One logical line: text plus a per-character map back to the physical file.
struct LogicalLine {
  std::shared_ptr<const SourceFile> file;
  std::string text;
  std::vector<CharOrigin>
      origins;         ///< origins[i] belongs to text[i]; origins.size() == text.size()
  int first_line = 0;  ///< physical line where the logical line starts (1-based)
  int last_line = 0;   ///< physical line where it ends

  /// The span of characters [begin, end) (end > begin), merged onto the first character's line.
  SourceSpan span(std::size_t begin, std::size_t end) const;
  /// A span at the end of the line (for "got end of line" errors).
  SourceSpan end_span() const;
};

/// Builds a logical line whose characters map onto a word: exactly when the word is a quoted
/// word written literally on one physical line, otherwise every character maps to the word.
/// Used for the second substitution of `print`, `if` and `run every` texts.
LogicalLine line_from_word(const Word& word);

/// Reads logical lines from a file, one after another. Cheap to copy; `rewind()` serves `jump`.
class LineReader {
 public:
  explicit LineReader(std::shared_ptr<const SourceFile> file) : file_(std::move(file)) {}
  /// The next logical line (joined over `&` and open triple quotes), or false at end of file.
  /// Throws a script error for `&` on the last line or a triple quote never closed.
  bool next(LogicalLine& out);
  void rewind() { next_line_ = 0; }
  const std::shared_ptr<const SourceFile>& file() const { return file_; }
  int next_line() const { return next_line_ + 1; }  ///< 1-based physical line read next

 private:
  std::shared_ptr<const SourceFile> file_;
  std::size_t next_line_ = 0;
};

/// What `$` references are replaced with; the interpreter implements it over its variables.
class Substituter {
 public:
  struct Value {
    std::string text;                                ///< the replacement text
    std::shared_ptr<const SourceFile> defined_file;  ///< where the variable was defined (null:
    int defined_line = 0;                            ///< command line)
    int defined_column = 0;
  };
  virtual ~Substituter() = default;
  /// The text of variable `name`, or nullopt when it does not exist. `where` is the reference,
  /// for errors while evaluating (e.g. an equal-style formula dividing by zero).
  virtual std::optional<Value> variable_text(std::string_view name, const SourceSpan& where) = 0;
  /// All variable names, for "did you mean".
  virtual std::vector<std::string> variable_names() const = 0;
  /// The value of an immediate `$(expr)`: `expression` (the text inside the parentheses, its
  /// characters mapped to the script) evaluated equal-style and printed with `format` (a printf
  /// format for one double; "%.20g" when the reference has no `:fmt`).
  virtual std::string immediate(const LogicalLine& expression, std::string_view format) = 0;
};

/// Removes a `#` comment (outside quotes) from the line, in place.
void strip_comment(LogicalLine& line);

/// Replaces `$x`, `${name}`, `$(expr)`, `$(expr:%fmt)` outside quotes, in place. Substituted
/// text is not scanned again. Returns true when anything was replaced (so echo can show it).
/// Errors (script, at the reference): undefined variable (with a near name), missing `}` or
/// `)`, `$` at the end of the line.
bool substitute(LogicalLine& line, Substituter& substituter);

/// Splits a (stripped, substituted) logical line into words; quotes group and are removed.
/// Errors: unbalanced quotes, a closing quote not followed by whitespace.
std::vector<Word> split_words(const LogicalLine& line);

/// strip_comment + substitute (when `substituter` is non-null) + split_words.
std::vector<Word> words_of(LogicalLine line, Substituter* substituter);

}  // namespace servodem::script
