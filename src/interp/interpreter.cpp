#include "interp/interpreter.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

#include "script/style_table.h"
#include "util/error.h"
#include "util/output_file.h"
#include "util/stop_request.h"
#include "util/strings.h"

namespace servodem::interp {

struct Interpreter::Frame {
  explicit Frame(std::shared_ptr<const SourceFile> file) : reader(std::move(file)) {}
  script::LineReader reader;
  SourceKind kind = SourceKind::file;
  SourceSpan included_at;  ///< the file word of the `include` that opened it (invalid: top)
  std::optional<std::string> searching_label;
  SourceSpan jump_at;  ///< the label word of the `jump` that started the search
};

Interpreter::Interpreter(Console& console, std::unique_ptr<script::FileReader> reader)
    : console_(console), reader_(std::move(reader)) {
  register_builtins();
}

Interpreter::~Interpreter() = default;

void Interpreter::add_command(std::string name, CommandHandler handler, CommandFlags flags) {
  commands_[std::move(name)] = Entry{std::move(handler), flags};
}

bool Interpreter::has_command(std::string_view name) const {
  return commands_.find(name) != commands_.end();
}

std::vector<std::string> Interpreter::command_names() const {
  std::vector<std::string> names;
  names.reserve(commands_.size());
  for (const auto& [name, entry] : commands_) names.push_back(name);
  return names;
}

void Interpreter::set_expression_context(script::ExpressionContext* context) {
  variables_.set_context(context);
}

void Interpreter::define_command_line_variable(const std::string& name,
                                               const std::vector<std::string>& values) {
  variables_.define_command_line(name, values);
}

void Interpreter::set_echo(bool screen, bool log) {
  echo_screen_ = screen;
  echo_log_ = log;
}

void Interpreter::run_file(const std::string& path) { run_source(reader_->read(path)); }

void Interpreter::run_source(std::shared_ptr<const SourceFile> file, SourceKind kind) {
  auto frame = std::make_unique<Frame>(std::move(file));
  frame->kind = kind;
  run_frame(std::move(frame));
}

void Interpreter::run_frame(std::unique_ptr<Frame> frame) {
  const std::size_t depth = frames_.size();
  frames_.push_back(std::move(frame));
  try {
    run_frames(depth);
  } catch (...) {
    frames_.resize(depth);
    throw;
  }
  frames_.resize(depth);
}

void Interpreter::run_frames(std::size_t depth) {
  script::LogicalLine line;
  while (frames_.size() > depth && !quit_) {
    Frame& frame = *frames_.back();
    if (!frame.reader.next(line)) {
      if (frame.searching_label) {
        script_error(frame.jump_at, fmt::format("label '{}' not found in '{}'",
                                                *frame.searching_label, frame.reader.file()->name));
      }
      frames_.pop_back();
      continue;
    }
    if (frame.searching_label) {
      // Nothing is substituted or executed while a jump looks for its label.
      script::strip_comment(line);
      std::vector<script::Word> words;
      try {
        words = script::split_words(line);
      } catch (const Error&) {
        continue;  // a line that does not split cannot be the label
      }
      if (words.size() >= 2 && words[0].text == "label" && words[1].text == *frame.searching_label)
        frame.searching_label.reset();
      continue;
    }
    process(std::move(line));
  }
}

void Interpreter::echo_line(const std::string& text) {
  // Echoed lines are the script's text: a terminal escape in it is shown, not obeyed.
  const std::string shown = printable(text) + "\n";
  if (echo_screen_) console_.to_screen(shown);
  if (echo_log_) console_.to_log(shown);
}

void Interpreter::process(script::LogicalLine line) {
  if (echo_screen_ || echo_log_) echo_line(line.text);
  script::strip_comment(line);
  if (script::substitute(line, variables_) && (echo_screen_ || echo_log_)) echo_line(line.text);
  try {
    execute(script::split_words(line));
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::script) throw;
    const std::string hint = missing_continuation_hint(line);
    if (hint.empty()) throw;
    Error with_hint = e;
    with_hint.add_note(hint);
    throw with_hint;
  }
}

