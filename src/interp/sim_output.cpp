// The output commands: dump, dump_modify, undump, thermo_log (and `-thermo FILE`), and the
// progress line. Dumps are StepObservers; each is checked (fields, meshes, writable path) at its
// command so a mistake points at the script word, never mid-run.

#include <fmt/format.h>
#include <algorithm>

#include "compute/computes.h"
#include "fix/mesh_surface.h"
#include "fix/print.h"
#include "interp/sim_session.h"
#include "io/dump_custom.h"
#include "io/dump_custom_vtk.h"
#include "io/dump_mesh_stl.h"
#include "io/dump_mesh_vtk.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

namespace {

void remove_observer(core::Simulation& sim, core::StepObserver* o) {
  sim.observers.erase(std::remove(sim.observers.begin(), sim.observers.end(), o),
                      sim.observers.end());
}

bool is_integer_field(const std::string& name) {
  return name == "id" || name == "type" || name == "ix" || name == "iy" || name == "iz";
}

// "c_ID[3]" → ("ID", 3); "c_ID" → ("ID", 0); false if malformed.
bool split_index(const std::string& ref, std::string& id, int& index) {
  index = 0;
  const auto open = ref.find('[');
  if (open == std::string::npos) {
    id = ref;
    return !id.empty();
  }
  if (ref.back() != ']') return false;
  const auto n = parse_integer(ref.substr(open + 1, ref.size() - open - 2));
  if (!n || *n < 1) return false;
  id = ref.substr(0, open);
  index = static_cast<int>(*n);
  return !id.empty();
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
  s.style = c.args.choice("a dump style", {"custom", "custom/vtk", "mesh/stl", "mesh/vtk"});
  const long long every = c.args.integer("a dump interval N");
  if (every < 1) c.args.fail(c.args.previous(), "the dump interval N must be >= 1");
  s.every = every;
  const script::Word& file = c.args.next("a dump file name");
  s.pattern = file.text;
  std::unique_ptr<io::Dump> dump;

  if (s.style == "custom" || s.style == "custom/vtk") {
    std::vector<io::DumpColumn> columns;
    std::vector<std::string> seen;
    while (!c.args.done()) {
      const script::Word& w = c.args.next("a dump field");
      io::DumpColumn col;
      col.name = w.text;
      if (auto get = compute::particle_field_accessor(w.text)) {
        col.integer = is_integer_field(w.text);
        col.fill = [get](core::Simulation& sim, std::vector<double>& out) {
          out.resize(sim.particles.size());
          for (std::size_t i = 0; i < out.size(); ++i) out[i] = get(sim, i);
        };
      } else if (w.text.rfind("c_", 0) == 0) {
        std::string cid;
        int index = 0;
        if (!split_index(w.text.substr(2), cid, index))
          c.args.fail(w, fmt::format("bad compute reference '{}'", w.text));
        core::Compute* comp = sim_.find_compute(cid);
        if (!comp)
          c.args.fail(w, fmt::format("could not find dump {} compute ID '{}'", s.style, cid));
        if (comp->peratom_columns() == 0)
          c.args.fail(w, fmt::format("dump {} compute '{}' does not compute per-particle values",
                                     s.style, cid));
        if (index > comp->peratom_columns() || (index == 0 && comp->peratom_columns() > 1))
          c.args.fail(
              w,
              fmt::format("dump {} compute '{}' has {} per-particle column(s); {} is out of range",
                          s.style, cid, comp->peratom_columns(),
                          index == 0 ? std::string("no index") : w.text));
        const int column = index == 0 ? 0 : index - 1;
        const std::string dump_id = s.id;
        col.fill = [cid, column, dump_id](core::Simulation& sim, std::vector<double>& out) {
          core::Compute* cc = sim.find_compute(cid);
          if (!cc || cc->peratom_columns() <= column)
            setup_error(fmt::format("dump {}: compute '{}' no longer exists or lost column {}",
                                    dump_id, cid, column + 1));
          cc->peratom(sim, column, out);
        };
      } else if (w.text.rfind("v_", 0) == 0) {
        const std::string name = w.text.substr(2);
        if (!interp_.variables().exists(name))
          c.args.fail(w, fmt::format("could not find dump {} variable name '{}'{}", s.style, name,
                                     did_you_mean(name, interp_.variables().names())));
        if (interp_.variables().style(name) != VariableStyle::atom)
          c.args.fail(
              w, fmt::format("dump {} variable '{}' is not an atom-style variable", s.style, name));
        const SourceSpan span = w.span;
        col.fill = [this, name, span](core::Simulation&, std::vector<double>& out) {
          interp_.variables().evaluate_atoms(name, span, out);
        };
      } else if (w.text.rfind("f_", 0) == 0) {
        c.args.fail(w, fmt::format("dump {}: fix '{}' has no per-particle values in servodem",
                                   s.style, w.text.substr(2)));
      } else {
        c.args.fail(w, fmt::format("unknown dump {} field '{}'{}", s.style, w.text,
                                   did_you_mean(w.text, compute::particle_field_names())));
      }
      // custom/vtk writes a repeated field once (LIGGGHTS' `type type`); custom repeats it.
      if (s.style == "custom/vtk" && std::find(seen.begin(), seen.end(), w.text) != seen.end())
        continue;
      seen.push_back(w.text);
      columns.push_back(std::move(col));
    }
    if (columns.empty()) c.args.fail_expected("at least one dump field");
    if (s.style == "custom") {
      dump = std::make_unique<io::DumpCustom>(s, std::move(columns));
    } else {
      for (const char* axis : {"x", "y", "z"})
        if (std::find(seen.begin(), seen.end(), axis) == seen.end()) {
          auto get = compute::particle_field_accessor(axis);
          columns.push_back({axis, false, [get](core::Simulation& sim, std::vector<double>& out) {
                               out.resize(sim.particles.size());
                               for (std::size_t i = 0; i < out.size(); ++i) out[i] = get(sim, i);
                             }});
        }
      const std::string ext = file.text.size() >= 4 ? file.text.substr(file.text.size() - 4) : "";
      if (ext != ".vtk" && ext != ".vtp")
        c.args.fail(
            file,
            "dump custom/vtk writes legacy '.vtk' or XML '.vtp' files; name the file accordingly");
      dump = std::make_unique<io::DumpCustomVtk>(s, std::move(columns));
    }
  } else {
    io::MeshVtkFields fields;
    std::vector<std::string> mesh_ids;
    while (!c.args.done()) {
      const script::Word& w = c.args.next("a mesh fix ID or keyword");
      if (s.style == "mesh/vtk") {
        if (w.text == "stress") {
          fields.stress = true;
          continue;
        }
        if (w.text == "stresscomponents") {
          fields.stresscomponents = true;
          continue;
        }
        if (w.text == "vel") {
          fields.vel = true;
          continue;
        }
        if (w.text == "id") {
          fields.id = true;
          continue;
        }
        if (w.text == "area") {
          fields.area = true;
          continue;
        }
      }
      core::Fix* f = sim_.find_fix(w.text);
      if (!f || !dynamic_cast<fix::MeshSurface*>(f)) {
        std::vector<std::string> names;
        for (const auto& x : sim_.fixes)
          if (dynamic_cast<fix::MeshSurface*>(x.get())) names.push_back(x->id);
        if (s.style == "mesh/vtk")
          for (const char* k : {"stress", "stresscomponents", "vel", "id", "area"})
            names.emplace_back(k);
        c.args.fail(w, fmt::format("dump {}: '{}' is not a mesh fix{}{}", s.style, w.text,
                                   s.style == "mesh/vtk" ? " or a mesh/vtk keyword" : "",
                                   did_you_mean(w.text, names)));
      }
      mesh_ids.push_back(w.text);
    }
    const std::string dump_id = s.id, style = s.style;
    io::MeshResolver resolver = [mesh_ids, dump_id, style](core::Simulation& sim) {
      std::vector<io::MeshSource> out;
      auto add = [&](fix::MeshSurface* m) {
        out.push_back({m->id, &m->mesh(), &m->triangle_forces()});
      };
      if (mesh_ids.empty()) {
        for (const auto& f : sim.fixes)
          if (auto* m = dynamic_cast<fix::MeshSurface*>(f.get())) add(m);
        if (out.empty())
          sim.console.warning(fmt::format("dump {} {} finds no mesh fix to write", dump_id, style));
      }
      for (const auto& mid : mesh_ids) {
        auto* m = dynamic_cast<fix::MeshSurface*>(sim.find_fix(mid));
        if (!m)
          setup_error(
              fmt::format("dump {} {}: mesh fix '{}' no longer exists", dump_id, style, mid));
        add(m);
      }
      return out;
    };
    if (s.style == "mesh/stl")
      dump = std::make_unique<io::DumpMeshStl>(s, std::move(resolver));
    else
      dump = std::make_unique<io::DumpMeshVtk>(s, fields, std::move(resolver));
  }

  try {
    dump->open(sim_, file.span);
  } catch (Error& e) {
    throw Error(e.kind(), e.message(), file.span);
  }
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
        "a dump_modify keyword", {"sort", "first", "pad", "every", "flush", "append", "label"});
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
  try {
    set_thermo_log(file.text, append);
    if (thermo_log_) thermo_log_->set_opened_at(file.span);
  } catch (Error& e) {
    throw Error(e.kind(), e.message(), file.span);
  }
}

}  // namespace servodem::interp
