#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "interp/interpreter.h"
#include "util/error.h"

using namespace servodem;
using namespace servodem::interp;

namespace {

// An interpreter over in-memory files whose screen output is captured.
struct Harness {
  Console console;
  std::FILE* screen = std::tmpfile();
  script::MemoryFileReader* files = nullptr;
  std::unique_ptr<Interpreter> interp;
  std::vector<std::string> executed;

  Harness() {
    console.set_screen(screen);
    auto reader = std::make_unique<script::MemoryFileReader>();
    files = reader.get();
    interp = std::make_unique<Interpreter>(console, std::move(reader));
    interp->set_echo(false, false);
    // Stand-ins for the simulation's commands.
    for (const char* name : {"fix", "run", "units", "thermo"})
      interp->add_command(name, [](Command& c) {
        while (!c.args.done()) c.args.next("x");
      });
  }
  ~Harness() { std::fclose(screen); }

  std::string output() {
    std::fflush(screen);
    std::rewind(screen);
    std::string out;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, screen)) > 0) out.append(buffer, n);
    return out;
  }
  std::string run(const std::string& text) {
    files->add("in.main", text);
    interp->run_file("in.main");
    return output();
  }
  std::string error(const std::string& text) {
    try {
      run(text);
    } catch (const Error& e) {
      return e.format();
    }
    return "no error";
  }
};

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a loop with label, next and jump; a padded loop variable") {
  Harness h;
  CHECK(h.run("variable i loop 8 12 pad\n"
              "label loop\n"
              "print \"i=$i\"\n"
              "next i\n"
              "jump SELF loop\n"
              "print done\n") == "i=08\ni=09\ni=10\ni=11\ni=12\ndone\n");
  // Exhausting the loop deleted the variable.
  CHECK_FALSE(h.interp->variables().exists("i"));
}

TEST_CASE("next advances several index variables together") {
  Harness h;
  CHECK(h.run("variable a index x y z\n"
              "variable b index 1 2 3\n"
              "label l\n"
              "print \"$a$b\"\n"
              "next a b\n"
              "jump SELF l\n") == "x1\ny2\nz3\n");
}

TEST_CASE("if/elif/else with conditions substituted at execution, and jump out of a loop") {
  Harness h;
  CHECK(
      h.run(
          "variable n loop 5\n"
          "label top\n"
          "if \"$n == 1\" then \"print one\" elif \"$n < 3\" \"print small\" \"print (two)\" else "
          "\"print big\"\n"
          "if \"$n >= 4\" then \"jump SELF end\"\n"
          "next n\n"
          "jump SELF top\n"
          "label end\n"
          "print \"end at $n\"\n") == "one\nsmall\n(two)\nbig\nbig\nend at 4\n");
}

TEST_CASE("print: second substitution, file, append, screen no; the log gets everything") {
  Harness h;
  const auto dir = std::filesystem::temp_directory_path() / "servodem_print_test";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "out.txt").string();
  const auto log = (dir / "log.txt").string();
  h.console.open_log(log, false);
  CHECK(h.run("variable x equal 2*3\n"
              "print \"x is $x\" file " +
              file +
              "\n"
              "print 'second ${x}' append " +
              file +
              " screen no\n"
              "print \"pi $(PI:%.4f)\"\n"
              "print \"no \" newline no\nprint end\n") == "x is 6\npi 3.1416\nno end\n");
  CHECK(read_file(file) == "x is 6\nsecond 6\n");
  h.console.close_log();
  CHECK(read_file(log) == "x is 6\nsecond 6\npi 3.1416\nno end\n");
}

TEST_CASE("echo writes each line before it runs, and its substituted form") {
  Harness h;
  CHECK(h.run("variable v string abc\necho screen\nprint $v # note\necho none\nprint quiet\n") ==
        "print $v # note\nprint abc \nabc\necho none\nquiet\n");
}

TEST_CASE("include shares variables; -var wins over the script's index definition") {
  Harness h;
  h.interp->define_command_line_variable("n", {"7"});
  h.files->add("in.sub", "variable m equal v_n*2\nprint \"sub n=$n\"\n");
  CHECK(h.run("variable n index 3\ninclude in.sub\nprint \"m=$m\"\n") == "sub n=7\nm=14\n");
}