std::string Interpreter::missing_continuation_hint(const script::LogicalLine& line) const {
  // A command split over two lines without its '&' fails for what the next line holds; that
  // line starts with a word no command has. Say so, instead of only "missing 'X'".
  if (!line.file || line.last_line < 1) return {};
  const auto& lines = line.file->lines;
  const auto last = static_cast<std::size_t>(line.last_line);
  if (last > lines.size()) return {};
  const std::string& this_line = lines[last - 1];
  const auto end = this_line.find_last_not_of(" \t\r");
  if (end != std::string::npos && this_line[end] == '&') return {};
  for (std::size_t k = last; k < lines.size(); ++k) {
    const std::string& next = lines[k];
    const auto first = next.find_first_not_of(" \t");
    if (first == std::string::npos) continue;  // blank
    if (next[first] == '#') return {};
    const auto word_end = next.find_first_of(" \t", first);
    const std::string word =
        next.substr(first, word_end == std::string::npos ? std::string::npos : word_end - first);
    if (commands_.count(word) || word.find('$') != std::string::npos) return {};
    return fmt::format(
        "line {} starts with '{}', which is no command: a missing '&' at the end "
        "of line {}?",
        k + 1, word, last);
  }
  return {};
}

void Interpreter::execute(std::vector<script::Word> words) {
  if (words.empty()) return;
  const script::Word& name = words.front();
  // Also ends a `label`/`jump` loop that never runs a step.
  if (stop_requested())
    throw Interrupted(fmt::format("stopped by {} before the command '{}' at {}",
                                  stop_reason_text(stop_reason()), name.text,
                                  location_string(name.span)));
  auto it = commands_.find(name.text);
  if (it == commands_.end())
    script::unknown_style(name, fmt::format("unknown command '{}'", name.text), "", command_names(),
                          liggghts_only_commands_);
  // Copy the entry: a handler may replace commands while it runs.
  const Entry entry = it->second;
  Command command{name, script::ArgReader(name, {words.begin() + 1, words.end()}), *this, words};
  if (before_command) before_command(command, entry.flags);
  entry.handler(command);
  for (const auto& [where, text] : command.args.take_warnings()) console_.warning_at(where, text);
}

void Interpreter::execute_line(const std::string& text) {
  auto file = SourceFile::from_text("<command>", text);
  script::LineReader reader(file);
  script::LogicalLine line;
  while (reader.next(line)) {
    script::strip_comment(line);
    script::substitute(line, variables_);
    execute(script::split_words(line));
  }
}

void Interpreter::execute_word(const script::Word& word) {
  script::LogicalLine line = script::line_from_word(word);
  script::strip_comment(line);
  script::substitute(line, variables_);
  execute(script::split_words(line));
}

std::string Interpreter::substitute_word(const script::Word& word) {
  script::LogicalLine line = script::line_from_word(word);
  script::substitute(line, variables_);
  return line.text;
}

// ---------------------------------------------------------------------------------------------
// Control commands.

void Interpreter::register_builtins() {
  const CommandFlags control{.keeps_forces = true};
  auto bind = [this](void (Interpreter::*method)(Command&)) {
    return [this, method](Command& c) { (this->*method)(c); };
  };
  add_command("include", bind(&Interpreter::cmd_include), control);
  add_command("label", bind(&Interpreter::cmd_label), control);
  add_command("jump", bind(&Interpreter::cmd_jump), control);
  add_command("if", bind(&Interpreter::cmd_if), control);
  add_command("print", bind(&Interpreter::cmd_print), control);
  add_command("echo", bind(&Interpreter::cmd_echo), control);
  add_command("log", bind(&Interpreter::cmd_log), control);
  add_command("quit", bind(&Interpreter::cmd_quit), control);
  add_command("variable", bind(&Interpreter::cmd_variable), control);
  add_command("next", bind(&Interpreter::cmd_next), control);
  add_command("shell", bind(&Interpreter::cmd_shell), control);
  // Parallel-only settings: meaningless for a serial program, accepted so scripts run.
  for (const char* name : {"processors", "communicate", "comm_modify"})
    add_command(
        name, [](Command&) {}, control);
}

