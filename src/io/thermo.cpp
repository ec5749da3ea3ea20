#include "io/thermo.h"

#include <fmt/format.h>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

#include "script/reference.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::io {

namespace {

double kinetic_energy(const core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  double ke = 0;
  for (std::size_t i = 0; i < p.size(); ++i) ke += p.mass[i] * norm2(p.v[i]);
  return 0.5 * ke;
}

double rotational_energy(const core::Simulation& sim) {
  const core::Particles& p = sim.particles;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.4 * p.mass[i] * p.radius[i] * p.radius[i] * norm2(p.omega[i]);
  return 0.5 * e;
}

double elapsed_seconds(const core::Simulation& sim) { return thermo_cpu_seconds(sim); }

}  // namespace

double thermo_cpu_seconds(const core::Simulation& sim) {
  if (!sim.running || sim.step == sim.run_first_step) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - sim.run_started).count();
}

namespace {

struct Builtin {
  const char* name;
  const char* header;
  bool integer;
  double (*value)(core::Simulation&);
};

const Builtin builtins[] = {
    {"step", "Step", true, [](core::Simulation& s) { return static_cast<double>(s.step); }},
    {"elapsed", "Elapsed", true,
     [](core::Simulation& s) { return static_cast<double>(s.step - s.run_first_step); }},
    {"elaplong", "Elaplong", true,
     [](core::Simulation& s) { return static_cast<double>(s.step - s.run_first_step); }},
    {"dt", "Dt", false, [](core::Simulation& s) { return s.dt; }},
    {"time", "Time", false, [](core::Simulation& s) { return s.time(); }},
    {"cpu", "CPU", false, [](core::Simulation& s) { return elapsed_seconds(s); }},
    {"tpcpu", "T/CPU", false,
     [](core::Simulation& s) {
       const double t = elapsed_seconds(s);
       return t > 0 ? (s.time() - s.run_first_step * s.dt) / t : 0.0;
     }},
    {"spcpu", "S/CPU", false,
     [](core::Simulation& s) {
       const double t = elapsed_seconds(s);
       return t > 0 ? static_cast<double>(s.step - s.run_first_step) / t : 0.0;
     }},
    {"cpuremain", "CPULeft", false,
     [](core::Simulation& s) {
       const double t = elapsed_seconds(s);
       const double done = static_cast<double>(s.step - s.run_first_step);
       return done > 0 ? t / done * static_cast<double>(s.run_last_step - s.step) : 0.0;
     }},
    {"atoms", "Atoms", true,
     [](core::Simulation& s) { return static_cast<double>(s.particles.size()); }},
    {"ke", "KinEng", false, [](core::Simulation& s) { return kinetic_energy(s); }},
    {"erotate", "RotEng", false, [](core::Simulation& s) { return rotational_energy(s); }},
    {"vol", "Volume", false, [](core::Simulation& s) { return s.box.volume(); }},
    {"lx", "Lx", false, [](core::Simulation& s) { return s.box.length(0); }},
    {"ly", "Ly", false, [](core::Simulation& s) { return s.box.length(1); }},
    {"lz", "Lz", false, [](core::Simulation& s) { return s.box.length(2); }},
    {"xlo", "Xlo", false, [](core::Simulation& s) { return s.box.lo.x; }},
    {"xhi", "Xhi", false, [](core::Simulation& s) { return s.box.hi.x; }},
    {"ylo", "Ylo", false, [](core::Simulation& s) { return s.box.lo.y; }},
    {"yhi", "Yhi", false, [](core::Simulation& s) { return s.box.hi.y; }},
    {"zlo", "Zlo", false, [](core::Simulation& s) { return s.box.lo.z; }},
    {"zhi", "Zhi", false, [](core::Simulation& s) { return s.box.hi.z; }},
    {"nbuild", "Nbuild", true,
     [](core::Simulation& s) { return static_cast<double>(s.neighbor.builds); }},
};

}  // namespace

const std::vector<std::string>& thermo_keyword_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& b : builtins) n.emplace_back(b.name);
    return n;
  }();
  return names;
}

std::optional<double> thermo_keyword_value(core::Simulation& sim, const std::string& keyword) {
  for (const auto& b : builtins)
    if (keyword == b.name) return b.value(sim);
  return std::nullopt;
}

