// The output commands: dump, dump_modify, undump, thermo_log (and `-thermo FILE`), and the
// progress line. Dumps are StepObservers; each is checked (fields, meshes, writable path) at its
// command so a mistake points at the script word, never mid-run.

#include <fmt/format.h>
#include <algorithm>
#include <sstream>

#include "core/lookup.h"
#include "fix/mesh_surface.h"
#include "fix/print.h"
#include "interp/sim_session.h"
#include "io/dump_custom.h"
#include "io/printf_number.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

namespace {

void remove_observer(core::Simulation& sim, core::StepObserver* o) {
  sim.observers.erase(std::remove(sim.observers.begin(), sim.observers.end(), o),
                      sim.observers.end());
}

// `dump_modify ID format "…"` as LIGGGHTS 3.8 has it for dump custom: one printf format per
// column, split at blanks (words past the last column are ignored, as there); each checked
// against its column's kind here, so a row can never print garbage.
std::vector<std::string> dump_column_formats(io::Dump& dump, script::ArgReader& args) {
  const script::Word& w = args.next("a quoted line of printf formats, one per column");
  auto* particles = dynamic_cast<io::ParticleDump*>(&dump);
  if (!particles || dump.settings().style != "custom")
    args.fail(w, fmt::format("dump_modify format applies to dump custom, not to dump {}",
                             dump.settings().style));
  const std::vector<io::DumpColumn>& columns = particles->columns();
  std::vector<std::string> words;
  std::istringstream in(w.text);
  for (std::string f; in >> f;) words.push_back(f);
  if (words.size() < columns.size())
    args.fail(w, fmt::format("dump_modify format string is too short: {} format(s) for {} "
                             "columns",
                             words.size(), columns.size()));
  words.resize(columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::string problem = io::check_printf_number(
        words[k], columns[k].integer ? io::NumberKind::integer : io::NumberKind::floating, "dump");
    if (!problem.empty())
      args.fail(w, fmt::format("column {} ({}): {}", k + 1, columns[k].name, problem));
  }
  return words;
}

}  // namespace

void SimulationSession::register_output() {
  // Built at each run start: the fixes (and so the fix prints) do not change during a run.
  auto make_screen_due = [this](core::Simulation& sim) -> io::ProgressLine::ScreenDue {
    std::vector<const fix::FixPrint*> prints;
    for (const auto& f : sim.fixes)
      if (auto* p = dynamic_cast<const fix::FixPrint*>(f.get())) prints.push_back(p);
    return [this, prints = std::move(prints)](std::int64_t step) -> std::optional<bool> {
      if (!console_.screen()) return false;
      if (!thermo_settings_.every_variable.empty()) return std::nullopt;
      if (step >= sim_.run_last_step) return true;
      const std::int64_t every = thermo_settings_.every;
      if (every > 0 && step % every == 0) return true;
      for (const fix::FixPrint* p : prints)
        if (p->prints_to_screen_at(step)) return true;
      return false;
    };
  };
  // The mesh dumps see the mesh fixes through these (io does not know the fixes).
  mesh_fixes_.ids = [](core::Simulation& sim) { return core::fix_ids<fix::MeshSurface>(sim); };
  mesh_fixes_.find = [](core::Simulation& sim,
                        const std::string& id) -> std::optional<io::MeshSource> {
    auto* m = dynamic_cast<fix::MeshSurface*>(sim.find_fix(id));
    if (!m) return std::nullopt;
    return io::MeshSource{m->id, &m->mesh(), &m->triangle_forces()};
  };
  progress_ = std::make_unique<io::ProgressLine>(stderr, io::ProgressLine::stderr_is_terminal(),
                                                 make_screen_due);
  sim_.observers.push_back(progress_.get());
}

void SimulationSession::cmd_dump(Command& c) {
  require_box(c);
  const script::Word& id = c.args.next("a dump ID");
  for (const auto& d : dumps_)
    if (d->settings().id == id.text) c.args.fail(id, fmt::format("reuse of dump ID '{}'", id.text));
  const script::Word& group = c.args.next("a group ID");
  io::DumpSettings s;
  s.id = id.text;
  s.groupbit = fix::group_bit_or_error(sim_, group, c.args);
  const io::DumpFactory& make = script::read_style(c.args, "a dump style", "dump", dump_styles_,
                                                   io::liggghts_only_dump_styles());
  s.style = c.args.previous().text;
  const long long every = c.args.integer("a dump interval N");
  if (every < 1) c.args.fail(c.args.previous(), "the dump interval N must be >= 1");
  s.every = every;
  const script::Word& file = c.args.next("a dump file name");
  s.pattern = file.text;
  io::DumpArgs args{sim_, s, file, c.args, *bridge_, mesh_fixes_};
  std::unique_ptr<io::Dump> dump = make(args);

  at_location(file.span, [&] { dump->open(sim_, file.span); });
  sim_.observers.push_back(dump.get());
  dumps_.push_back(std::move(dump));
}

