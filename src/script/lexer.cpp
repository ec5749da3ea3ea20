#include "script/lexer.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::script {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_triple(const std::string& text, std::size_t i) {
  return i + 2 < text.size() && text[i] == '"' && text[i + 1] == '"' && text[i + 2] == '"';
}

// Scans quoted regions with the rule of split_words: a quote opens a group only at the start
// of a word. Calls on_plain(i) for every character outside quotes and returns false if `stop`
// asked to stop early.
template <typename Plain>
void scan_unquoted(const std::string& text, Plain&& on_plain) {
  std::size_t i = 0;
  while (i < text.size()) {
    const bool word_start = i == 0 || is_space(text[i - 1]);
    const char c = text[i];
    if (word_start && (c == '"' || c == '\'')) {
      std::size_t close;
      if (is_triple(text, i)) {
        close = text.find("\"\"\"", i + 3);
        if (close == std::string::npos) return;
        i = close + 3;
      } else {
        close = text.find(c, i + 1);
        if (close == std::string::npos) return;
        i = close + 1;
      }
      continue;
    }
    // on_plain returns the index to continue at (it may consume several characters).
    i = on_plain(i);
  }
}

int count_triples(const std::string& text) {
  int n = 0;
  for (std::size_t i = text.find("\"\"\""); i != std::string::npos; i = text.find("\"\"\"", i + 3))
    ++n;
  return n;
}

}  // namespace

[[noreturn]] void cannot_open_script(const std::string& path, const std::string& why) {
  io_error(fmt::format("cannot open input script '{}': {}", path, why));
}

std::shared_ptr<const SourceFile> DiskFileReader::read(const std::string& path) {
  // A folder reads as empty and a FIFO or a device blocks or never ends: a script (main,
  // include, jump) must be a regular file.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    cannot_open_script(path, S_ISDIR(st.st_mode)    ? "it is a directory, not a file"
                             : S_ISFIFO(st.st_mode) ? "it is a pipe (FIFO), not a regular file"
                                                    : "it is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) cannot_open_script(path, std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return SourceFile::from_text(path, text.str());
}

std::shared_ptr<const SourceFile> MemoryFileReader::read(const std::string& path) {
  auto it = files_.find(path);
  if (it == files_.end()) cannot_open_script(path, std::strerror(ENOENT));
  return SourceFile::from_text(path, it->second);
}

SourceSpan LogicalLine::span(std::size_t begin, std::size_t end) const {
  if (origins.empty()) return end_span();
  if (begin >= origins.size()) return end_span();
  if (end > origins.size()) end = origins.size();
  if (end <= begin) end = begin + 1;
  const CharOrigin& first = origins[begin];
  const CharOrigin& last = origins[end - 1];
  SourceSpan s;
  s.file = file;
  s.line = first.line;
  s.column = first.column;
  const int end_column = last.column + last.length;
  s.length = (last.line == first.line && end_column > first.column) ? end_column - first.column
                                                                    : first.length;
  for (std::size_t i = begin; i < end; ++i) {
    if (origins[i].origin) {
      s.origin = origins[i].origin;
      break;
    }
  }
  return s;
}

SourceSpan LogicalLine::end_span() const {
  SourceSpan s;
  s.file = file;
  if (origins.empty()) {
    s.line = first_line;
    s.column = 1;
    if (file && first_line >= 1 && first_line <= static_cast<int>(file->lines.size()))
      s.column = static_cast<int>(file->lines[static_cast<std::size_t>(first_line - 1)].size()) + 1;
    return s;
  }
  const CharOrigin& last = origins.back();
  s.line = last.line;
  s.column = last.column + last.length;
  s.origin = last.origin;
  return s;
}