TEST_CASE("equal variables are evaluated when used; string values are not rescanned") {
  Harness h;
  CHECK(h.run("variable a equal 2*v_b\n"
              "variable b equal 3\n"
              "print $a\n"
              "variable b equal 10\n"
              "print $a\n"
              "variable s string \"$y\"\n"
              "print \"${s}\"\n"
              "variable s string other\n"
              "print ${s}\n") == "6\n20\n$y\nother\n");
  auto f = h.interp->variables().equal_evaluator("a", {});
  CHECK(f() == 20.0);
  h.interp->execute_line("variable b equal 0.5");
  CHECK(f() == 1.0);
}

TEST_CASE("jump to another file and a label in it; quit stops everything") {
  Harness h;
  h.files->add("in.other", "print skipped\nlabel here\nprint there\nquit 3\nprint never\n");
  CHECK(h.run("print first\njump in.other here\nprint never\n") == "first\nthere\n");
  CHECK(h.interp->quit_requested());
  CHECK(h.interp->quit_status() == 3);
}

TEST_CASE("the before_command hook sees every command with its flags") {
  Harness h;
  std::vector<std::string> seen;
  h.interp->before_command = [&](const Command& c, const CommandFlags& f) {
    seen.push_back(c.name.text + (f.keeps_forces ? "+" : ""));
  };
  h.run("units si\nprint hi\nprocessors * * *\nrun 10\n");
  CHECK(seen == std::vector<std::string>{"units", "print+", "processors+", "run"});
}