void SimulationSession::cmd_dump_modify(Command& c) {
  const script::Word& id = c.args.next("a dump ID");
  io::Dump* dump = nullptr;
  std::vector<std::string> names;
  for (const auto& d : dumps_) {
    names.push_back(d->settings().id);
    if (d->settings().id == id.text) dump = d.get();
  }
  if (!dump)
    c.args.fail(id, fmt::format("could not find dump_modify ID '{}'{}", id.text,
                                did_you_mean(id.text, names)));
  if (c.args.done()) c.args.fail_expected("a dump_modify keyword");
  io::DumpSettings& s = dump->settings();
  while (!c.args.done()) {
    const std::string kw = c.args.choice(
        "a dump_modify keyword",
        {"sort", "first", "pad", "every", "flush", "append", "label", "element", "format"});
    if (kw == "sort") {
      const script::Word& w = c.args.next("'id' or 'off'");
      if (w.text == "id")
        s.sort_by_id = true;
      else if (w.text == "off")
        s.sort_by_id = false;
      else
        c.args.fail(
            w, fmt::format("dump_modify sort takes 'id' or 'off' in servodem, got '{}'", w.text));
    } else if (kw == "first") {
      s.first = c.args.yes_no();
    } else if (kw == "pad") {
      const long long n = c.args.integer("a number of digits");
      if (n < 0 || n > 20) c.args.fail(c.args.previous(), "dump_modify pad takes 0..20 digits");
      s.pad = static_cast<int>(n);
    } else if (kw == "every") {
      const long long n = c.args.integer("a dump interval N");
      if (n < 1) c.args.fail(c.args.previous(), "the dump interval N must be >= 1");
      s.every = n;
    } else if (kw == "flush") {
      s.flush = c.args.yes_no();
    } else if (kw == "append") {
      s.append = c.args.yes_no();
    } else if (kw == "element") {
      // One name per atom type, written in place of the type number (xyz).
      if (s.style != "xyz")
        c.args.fail(c.args.previous(),
                    fmt::format("dump_modify element applies to dump xyz, not {}", s.style));
      std::vector<std::string> names;
      for (int t = 1; t <= sim_.ntypes; ++t)
        names.push_back(
            c.args.next(fmt::format("an element name for atom type {} of {}", t, sim_.ntypes))
                .text);
      s.elements = std::move(names);
    } else if (kw == "format") {
      s.column_formats = dump_column_formats(*dump, c.args);
    } else {
      s.label = c.args.next("a label").text;
    }
  }
}

void SimulationSession::cmd_undump(Command& c) {
  const script::Word& id = c.args.next("a dump ID");
  c.args.expect_end();
  std::vector<std::string> names;
  for (std::size_t k = 0; k < dumps_.size(); ++k) {
    names.push_back(dumps_[k]->settings().id);
    if (dumps_[k]->settings().id != id.text) continue;
    remove_observer(sim_, dumps_[k].get());
    dumps_.erase(dumps_.begin() + static_cast<std::ptrdiff_t>(k));
    return;
  }
  c.args.fail(
      id, fmt::format("could not find undump ID '{}'{}", id.text, did_you_mean(id.text, names)));
}

void SimulationSession::set_thermo_log(const std::string& path, bool append) {
  if (thermo_log_) remove_observer(sim_, thermo_log_.get());
  thermo_log_.reset();
  if (path == "none") return;
  thermo_log_ = std::make_unique<io::ThermoLog>(thermo_settings_, path, append);
  sim_.observers.push_back(thermo_log_.get());
}

void SimulationSession::cmd_thermo_log(Command& c) {
  const script::Word& file = c.args.next("a file name or 'none'");
  bool append = false;
  if (!c.args.done()) {
    c.args.choice("'append'", {"append"});
    append = true;
  }
  c.args.expect_end();
  at_location(file.span, [&] { set_thermo_log(file.text, append); });
  if (thermo_log_) thermo_log_->set_opened_at(file.span);
}

}  // namespace servodem::interp