ThermoColumn make_thermo_column(core::Simulation& sim, const std::string& keyword,
                                const std::function<void(const std::string&)>& error) {
  ThermoColumn c;
  c.keyword = keyword;
  for (const auto& b : builtins) {
    if (keyword == b.name) {
      c.header = b.header;
      c.integer = b.integer;
      auto fn = b.value;
      c.value = [fn](core::Simulation& s) { return fn(s); };
      c.extensive = keyword == "ke" || keyword == "erotate";
      return c;
    }
  }
  // "c_ID" / "f_ID[3]" / "v_name": prefix, id, index (0 scalar).
  const auto ref = keyword.size() >= 3 ? script::parse_reference(keyword) : std::nullopt;
  if (!ref || !ref->well_formed || ref->id.empty()) {
    const std::string hint = script::missing_thermo_keyword_hint(keyword);
    error(fmt::format("unknown thermo keyword '{}'{}", keyword,
                      hint.empty() ? did_you_mean(keyword, thermo_keyword_names()) : hint));
    return c;
  }
  const char prefix = ref->prefix;
  const std::string& id = ref->id;
  const int index = ref->index;
  c.header = thermo_reference_header(keyword);
  if (prefix == 'c') {
    core::Compute* comp = sim.find_compute(id);
    if (!comp) error(fmt::format("could not find thermo compute ID '{}'", id));
    if (index == 0 && !comp->has_scalar())
      error(fmt::format("thermo compute '{}' does not compute a scalar", id));
    if (index > 0 && index > comp->vector_size())
      error(fmt::format("thermo compute vector '{}' is accessed out of range ([{}] of {})", keyword,
                        index, comp->vector_size()));
    c.extensive = comp->extensive();
    c.value = [comp, index](core::Simulation& s) {
      return index == 0 ? comp->scalar(s) : comp->vector(s, index - 1);
    };
  } else if (prefix == 'f') {
    core::Fix* f = sim.find_fix(id);
    if (!f) error(fmt::format("could not find thermo fix ID '{}'", id));
    if (index == 0 && !f->has_scalar())
      error(fmt::format("thermo fix '{}' does not compute a scalar", id));
    if (index > 0 && index > f->vector_size()) {
      const std::string hint = f->vector_hint();
      error(fmt::format("thermo fix vector '{}' is accessed out of range ([{}] of {}){}", keyword,
                        index, f->vector_size(), hint.empty() ? "" : "; " + hint));
    }
    c.extensive = f->vector_extensive();
    c.value = [f, index](core::Simulation& s) {
      return index == 0 ? f->scalar(s) : f->vector(s, index - 1);
    };
  } else {
    if (index != 0) error(fmt::format("thermo variable '{}' cannot be indexed", keyword));
    if (!sim.variables || !sim.variables->is_equal_style(id))
      error(fmt::format("thermo custom variable '{}' is not an equal-style variable", id));
    c.value = [id](core::Simulation& s) { return s.variables->evaluate_equal(id); };
  }
  return c;
}

void Thermo::configure(core::Simulation& sim,
                       const std::function<void(std::size_t, const std::string&)>& error) {
  columns_.clear();
  for (std::size_t k = 0; k < settings_.keywords.size(); ++k) {
    columns_.push_back(make_thermo_column(sim, settings_.keywords[k],
                                          [&](const std::string& msg) { error(k, msg); }));
    // A fix whose output is valid every N steps only (ave/time's Nfreq): thermo must print on
    // its multiples, as LIGGGHTS 3.8 requires.
    const auto ref = script::parse_reference(settings_.keywords[k]);
    if (!ref || ref->prefix != 'f' || !settings_.every_variable.empty()) continue;
    const core::Fix* f = sim.find_fix(ref->id);
    if (f && settings_.every % f->global_freq() != 0)
      error(k, fmt::format("thermo and fix '{}' are not computed at compatible times: thermo "
                           "every {} steps, the fix's output is valid every {}",
                           f->id, settings_.every, f->global_freq()));
  }
}

std::int64_t Thermo::next_print(core::Simulation& sim) const {
  std::int64_t every = settings_.every;
  if (!settings_.every_variable.empty() && sim.variables)
    every = static_cast<std::int64_t>(sim.variables->evaluate_equal(settings_.every_variable));
  if (every <= 0) return sim.run_last_step;
  const std::int64_t next = (sim.step / every + 1) * every;
  return std::min(next, sim.run_last_step);
}

std::string Thermo::row(core::Simulation& sim) {
  return format_thermo_row(sim, settings_, columns_, false, thermo_cpu_seconds(sim)) + '\n';
}

