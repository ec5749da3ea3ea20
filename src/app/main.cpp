// servodem: runs a LIGGGHTS-style DEM input script from the shell.
//
//   servodem -in in.servo -var kp 0.3 -log log.run -echo screen
//   servodem in.servo
//   servodem < in.servo
//
// Exit codes (man/servodem.1): 0 success, 1 bad command line, 2 script error, 3 setup error,
// 4 runtime error, 5 I/O error, 6 interrupted, 70 internal error.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "interp/interpreter.h"
#include "interp/sim_session.h"
#include "io/data_file.h"
#include "io/liggghts_restart.h"
#include "io/restart.h"
#include "script/lexer.h"
#include "util/console.h"
#include "util/error.h"
#include "util/pipe_reader.h"
#include "util/status_line.h"
#include "util/stop_request.h"
#include "util/strings.h"

namespace {

using namespace servodem;

struct CommandLine {
  std::string input;
  std::vector<std::pair<std::string, std::vector<std::string>>> variables;
  std::string log = "log.servodem";
  std::string echo;
  std::string screen;
  std::string thermo;  ///< -thermo FILE: the thermo table alone
  double timeout = 0;  ///< -timeout SECONDS: wall-clock limit [s] (0: none)
};

// LIGGGHTS users type single-dash long options (-in, -var, -log, -echo, -screen) and LAMMPS'
// abbreviations (-i, -v, -l, -e, -sc); CLI11 wants double dashes. `-var` values are taken
// here because they may be negative numbers.
std::vector<std::string> normalise_arguments(int argc, char** argv, CommandLine& cl) {
  static const std::map<std::string, std::string> aliases{
      {"-in", "--in"},          {"-i", "--in"},      {"-log", "--log"},
      {"-l", "--log"},          {"-echo", "--echo"}, {"-e", "--echo"},
      {"-screen", "--screen"},  {"-sc", "--screen"}, {"-thermo", "--thermo"},
      {"-help", "--help"},      {"-h", "--help"},    {"-version", "--version"},
      {"-timeout", "--timeout"}};
  std::vector<std::string> out;
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "-var" || a == "-v" || a == "--var") {
      if (k + 1 >= argc)
        throw CLI::ValidationError("-var", "needs a variable name and at least one value");
      std::string name = argv[++k];
      std::vector<std::string> values;
      while (k + 1 < argc) {
        const std::string next = argv[k + 1];
        if (!next.empty() && next[0] == '-' && !parse_double(next)) break;
        values.push_back(next);
        ++k;
      }
      if (values.empty()) throw CLI::ValidationError("-var " + name, "needs at least one value");
      cl.variables.emplace_back(name, values);
      continue;
    }
    auto it = aliases.find(a);
    out.push_back(it == aliases.end() ? a : it->second);
  }
  return out;
}

// The whole text, embedded NUL bytes included.
void put_stderr(const std::string& text) {
  std::fflush(stdout);
  clear_status_line();  // never on the progress line
  std::fwrite(text.data(), 1, text.size(), stderr);
}

// An error to stderr and the log; a log that fails now is only mentioned.
void report(Console& console, const std::string& text) {
  try {
    console.flush();
  } catch (const Error& e) {
    put_stderr(e.format());
  }
  put_stderr(text);
  try {
    console.to_log(text);
  } catch (const Error& e) {
    put_stderr(e.format());
  }
}