TEST_CASE("script errors with their full messages") {
  Harness h;
  CHECK(h.error("units si\nfixx 1 all gravity\n") ==
        "in.main:2:1: error: unknown command 'fixx', did you mean 'fix'?\n"
        "fixx 1 all gravity\n"
        "^~~~\n"
        "note: allowed: comm_modify, communicate, echo, fix, if, include, jump, label, log, next, "
        "print, processors, quit, run, shell, thermo, units, variable\n");
  CHECK(h.error("label a\njump SELF nowhere\n") ==
        "in.main:2:11: error: label 'nowhere' not found in 'in.main'\n"
        "jump SELF nowhere\n"
        "          ^~~~~~~\n");
  h.files->add("in.sub", "print in-sub\njump SELF missing\n");
  CHECK(h.error("include in.sub\n") ==
        "in.sub:2:11: error: label 'missing' not found in 'in.sub'\n"
        "jump SELF missing\n"
        "          ^~~~~~~\n");
  CHECK(h.error("include in.nope\n") ==
        "in.main:1:9: error: cannot open input script 'in.nope': No such file or directory\n"
        "include in.nope\n"
        "        ^~~~~~~\n");
  CHECK(h.error("jump in.gone\n") ==
        "in.main:1:6: error: cannot open input script 'in.gone': No such file or directory\n"
        "jump in.gone\n"
        "     ^~~~~~~\n");
  h.files->add("in.a", "include in.b\n");
  h.files->add("in.b", "print b\ninclude in.a\n");
  CHECK(h.error("include in.a\n") ==
        "in.b:2:9: error: recursive include of 'in.a'\n"
        "include in.a\n"
        "        ^~~~\n"
        "note: 'in.b' is included at in.a:1:9\n"
        "note: 'in.a' is included at in.main:1:9\n");
  CHECK(h.error("next j\n") ==
        "in.main:1:6: error: unknown variable 'j'\n"
        "next j\n"
        "     ^\n");
  CHECK(h.error("variable e equal 1\nnext e\n") ==
        "in.main:2:6: error: next works on index and loop variables; 'e' is equal-style\n"
        "next e\n"
        "     ^\n");
  CHECK(h.error("variable p index 1\nvariable q loop 2\nnext p q\n") ==
        "in.main:3:8: error: all variables of one next command must have the same style: 'p' "
        "is index-style, 'q' is loop-style\n"
        "next p q\n"
        "       ^\n");
  CHECK(h.error("variable k index 1\nvariable k equal 2\n") ==
        "in.main:2:12: error: variable 'k' is already index-style (defined at in.main:1:10); it "
        "cannot be redefined as equal-style\n"
        "variable k equal 2\n"
        "           ^~~~~\n");
  CHECK(h.error("if \"1 > 0\" \"print x\"\n") ==
        "in.main:1:12: error: expected 'then' after '1 > 0', got 'print x'\n"
        "if \"1 > 0\" \"print x\"\n"
        "           ^~~~~~~~~\n");
  CHECK(h.error("if \"1 > 0\" then\n") ==
        "in.main:1:16: error: expected a command after 'then', got end of line\n"
        "if \"1 > 0\" then\n"
        "               ^\n");
  CHECK(h.error("if \"1 >\" then \"print x\"\n") ==
        "in.main:1:8: error: unexpected end of formula: expected a number, a name or '('\n"
        "if \"1 >\" then \"print x\"\n"
        "       ^\n");
  CHECK(h.error("if \"1\" then \"prin x\"\n") ==
        "in.main:1:14: error: unknown command 'prin', did you mean 'print'?\n"
        "if \"1\" then \"prin x\"\n"
        "             ^~~~\n"
        "note: allowed: comm_modify, communicate, echo, fix, if, include, jump, label, log, next, "
        "print, processors, quit, run, shell, thermo, units, variable\n");
  // A command LIGGGHTS 3.8 has says so (the harness registers a few simulation commands).
  h.interp->set_liggghts_only_commands({"delete_atoms"});
  CHECK(h.error("delete_atoms group all\n") ==
        "in.main:1:1: error: LIGGGHTS 3.8 has 'delete_atoms'; servodem does not yet\n"
        "delete_atoms group all\n"
        "^~~~~~~~~~~~\n"
        "note: allowed: comm_modify, communicate, echo, fix, if, include, jump, label, log, next, "
        "print, processors, quit, run, shell, thermo, units, variable\n");
  CHECK(h.error("shell rm -rf x\n") ==
        "in.main:1:7: error: 'shell rm' is not supported: servodem does not run programs named "
        "in scripts; it does 'shell cd DIR' and 'shell mkdir DIR...' itself\n"
        "shell rm -rf x\n"
        "      ^~\n");
  CHECK(h.error("variable i loop 0\n") ==
        "in.main:1:17: error: loop count must be at least 1, got 0\n"
        "variable i loop 0\n"
        "                ^\n");
  CHECK(h.error("variable i loop 5 2\n") ==
        "in.main:1:19: error: loop end 2 is less than its start 5\n"
        "variable i loop 5 2\n"
        "                  ^\n");
  CHECK(h.error("variable i indx 1\n") ==
        "in.main:1:12: error: expected a variable style after 'i', got 'indx', did you mean "
        "'index'?\n"
        "variable i indx 1\n"
        "           ^~~~\n"
        "note: allowed: index, loop, equal, string, atom, delete\n");
  CHECK(h.error("variable i world a b\n") ==
        "in.main:1:12: error: variable style 'world' is not supported\n"
        "variable i world a b\n"
        "           ^~~~~\n");
  CHECK(h.error("variable a equal 1 + 2\n") ==
        "in.main:1:20: error: unexpected '+' after '1': quote a formula that has spaces\n"
        "variable a equal 1 + 2\n"
        "                   ^\n");
  CHECK(h.error("variable my-var equal 1\n") ==
        "in.main:1:10: error: variable name 'my-var' may contain only letters, digits and '_'\n"
        "variable my-var equal 1\n"
        "         ^~~~~~\n");
  CHECK(h.error("variable a equal v_b\nvariable b equal v_a+1\nprint $a\n") ==
        "in.main:2:18: error: circular reference: variable 'a' depends on itself\n"
        "variable b equal v_a+1\n"
        "                 ^~~\n");
  CHECK(h.error("variable r atom radius*2\nprint $r\n") ==
        "in.main:2:7: error: atom-style variable 'r' has one value per particle and cannot be "
        "substituted; use v_r in a formula\n"
        "print $r\n"
        "      ^~\n");
  CHECK(h.error("print hi scren no\n") ==
        "in.main:1:10: error: expected a print keyword after 'hi', got 'scren', did you mean "
        "'screen'?\n"
        "print hi scren no\n"
        "         ^~~~~\n"
        "note: allowed: file, append, screen, newline, universe\n");
  CHECK(h.error("echo loud\n") ==
        "in.main:1:6: error: expected an echo mode after 'echo', got 'loud'\n"
        "echo loud\n"
        "     ^~~~\n"
        "note: allowed: none, screen, log, both\n");
  CHECK(h.error("quit 1.5\n") ==
        "in.main:1:6: error: expected an exit status after 'quit', got '1.5'\n"
        "quit 1.5\n"
        "     ^~~\n");
  CHECK(h.error("variable s string hello\nvariable x equal v_s*2\nprint $x\n") ==
        "in.main:2:18: error: string-style variable 's' is 'hello', which is not a number\n"
        "variable x equal v_s*2\n"
        "                 ^~~\n");
  CHECK(Harness().error("variable x equal 1\nprint $x $y\n") ==
        "in.main:2:10: error: unknown variable 'y' in '$y', did you mean 'x'?\n"
        "print $x $y\n"
        "         ^~\n");
  CHECK(h.error("variable d equal \"1/(v_z-v_z)\"\nvariable z equal 2\nfix $d\n") ==
        "in.main:1:20: error: division by zero\n"
        "variable d equal \"1/(v_z-v_z)\"\n"
        "                   ^\n");
}