void Interpreter::cmd_include(Command& c) {
  const script::Word& file_word = c.args.next("a file name");
  c.args.expect_end();
  for (const auto& frame : frames_) {
    if (frame->reader.file()->name != file_word.text) continue;
    Error error(ErrorKind::script, fmt::format("recursive include of '{}'", file_word.text),
                file_word.span);
    for (auto f = frames_.rbegin(); f != frames_.rend(); ++f) {
      if (!(*f)->included_at.valid()) break;
      error.add_note(fmt::format("'{}' is included at {}", (*f)->reader.file()->name,
                                 location_string((*f)->included_at)));
    }
    throw error;
  }
  // Each include nests a C++ frame: bound the chain (real scripts nest a handful) so that a
  // runaway chain of files is a located error, not a stack overflow.
  constexpr std::size_t max_include_depth = 200;
  if (frames_.size() > max_include_depth)
    script_error(file_word.span,
                 fmt::format("include nested more than {} files deep (does a file include "
                             "itself through others?)",
                             max_include_depth));
  auto file = at_location(file_word.span, [&] { return reader_->read(file_word.text); });
  // The included file runs to its end now, then the including line's caller continues.
  auto frame = std::make_unique<Frame>(std::move(file));
  frame->included_at = file_word.span;
  run_frame(std::move(frame));
}

void Interpreter::cmd_label(Command& c) {
  c.args.next("a label name");
  c.args.expect_end();
}

void Interpreter::cmd_jump(Command& c) {
  const script::Word& file_word = c.args.next("a file name or SELF");
  const script::Word* label = c.args.done() ? nullptr : &c.args.next("a label");
  c.args.expect_end();
  if (skip_next_jump_) {
    // The variables of the last `next` ran out: this jump ends the loop.
    skip_next_jump_ = false;
    return;
  }
  if (frames_.empty()) script_error(file_word.span, "jump can only be used in a script file");
  Frame& frame = *frames_.back();
  if (file_word.text == "SELF") {
    if (frame.kind == SourceKind::standard_input)
      script_error(file_word.span,
                   "jump SELF cannot be used when the script is read from standard input");
    frame.reader.rewind();
  } else {
    auto file = at_location(file_word.span, [&] { return reader_->read(file_word.text); });
    frame.reader = script::LineReader(std::move(file));
    frame.kind = SourceKind::file;
  }
  if (label) {
    frame.searching_label = label->text;
    frame.jump_at = label->span;
  }
}

void Interpreter::cmd_if(Command& c) {
  struct Branch {
    const script::Word* condition = nullptr;  // null: else
    std::vector<const script::Word*> commands;
  };
  std::vector<Branch> branches;
  branches.push_back({&c.args.next("a condition"), {}});
  if (!c.args.accept("then")) c.args.fail_expected("'then'");
  auto read_commands = [&](Branch& b) {
    while (!c.args.done() && !c.args.peek_is("elif") && !c.args.peek_is("else"))
      b.commands.push_back(&c.args.next("a command"));
    if (b.commands.empty()) c.args.fail_expected("a command");
  };
  read_commands(branches.back());
  while (!c.args.done()) {
    if (c.args.accept("elif")) {
      branches.push_back({&c.args.next("a condition"), {}});
      read_commands(branches.back());
    } else {
      c.args.accept("else");
      branches.push_back({nullptr, {}});
      read_commands(branches.back());
      c.args.expect_end();
    }
  }
  for (const Branch& b : branches) {
    if (b.condition) {
      script::LogicalLine condition = script::line_from_word(*b.condition);
      script::substitute(condition, variables_);
      if (condition.text.find_first_not_of(" \t") == std::string::npos)
        script_error(b.condition->span, "empty condition in if");
      double truth = 0.0;
      try {
        truth = variables_.evaluate_formula(condition);
      } catch (Error& e) {
        // `if "${mode} == yes"` is a common wish, but LIGGGHTS 3.8 compares numbers only.
        if (e.message().rfind("unknown thermo keyword", 0) == 0)
          e.add_note(
              "if compares numbers, as in LIGGGHTS 3.8 (which has no string comparison): "
              "give the choice a number, e.g. `variable use_servo equal 1` and "
              "`if \"${use_servo} == 1\" then ...`");
        throw;
      }
      if (truth == 0.0) continue;
    }
    ++if_depth_;
    try {
      for (const script::Word* command : b.commands) {
        if (quit_) break;
        execute_word(*command);
      }
    } catch (...) {
      --if_depth_;
      throw;
    }
    --if_depth_;
    return;
  }
}