// `servodem restart-info FILE` and `servodem restart2data FILE OUT`: inspection and export
// of restart files without a script. Returns -1 if argv is not one of these.
int restart_tool(int argc, char** argv) {
  if (argc < 2) return -1;
  const std::string tool = argv[1];
  if (tool != "restart-info" && tool != "restart2data") return -1;
  const bool info = tool == "restart-info";
  if (argc != (info ? 3 : 4)) {
    std::fprintf(stderr,
                 "usage: servodem restart-info FILE\n       servodem restart2data FILE OUT\n");
    return exit_code::usage;
  }
  try {
    Console console;
    console.set_screen(nullptr);
    core::Simulation sim(console);
    if (io::is_liggghts_restart_path(argv[2])) {
      const io::LiggghtsRestart file = io::read_liggghts_restart(argv[2]);
      if (info) {
        std::fputs(io::describe_liggghts_restart(file).c_str(), stdout);
        return exit_code::success;
      }
      io::restore_liggghts_restart(sim, file);
    } else {
      const io::RestartFile file = io::read_restart_file(argv[2]);
      if (info) {
        std::fputs(io::describe_restart(file).c_str(), stdout);
        return exit_code::success;
      }
      const io::RestartMeta meta = io::restore_meta(sim, file);
      io::restore_particles(sim, file, meta);
    }
    io::write_data(sim, argv[3], std::string(interp::program_version));
    std::printf("wrote %s: %zu atoms, %d atom type(s), step %lld, box (%s) from %s\n", argv[3],
                sim.particles.size(), sim.ntypes, static_cast<long long>(sim.step),
                sim.box.boundary_text().c_str(), argv[2]);
    std::printf(
        "not in a data file: the boundary styles (give them with 'boundary' before read_data), "
        "groups, the "
        "contact history and fix state such as the servo controller\n");
    return exit_code::success;
  } catch (const Error& e) {
    put_stderr(e.format());
    return exit_code_for(e.kind());
  } catch (const std::bad_alloc&) {
    put_stderr(fmt::format("error: out of memory while reading restart file '{}'\n", argv[2]));
    return exit_code::io;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = restart_tool(argc, argv); code >= 0) return code;
  CommandLine cl;
  CLI::App app{"servodem: a fast, exact serial DEM program that runs LIGGGHTS-style input scripts",
               "servodem"};
  app.set_version_flag("--version", std::string(interp::program_version));
  std::string positional;
  app.add_option("--in", cl.input, "input script (default: standard input)");
  app.add_option("script", positional, "input script, as an alternative to -in");
  app.add_option("--log", cl.log, "log file, or 'none' (default log.servodem)");
  app.add_option("--echo", cl.echo, "echo input lines: none, screen, log or both")
      ->check(CLI::IsMember({"none", "screen", "log", "both"}));
  app.add_option("--thermo", cl.thermo,
                 "also write the thermo table alone to FILE (CSV if it ends in .csv)");
  app.add_option("--screen", cl.screen, "'none' to silence the screen output")
      ->check(CLI::IsMember({"none"}));
  app.add_option("--timeout", cl.timeout,
                 "stop after SECONDS of wall-clock time as SIGTERM would (exit code 6)")
      ->check(CLI::PositiveNumber);
  app.footer(
      "Also: -var NAME VALUE... (repeatable) defines an index variable. LIGGGHTS' single-dash "
      "spellings (-in, -var, -log, -echo, -screen) work as well.\n\n"
      "Restart files:\n"
      "  servodem restart-info FILE        what a restart file holds (step, box, sections)\n"
      "  servodem restart2data FILE OUT    its state as a LAMMPS data file, for LIGGGHTS\n\n"
      "See man servodem (options, exit codes, the progress line) and man servodem-script.");
  try {
    std::vector<std::string> args = normalise_arguments(argc, argv, cl);
    std::reverse(args.begin(), args.end());
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_code::success : exit_code::usage;
  }
  if (!positional.empty()) {
    if (!cl.input.empty()) {
      std::fprintf(stderr,
                   "servodem: give the script either with -in or as an argument, not both\n");
      return exit_code::usage;
    }
    cl.input = positional;
  }
  // CLI11's PositiveNumber lets NaN through (every comparison with it is false), and an
  // infinite limit never fires: both are mistakes, not "no limit".
  if (!std::isfinite(cl.timeout) || cl.timeout < 0) {
    std::fprintf(stderr, "servodem: -timeout needs a finite number of seconds > 0, not '%g'\n",
                 cl.timeout);
    return exit_code::usage;
  }
  // A folder reads as an empty script (exit 0, nothing run): say what it is instead.
  if (struct stat st{};
      !cl.input.empty() && ::stat(cl.input.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    std::fprintf(stderr, "error: cannot read input script '%s': it is a directory, not a file\n",
                 cl.input.c_str());
    return exit_code::io;
  }
  spdlog::set_pattern("%v");
  install_stop_handlers();
  if (cl.timeout > 0) arm_stop_timeout(cl.timeout);

  Console console;
  if (cl.screen == "none") console.set_screen(nullptr);
  const auto started = std::chrono::steady_clock::now();
  int status = exit_code::success;
  try {
    console.open_log(cl.log, false);
    console.to_both(fmt::format("{} (LIGGGHTS 3.8 input language)\n", interp::program_version));
    interp::Interpreter interpreter(console, std::make_unique<script::DiskFileReader>());
    interp::SimulationSession session(interpreter, console);
    for (const auto& [name, values] : cl.variables)
      interpreter.define_command_line_variable(name, values);
    if (!cl.thermo.empty()) session.set_thermo_log(cl.thermo);
    if (cl.echo == "none")
      interpreter.set_echo(false, false);
    else if (cl.echo == "screen")
      interpreter.set_echo(true, false);
    else if (cl.echo == "both")
      interpreter.set_echo(true, true);
    else if (cl.echo == "log")
      interpreter.set_echo(false, true);
    if (cl.input.empty()) {
      const std::string text = util::read_all_interruptibly(STDIN_FILENO, "<stdin>");
      interpreter.run_source(SourceFile::from_text("<stdin>", text),
                             interp::SourceKind::standard_input);
    } else if (struct stat st{}; ::stat(cl.input.c_str(), &st) == 0 &&
                                 (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))) {
      // A pipe given by name (`servodem <(sed … in.x)`, /dev/stdin) is read once, as standard
      // input is, waiting for its writer interruptibly; include and jump still refuse
      // non-regular files.
      const std::string text = util::read_pipe_interruptibly(cl.input);
      interpreter.run_source(SourceFile::from_text(cl.input, text));
    } else {
      interpreter.run_file(cl.input);
    }
    if (interpreter.quit_requested()) status = interpreter.quit_status();
  } catch (const Error& e) {
    status = exit_code_for(e.kind());
    report(console, e.format());
  } catch (const Interrupted& e) {
    status = exit_code::interrupted;
    report(console, fmt::format("servodem: {}\n", e.what()));
  } catch (const std::bad_alloc&) {
    status = exit_code::runtime;
    report(console,
           "error: out of memory (the state or an input needs more memory than the "
           "process may use)\n");
  } catch (const std::exception& e) {
    status = exit_code::internal;
    report(console, fmt::format("internal error: {}\n", e.what()));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const int total = static_cast<int>(seconds);
  try {
    console.to_both(fmt::format("Total wall time: {}:{:02}:{:02}\n", total / 3600,
                                (total / 60) % 60, total % 60));
    // The log's last bytes reach the disk here: a failure is still a failed run.
    console.close_log();
  } catch (const Error& e) {
    put_stderr(e.format());
    if (status == exit_code::success) status = exit_code_for(e.kind());
  }
  console.flush();
  return status;
}
