#pragma once
// The interpreter shell: the input stack (files, includes, jumps), control flow, echo, and the
// table of commands. Commands are rows `name → handler`; unknown names are errors with a
// suggestion, never ignored.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interp/variables.h"
#include "script/args.h"
#include "script/expression.h"
#include "script/lexer.h"
#include "script/word.h"
#include "util/console.h"

namespace servodem::interp {

struct CommandFlags {
  bool keeps_forces = false;  ///< pure output/control commands: forces stay valid across it
};

class Interpreter;

/// One executed command.
struct Command {
  const script::Word& name;  ///< the command word
  script::ArgReader args;    ///< its arguments, positioned at the first
  Interpreter& interp;
  const std::vector<script::Word>& words;  ///< all words, including the name
};

using CommandHandler = std::function<void(Command&)>;

/// Where a script comes from: a file may be re-read by `jump SELF`, standard input not.
enum class SourceKind { file, standard_input };

class Interpreter {
 public:
  Interpreter(Console& console, std::unique_ptr<script::FileReader> reader);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  /// Adds (or replaces) a command.
  void add_command(std::string name, CommandHandler handler, CommandFlags flags = {});
  bool has_command(std::string_view name) const;
  std::vector<std::string> command_names() const;
  /// The note for a failed command whose next line starts with no command's name ("a missing
  /// '&'?"), or "".
  std::string missing_continuation_hint(const script::LogicalLine& line) const;
  /// Commands of LIGGGHTS 3.8 that servodem does not have yet: naming one says so.
  void set_liggghts_only_commands(std::vector<std::string> names) {
    liggghts_only_commands_ = std::move(names);
  }

  /// Runs a script file to its end (`-in FILE`, `servodem FILE`); io error if missing.
  void run_file(const std::string& path);
  /// Runs an already read script (standard input, tests).
  void run_source(std::shared_ptr<const SourceFile> file, SourceKind kind = SourceKind::file);
  /// Executes one line of text as a command (substituted like a script line); errors point at
  /// a synthetic file named "<command>".
  void execute_line(const std::string& text);
  /// Executes a quoted word as a command line (as `if` and `run every` do): substituted again,
  /// and errors point into the word.
  void execute_word(const script::Word& word);
  /// The text of a quoted word with `$` references substituted again (print, fix print).
  std::string substitute_word(const script::Word& word);

  Variables& variables() { return variables_; }
  Console& console() { return console_; }
  script::FileReader& file_reader() { return *reader_; }
  /// The simulation formulas see (not owned); nullptr: none yet.
  void set_expression_context(script::ExpressionContext* context);
  /// `-var NAME VALUE…`.
  void define_command_line_variable(const std::string& name,
                                    const std::vector<std::string>& values);
  /// `echo`: each logical line is written before it executes. Default: log only (LAMMPS).
  void set_echo(bool screen, bool log);
  bool quit_requested() const { return quit_; }
  int quit_status() const { return quit_status_; }

  /// Called before every command (after its words are known), with its flags.
  std::function<void(const Command&, const CommandFlags&)> before_command;

 private:
  struct Frame;
  struct Entry {
    CommandHandler handler;
    CommandFlags flags;
  };

  void run_frames(std::size_t depth);
  /// Pushes `frame`, runs it (and what it includes) to its end, pops it (also on an error).
  void run_frame(std::unique_ptr<Frame> frame);
  void process(script::LogicalLine line);
  void execute(std::vector<script::Word> words);
  void echo_line(const std::string& text);
  void register_builtins();

  void cmd_include(Command& c);
  void cmd_label(Command& c);
  void cmd_jump(Command& c);
  void cmd_if(Command& c);
  void cmd_print(Command& c);
  void cmd_echo(Command& c);
  void cmd_log(Command& c);
  void cmd_quit(Command& c);
  void cmd_variable(Command& c);
  void cmd_next(Command& c);
  void cmd_shell(Command& c);

  Console& console_;
  std::unique_ptr<script::FileReader> reader_;
  Variables variables_;
  std::map<std::string, Entry, std::less<>> commands_;  // the command table
  std::vector<std::string> liggghts_only_commands_;
  std::vector<std::unique_ptr<Frame>> frames_;
  bool echo_screen_ = false;
  bool echo_log_ = true;
  bool quit_ = false;
  int quit_status_ = 0;
  bool skip_next_jump_ = false;
  int if_depth_ = 0;
};

}  // namespace servodem::interp