void Interpreter::cmd_print(Command& c) {
  const script::Word& text_word = c.args.next("the text to print");
  const std::string text = substitute_word(text_word);
  bool screen = true;
  const script::Word* file_word = nullptr;
  bool append = false;
  bool newline = true;
  while (!c.args.done()) {
    const std::string key =
        c.args.choice("a print keyword", {"file", "append", "screen", "newline", "universe"});
    if (key == "file" || key == "append") {
      file_word = &c.args.next("a file name");
      append = key == "append";
    } else if (key == "screen") {
      screen = c.args.yes_no();
    } else if (key == "newline") {
      newline = c.args.yes_no();
    } else {
      c.args.yes_no();
    }
  }
  const std::string line = newline ? text + "\n" : text;
  if (screen) console_.to_screen(line);
  console_.to_log(line);
  if (file_word) {
    // Written, flushed and closed with checks: a full disk is an error at the file's word.
    at_location(file_word->span, [&] {
      OutputFile out(file_word->text, append, "print file");
      out.set_origin(file_word->span);
      out.write(newline ? text + "\n" : text);
      out.close();
    });
  }
}

void Interpreter::cmd_echo(Command& c) {
  const std::string mode = c.args.choice("an echo mode", {"none", "screen", "log", "both"});
  c.args.expect_end();
  set_echo(mode == "screen" || mode == "both", mode == "log" || mode == "both");
}

void Interpreter::cmd_log(Command& c) {
  const script::Word& file_word = c.args.next("a log file name");
  const bool append = c.args.accept("append");
  c.args.expect_end();
  at_location(file_word.span, [&] {
    console_.open_log(file_word.text, append, file_word.span);
    return 0;
  });
}

void Interpreter::cmd_quit(Command& c) {
  quit_status_ = c.args.done() ? 0 : static_cast<int>(c.args.integer("an exit status"));
  c.args.expect_end();
  quit_ = true;
}

void Interpreter::cmd_variable(Command& c) { variables_.define(c.args); }

void Interpreter::cmd_next(Command& c) {
  if (variables_.next(c.args)) skip_next_jump_ = true;
}

// `shell cd DIR` and `shell mkdir DIR...` are done here, without starting a program; every
// other use of `shell` would run one, which a script must not make servodem do. `cd` moves the
// process's working directory, so every later relative path (include, log, dumps, read_data,
// restart files) resolves from there, as in LIGGGHTS. LIGGGHTS 3.8 ignores a failed cd or
// mkdir; servodem stops at the word, since the script would go on writing elsewhere.
void Interpreter::cmd_shell(Command& c) {
  const script::Word& sub = c.args.next("'cd' or 'mkdir' after 'shell'");
  if (sub.text == "cd") {
    const script::Word& dir = c.args.next("a directory after 'shell cd'");
    c.args.expect_end();
    std::error_code ec;
    std::filesystem::current_path(dir.text, ec);
    if (ec)
      script_error(dir.span, fmt::format("shell cd: cannot change to directory '{}': {}", dir.text,
                                         ec.message()));
    return;
  }
  if (sub.text == "mkdir") {
    if (c.args.done()) c.args.fail_expected("a directory after 'shell mkdir'");
    while (!c.args.done()) {
      const script::Word& dir = c.args.next("a directory");
      // rwxr-x---, the mode LIGGGHTS creates directories with; an existing one is fine.
      if (::mkdir(dir.text.c_str(), S_IRWXU | S_IRGRP | S_IXGRP) == 0) continue;
      const int err = errno;
      std::error_code ec;
      if (err == EEXIST && std::filesystem::is_directory(dir.text, ec)) continue;
      script_error(dir.span,
                   fmt::format("shell mkdir: cannot create directory '{}': {}", dir.text,
                               err == EEXIST ? "a file of that name exists" : std::strerror(err)));
    }
    return;
  }
  script_error(sub.span,
               fmt::format("'shell {}' is not supported: servodem does not run programs named in "
                           "scripts; it does 'shell cd DIR' and 'shell mkdir DIR...' itself",
                           sub.text));
}

}  // namespace servodem::interp