void Thermo::run_setup(core::Simulation& sim) {
  sim.console.flush_deferred();
  const double mbytes = static_cast<double>(simulation_memory_bytes(sim)) / (1024.0 * 1024.0);
  std::string header = fmt::format("Memory usage per processor = {:.4g} Mbytes\n", mbytes);
  // The multi-line layout names each value in its rows instead.
  if (!settings_.multi) header += format_thermo_header(columns_, false) + '\n';
  sim.console.to_both(header);
  in_block_ = true;
  sim.console.to_both(row(sim));
  last_printed_ = sim.step;
  next_step_ = next_print(sim);
  if (settings_.flush) sim.console.flush();
}

void Thermo::after_step(core::Simulation& sim) {
  if (sim.step != next_step_) return;
  sim.console.to_both(row(sim));
  last_printed_ = sim.step;
  next_step_ = next_print(sim);
  if (settings_.flush) sim.console.flush();
}

void Thermo::run_end(core::Simulation& sim) {
  // A run stopped early (signal, -timeout) still shows the state it stopped in, as the last
  // row of a finished run does.
  if (sim.step != last_printed_) {
    sim.console.to_both(row(sim));
    last_printed_ = sim.step;
  }
  in_block_ = false;
  const core::Timing& t = sim.timing;
  const std::int64_t steps = sim.step - sim.run_first_step;
  std::string out = fmt::format("Loop time of {:.6g} on 1 procs for {} steps with {} atoms\n\n",
                                t.total, steps, sim.particles.size());
  const double total = t.total > 0 ? t.total : 1.0;
  const auto line = [&](const char* name, double v) {
    out += fmt::format("{:<5} time (%) = {:.6g} ({:.6g})\n", name, v, 100.0 * v / total);
  };
  line("Pair", t.pair);
  line("Neigh", t.neighbor);
  line("Walls", t.walls);
  line("Integ", t.integrate);
  line("Outpt", t.output);
  line("Other", t.other);
  const double ps = steps > 0 && sim.particles.size() > 0
                        ? t.total / (static_cast<double>(steps) * sim.particles.size())
                        : 0;
  const double per_particle =
      sim.particles.empty() ? 0.0 : static_cast<double>(sim.touching_pairs) / sim.particles.size();
  out += fmt::format(
      "\nNeighbor list builds = {}\nPair list entries = {} ({:.3g} per particle), touching = "
      "{:.3g} per particle\n",
      sim.run_neighbor_builds, sim.pair_contacts.entries(),
      sim.particles.empty()
          ? 0.0
          : static_cast<double>(sim.pair_contacts.entries()) / sim.particles.size(),
      2.0 * per_particle);
  out += fmt::format("Cost = {:.4g} ns per particle-step\n", ps * 1e9);
  const std::size_t peak = peak_memory_bytes();
  if (peak > 0 && !sim.particles.empty())
    out += fmt::format("Peak memory = {:.4g} MB ({:.0f} bytes per particle)\n",
                       static_cast<double>(peak) / (1024.0 * 1024.0),
                       static_cast<double>(peak) / static_cast<double>(sim.particles.size()));
  std::int64_t triangles = 0;
  std::size_t mesh_bytes = 0;
  for (const auto& f : sim.fixes) {
    triangles += f->mesh_triangles();
    mesh_bytes += f->mesh_memory_bytes();
  }
  if (triangles > 0)
    out += fmt::format("Mesh memory = {:.4g} MB ({:.0f} bytes per triangle, {} triangles)\n",
                       static_cast<double>(mesh_bytes) / (1024.0 * 1024.0),
                       static_cast<double>(mesh_bytes) / static_cast<double>(triangles), triangles);
  if (sim.lost_particles > 0) out += fmt::format("Lost particles = {}\n", sim.lost_particles);
  out += '\n';
  sim.console.to_both(out);
  sim.console.flush_deferred();
  sim.console.flush();
}

std::size_t peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0)
      return static_cast<std::size_t>(std::stoull(line.substr(6))) * 1024;
  return 0;
}

std::size_t simulation_memory_bytes(const core::Simulation& sim) {
  std::size_t bytes = sim.particles.memory_bytes() + sim.pair_contacts.memory_bytes() +
                      sim.previous_pair_contacts.memory_bytes() + sim.neighbor.grid.memory_bytes() +
                      sim.neighbor.x_at_build.capacity() * sizeof(Vec3) +
                      sim.neighbor.ids_at_build.capacity() * sizeof(core::ParticleId);
  for (const auto& f : sim.fixes) bytes += f->memory_bytes();
  return bytes;
}

}  // namespace servodem::io
