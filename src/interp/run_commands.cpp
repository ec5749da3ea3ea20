// The thermo and run commands: thermo, thermo_style, thermo_modify, run, reset_timestep.

#include <fmt/format.h>

#include "fix/check_timestep_gran.h"
#include "interp/sim_session.h"
#include "script/reference.h"
#include "util/error.h"
#include "util/stop_request.h"
#include "util/strings.h"

namespace servodem::interp {

void SimulationSession::cmd_thermo(Command& c) {
  const script::Word& w = c.args.next("a thermo interval");
  c.args.expect_end();
  if (w.text.rfind("v_", 0) == 0) {
    thermo_settings_.every_variable = w.text.substr(2);
    return;
  }
  auto n = parse_integer(w.text);
  if (!n || *n < 0)
    c.args.fail(w,
                fmt::format("expected a thermo interval (a whole number >= 0 or v_name), got '{}'",
                            w.text));
  thermo_settings_.every = *n;
  thermo_settings_.every_variable.clear();
}

void SimulationSession::cmd_thermo_style(Command& c) {
  const std::string style = c.args.choice("a thermo style", {"one", "custom", "multi"});
  std::vector<std::string> keywords;
  std::vector<SourceSpan> keyword_spans;
  if (style == "one" || style == "multi") {
    // LIGGGHTS 3.8's `one` and `multi` show the same keywords, in two layouts.
    keywords = {"step", "atoms", "ke", "cpu"};
    c.args.expect_end();
  } else {
    while (!c.args.done()) {
      const script::Word& w = c.args.next("a thermo keyword");
      // Check now, so the error points at the word; references to fixes, computes and
      // variables defined later are checked at the next run.
      const bool reference = w.text.size() > 2 && w.text[1] == '_' &&
                             (w.text[0] == 'c' || w.text[0] == 'f' || w.text[0] == 'v');
      if (!reference)
        io::make_thermo_column(sim_, w.text, [&](const std::string& msg) { c.args.fail(w, msg); });
      keywords.push_back(w.text);
      keyword_spans.push_back(w.span);
    }
    if (keywords.empty()) c.args.fail_expected("at least one thermo keyword");
  }
  // A new thermo style starts from LIGGGHTS' defaults: every thermo_modify setting (formats,
  // line, norm, flush, lost) goes, with LIGGGHTS' warning when there were any.
  if (thermo_settings_.modified)
    console_.warning_at(c.name.span,
                        "New thermo_style command, previous thermo_modify settings will be lost");
  io::ThermoSettings fresh;
  fresh.every = thermo_settings_.every;
  fresh.every_variable = thermo_settings_.every_variable;
  fresh.csv_path = thermo_settings_.csv_path;
  fresh.keywords = keywords;
  fresh.multi = style == "multi";
  thermo_settings_ = fresh;
  sim_.lost_policy = core::LostPolicy::ignore;
  thermo_keyword_spans_ = keyword_spans;
  thermo_style_at_ = c.name.span;
}

void SimulationSession::cmd_thermo_modify(Command& c) {
  if (c.args.done()) c.args.fail_expected("a thermo_modify keyword");
  thermo_settings_.modified = true;
  while (!c.args.done()) {
    const std::string kw = c.args.choice(
        "a thermo_modify keyword",
        {"lost", "norm", "flush", "format", "line", "every", "lost/bond", "temp", "press"});
    if (kw == "lost") {
      const std::string p = c.args.choice("a lost policy", {"ignore", "warn", "error"});
      sim_.lost_policy = p == "error"
                             ? core::LostPolicy::error
                             : (p == "warn" ? core::LostPolicy::warn : core::LostPolicy::ignore);
    } else if (kw == "norm") {
      thermo_settings_.norm = c.args.yes_no();
    } else if (kw == "flush") {
      thermo_settings_.flush = c.args.yes_no();
    } else if (kw == "line") {
      thermo_settings_.multi = c.args.choice("a line style", {"one", "multi"}) == "multi";
    } else if (kw == "format") {
      const script::Word& which = c.args.next("'int', 'float' or a column number");
      if (which.text == "line")
        c.args.fail(which,
                    "thermo_modify format line is not in LIGGGHTS 3.8; give 'int', "
                    "'float' or a column number N and one format each");
      const auto column = parse_integer(which.text);
      if (which.text != "int" && which.text != "float" && !column)
        c.args.fail(
            which, fmt::format("expected 'int', 'float' or a column number, got '{}'", which.text));
      const std::size_t columns = thermo_settings_.keywords.size();
      if (column && (*column < 1 || static_cast<std::size_t>(*column) > columns))
        c.args.fail(which, fmt::format("thermo_modify format {}: the thermo style has columns "
                                       "1..{}",
                                       which.text, columns));
      const script::Word& fmt_word = c.args.next("a printf format");
      const std::string problem = io::check_thermo_format(fmt_word.text, which.text == "int");
      if (!problem.empty()) c.args.fail(fmt_word, problem);
      if (which.text == "int")
        thermo_settings_.format_int = fmt_word.text;
      else if (which.text == "float")
        thermo_settings_.format_float = fmt_word.text;
      else
        thermo_settings_.format_column[static_cast<int>(*column)] = fmt_word.text;
    } else if (kw == "lost/bond") {
      c.args.next("a policy");
    } else {
      c.args.fail(c.args.previous(), fmt::format("thermo_modify {} is not supported: granular runs "
                                                 "have no temperature or pressure compute",
                                                 kw));
    }
  }
}

void SimulationSession::run_steps(const core::RunOptions& options, const SourceSpan& at) {
  const auto keyword_at = [&](std::size_t k) -> const SourceSpan& {
    if (k < thermo_keyword_spans_.size()) return thermo_keyword_spans_[k];
    return thermo_style_at_.valid() ? thermo_style_at_ : at;
  };
  thermo_.configure(
      sim_, [&](std::size_t k, const std::string& msg) { script_error(keyword_at(k), msg); });
  // servodem-only columns (f_servo[13..16]) say so once, at their word.
  for (std::size_t k = 0; k < thermo_settings_.keywords.size(); ++k) {
    const auto ref = script::parse_reference(thermo_settings_.keywords[k]);
    if (!ref || ref->prefix != 'f' || ref->index < 1) continue;
    if (const core::Fix* f = sim_.find_fix(ref->id); f && f->is_extension_column(ref->index - 1))
      sim_.console.extension_note(fmt::format("f_ID[13..16] of {}", f->style), keyword_at(k));
  }
  if (pending_restart_) finish_pending_restart();
  pending_restart_ = false;
  if (options.pre || !sim_.first_run_done) fix::report_timestep_at_run_start(sim_);
  sim_.run(options);
  if (stop_requested()) stop_run(at);
}

namespace {
/// The largest step a simulation may reach: 2^53, the last integer every double holds.
constexpr long long max_step_number = 9007199254740992LL;
}  // namespace

void SimulationSession::cmd_run(Command& c) {
  require_box(c);
  const long long n = c.args.integer("the number of steps");
  core::RunOptions o;
  bool upto = false;
  std::vector<const script::Word*> every_commands;
  long long every = 0;
  while (!c.args.done()) {
    const std::string kw =
        c.args.choice("a run keyword", {"upto", "start", "stop", "pre", "post", "every"});
    if (kw == "upto") {
      upto = true;
    } else if (kw == "start") {
      o.start_step = c.args.integer("a start step");
    } else if (kw == "stop") {
      o.stop_step = c.args.integer("a stop step");
    } else if (kw == "pre") {
      o.pre = c.args.yes_no();
    } else if (kw == "post") {
      o.post = c.args.yes_no();
    } else {
      every = c.args.integer("a chunk length in steps");
      if (every < 1) c.args.fail(c.args.previous(), "run every needs a chunk length >= 1");
      while (!c.args.done()) every_commands.push_back(&c.args.next("a command"));
      if (every_commands.size() == 1 && every_commands[0]->text == "NULL") every_commands.clear();
    }
  }
  long long steps = upto ? n - sim_.step : n;
  if (steps < 0)
    c.args.fail(c.args.words()[0],
                upto ? "run upto a step before the current one" : "invalid run command N value");
  if (steps > max_step_number - sim_.step)
    c.args.fail(c.args.words()[0],
                fmt::format("this run would end after step {} (2^53), the last step formulas and "
                            "output hold exactly; the current step is {}",
                            max_step_number, sim_.step));
  if (o.start_step >= 0 && o.start_step > sim_.step)
    c.args.fail(c.name, "run command start value is after start of run");
  if (o.stop_step >= 0 && o.stop_step < sim_.step + steps)
    c.args.fail(c.name, "run command stop value is before end of run");
  steps = std::min<long long>(steps, step_limit_);
  if (every == 0) {
    o.steps = steps;
    run_steps(o, c.name.span);
    return;
  }
  if (o.start_step < 0) o.start_step = sim_.step;
  if (o.stop_step < 0) o.stop_step = sim_.step + steps;
  // The chunks continue one run: forces stay current between them, so the steps are the
  // same as an uninterrupted run.
  long long remaining = steps;
  while (remaining > 0) {
    core::RunOptions chunk = o;
    chunk.steps = std::min(every, remaining);
    run_steps(chunk, c.name.span);
    remaining -= chunk.steps;
    if (remaining > 0)
      for (const script::Word* w : every_commands) interp_.execute_word(*w);
  }
}

void SimulationSession::cmd_reset_timestep(Command& c) {
  const long long n = c.args.integer("a step number");
  if (n < 0) c.args.fail(c.args.previous(), "the step number must be >= 0");
  if (n > max_step_number)
    c.args.fail(c.args.previous(),
                fmt::format("the step number must be at most {} (2^53): formulas (step, "
                            "elapsed) and output hold steps as doubles, exact only up to there",
                            max_step_number));
  c.args.expect_end();
  sim_.atime = sim_.time();
  sim_.atimestep = n;
  sim_.step = n;
}

}  // namespace servodem::interp