TEST_CASE("an error in a word that came from a substitution names the variable's definition") {
  Harness h;
  h.interp->add_command("timestep", [](Command& c) {
    c.args.number("a time step");
    c.args.expect_end();
  });
  CHECK(h.error("variable dt string fast\ntimestep ${dt}\n") ==
        "in.main:2:10: error: expected a time step after 'timestep', got 'fast'\n"
        "timestep ${dt}\n"
        "         ^~~~~\n"
        "note: expanded from '${dt}'; variable 'dt' defined at in.main:1:10\n");
  Harness c;
  c.interp->add_command("timestep", [](Command& cmd) { cmd.args.number("a time step"); });
  c.interp->define_command_line_variable("dt", {"slow"});
  CHECK(c.error("timestep $(1e-5) ${dt}\ntimestep ${dt}\n") ==
        "in.main:2:10: error: expected a time step after 'timestep', got 'slow'\n"
        "timestep ${dt}\n"
        "         ^~~~~\n"
        "note: expanded from '${dt}'; variable 'dt' set on the command line\n");
}

TEST_CASE("jump SELF from standard input is an error") {
  Harness h;
  auto file = SourceFile::from_text("<stdin>", "label a\njump SELF a\n");
  CHECK_THROWS_WITH(h.interp->run_source(file, SourceKind::standard_input),
                    "jump SELF cannot be used when the script is read from standard input");
}

TEST_CASE("variable delete, and index/loop redefinitions are ignored") {
  Harness h;
  CHECK(h.run("variable a index first second\nvariable a index other\nprint $a\n"
              "variable a delete\nvariable a string new\nprint $a\n") == "first\nnew\n");
  CHECK(h.interp->variables().style_text("a") == "string");
}

namespace {
// Two particles with radius 0.1 and 0.2; thermo keyword step = 5.
struct TwoParticles : script::NoSimulationContext {
  std::optional<double> thermo_keyword(std::string_view name, const SourceSpan&) override {
    return name == "step" ? std::optional<double>(5.0) : std::nullopt;
  }
  int resolve_atom_field(std::string_view field, const SourceSpan&) override {
    return field == "radius" ? 0 : -1;
  }
  double atom_value(int, std::size_t index) override {
    return 0.1 * static_cast<double>(index + 1);
  }
  std::size_t atom_count() override { return 2; }
};
}  // namespace

TEST_CASE("atom-style variables use per-particle fields and other atom variables") {
  Harness h;
  TwoParticles sim;
  h.interp->set_expression_context(&sim);
  h.run("variable r atom radius*2\nvariable s atom \"v_r + step + v_k\"\nvariable k equal 1\n");
  std::vector<double> out;
  h.interp->variables().evaluate_atoms("s", {}, out);
  REQUIRE(out.size() == 2);
  CHECK(out[0] == doctest::Approx(6.2));
  CHECK(out[1] == doctest::Approx(6.4));
  CHECK(h.run("print $(step*2)\n").find("10\n") != std::string::npos);
  CHECK_THROWS_WITH(h.interp->variables().equal_evaluator("r", {}),
                    "atom-style variable 'r' has one value per particle; an equal-style variable "
                    "is needed here");
}