LogicalLine line_from_word(const Word& word) {
  LogicalLine line;
  line.file = word.span.file;
  line.first_line = line.last_line = word.span.line;
  line.text = word.text;
  line.origins.reserve(word.text.size());
  const std::size_t n = word.text.size();
  int offset = -1;  // column of text[0] when the word is written literally on one line
  if (word.span.valid() && !word.span.origin &&
      word.span.line <= static_cast<int>(word.span.file->lines.size())) {
    const std::string& physical =
        word.span.file->lines[static_cast<std::size_t>(word.span.line - 1)];
    for (int quote : {0, 1, 3}) {
      if ((quote == 0) == word.quoted) continue;
      if (word.span.length != static_cast<int>(n) + 2 * quote) continue;
      const std::size_t start = static_cast<std::size_t>(word.span.column - 1 + quote);
      if (start + n <= physical.size() && physical.compare(start, n, word.text) == 0) {
        offset = word.span.column + quote;
        break;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    CharOrigin o;
    if (offset > 0) {
      o.line = word.span.line;
      o.column = offset + static_cast<int>(i);
    } else {
      o.line = word.span.line;
      o.column = word.span.column;
      o.length = word.span.length;
      o.origin = word.span.origin;
    }
    line.origins.push_back(std::move(o));
  }
  return line;
}

bool LineReader::next(LogicalLine& out) {
  const auto& lines = file_->lines;
  if (next_line_ >= lines.size()) return false;
  out = LogicalLine{};
  out.file = file_;
  out.first_line = static_cast<int>(next_line_) + 1;
  while (true) {
    const int line_no = static_cast<int>(next_line_) + 1;
    const std::string& physical = lines[next_line_++];
    std::size_t keep = physical.size();
    while (keep > 0 && (physical[keep - 1] == ' ' || physical[keep - 1] == '\t')) --keep;
    const bool continued = keep > 0 && physical[keep - 1] == '&';
    const std::size_t take = continued ? keep - 1 : physical.size();
    for (std::size_t i = 0; i < take; ++i) {
      out.text += physical[i];
      out.origins.push_back(CharOrigin{line_no, static_cast<int>(i) + 1, 1, nullptr});
    }
    out.last_line = line_no;
    if (continued) {
      if (next_line_ >= lines.size()) {
        SourceSpan at{file_, line_no, static_cast<int>(keep), 1, nullptr};
        script_error(at, "'&' continues the last line of the file onto nothing");
      }
      continue;
    }
    if (count_triples(out.text) % 2 == 1) {
      if (next_line_ >= lines.size()) {
        // Point at the opening triple quote that is never closed.
        std::size_t open = std::string::npos;
        for (std::size_t i = out.text.find("\"\"\""); i != std::string::npos;
             i = out.text.find("\"\"\"", i + 3))
          open = i;
        SourceSpan at = out.span(open, open + 3);
        script_error(at, "unbalanced quotes: this \"\"\" is never closed");
      }
      out.text += '\n';
      out.origins.push_back(CharOrigin{line_no, static_cast<int>(physical.size()) + 1, 1, nullptr});
      continue;
    }
    return true;
  }
}

void strip_comment(LogicalLine& line) {
  std::size_t cut = std::string::npos;
  scan_unquoted(line.text, [&](std::size_t i) {
    if (line.text[i] == '#') {
      cut = i;
      return line.text.size();
    }
    return i + 1;
  });
  if (cut != std::string::npos) {
    line.text.resize(cut);
    line.origins.resize(cut);
  }
}

namespace {
constexpr std::size_t max_substituted_line_chars = std::size_t{1} << 24;  // 16 Mi
}  // namespace

bool substitute(LogicalLine& line, Substituter& substituter) {
  if (line.text.find('$') == std::string::npos) return false;
  std::string text;
  std::vector<CharOrigin> origins;
  text.reserve(line.text.size());
  origins.reserve(line.origins.size());
  std::size_t copied = 0;  // line.text[copied..] not yet copied to text
  bool changed = false;
  const std::string& in = line.text;

  auto copy_to = [&](std::size_t end) {
    for (; copied < end; ++copied) {
      text += in[copied];
      origins.push_back(line.origins[copied]);
    }
  };

  scan_unquoted(in, [&](std::size_t i) -> std::size_t {
    if (in[i] != '$') return i + 1;
    copy_to(i);
    std::size_t end;  // one past the reference
    std::string name;
    std::string replacement;
    std::shared_ptr<SubstitutionOrigin> origin;
    if (i + 1 >= in.size() || is_space(in[i + 1])) {
      script_error(line.span(i, i + 1), "'$' must be followed by a variable name, '{' or '('");
    }
    if (in[i + 1] == '{') {
      const std::size_t close = in.find('}', i + 2);
      if (close == std::string::npos)
        script_error(line.span(i, in.size()), "missing '}' after '" + in.substr(i) + "'");
      name = in.substr(i + 2, close - i - 2);
      end = close + 1;
    } else if (in[i + 1] == '(') {
      int depth = 0;
      std::size_t close = std::string::npos;
      for (std::size_t k = i + 1; k < in.size(); ++k) {
        if (in[k] == '(') ++depth;
        if (in[k] == ')' && --depth == 0) {
          close = k;
          break;
        }
      }
      if (close == std::string::npos)
        script_error(line.span(i, in.size()), "missing ')' to close the immediate formula '$('");
      end = close + 1;
      std::size_t expr_end = close;
      std::string format = "%.20g";
      const std::size_t colon = in.rfind(':', close);
      if (colon != std::string::npos && colon > i + 1 && colon + 1 < close &&
          in[colon + 1] == '%') {
        format = in.substr(colon + 1, close - colon - 1);
        expr_end = colon;
      }
      LogicalLine expr;
      expr.file = line.file;
      expr.first_line = line.origins[i].line;
      expr.last_line = line.last_line;
      expr.text = in.substr(i + 2, expr_end - i - 2);
      expr.origins.assign(line.origins.begin() + static_cast<std::ptrdiff_t>(i + 2),
                          line.origins.begin() + static_cast<std::ptrdiff_t>(expr_end));
      if (expr.text.find_first_not_of(" \t") == std::string::npos)
        script_error(line.span(i, end), "empty immediate formula '" + in.substr(i, end - i) + "'");
      replacement = substituter.immediate(expr, format);
    } else {
      name = in.substr(i + 1, 1);
      end = i + 2;
    }
    const SourceSpan where = line.span(i, end);
    if (in[i + 1] != '(') {
      auto value = substituter.variable_text(name, where);
      if (!value) {
        script_error(where,
                     fmt::format("unknown variable '{}' in '{}'{}", name, in.substr(i, end - i),
                                 did_you_mean(name, substituter.variable_names())));
      }
      replacement = std::move(value->text);
      origin = std::make_shared<SubstitutionOrigin>();
      origin->reference = in.substr(i, end - i);
      origin->variable = name;
      origin->defined_file = value->defined_file;
      origin->defined_line = value->defined_line;
      origin->defined_column = value->defined_column;
    }
    // Every character carries its origin (32 bytes): a variable doubled in a loop would fill
    // the memory in one command, with no step boundary for -timeout to stop at.
    if (text.size() + replacement.size() > max_substituted_line_chars)
      script_error(where, fmt::format("substituting '{}' ({} characters) makes the line longer "
                                      "than {} characters",
                                      in.substr(i, std::min<std::size_t>(end - i, 40)),
                                      replacement.size(), max_substituted_line_chars));
    text += replacement;
    origins.insert(origins.end(), replacement.size(),
                   CharOrigin{where.line, where.column, where.length, origin});
    copied = end;
    changed = true;
    return end;
  });
  copy_to(in.size());
  line.text = std::move(text);
  line.origins = std::move(origins);
  return changed;
}

std::vector<Word> split_words(const LogicalLine& line) {
  std::vector<Word> words;
  const std::string& t = line.text;
  std::size_t i = 0;
  while (i < t.size()) {
    if (is_space(t[i])) {
      ++i;
      continue;
    }
    Word w;
    const std::size_t begin = i;
    if (t[i] == '"' || t[i] == '\'') {
      const bool triple = is_triple(t, i);
      const std::size_t q = triple ? 3 : 1;
      const std::size_t close = triple ? t.find("\"\"\"", i + 3) : t.find(t[i], i + 1);
      if (close == std::string::npos) {
        const std::string quote = triple ? "\"\"\"" : std::string(1, t[i]);
        script_error(line.span(i, i + q), "unbalanced quotes: this " + quote + " is never closed");
      }
      w.text = t.substr(i + q, close - i - q);
      w.quoted = true;
      i = close + q;
      if (i < t.size() && !is_space(t[i]))
        script_error(line.span(i, i + 1), "a closing quote must be followed by a space");
    } else {
      while (i < t.size() && !is_space(t[i])) ++i;
      w.text = t.substr(begin, i - begin);
    }
    w.span = line.span(begin, i);
    words.push_back(std::move(w));
  }
  return words;
}

std::vector<Word> words_of(LogicalLine line, Substituter* substituter) {
  strip_comment(line);
  if (substituter) substitute(line, *substituter);
  return split_words(line);
}

}  // namespace servodem::script
