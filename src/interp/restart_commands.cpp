// Restart commands: `write_restart FILE`, `restart 0|N FILE|N FILE1 FILE2`, `read_restart
// FILE`, and the LIGGGHTS redefinition semantics: after read_restart the script defines the
// pair style and the fixes again, and a fix with the same ID and style takes its section.
// read_restart also takes LIGGGHTS 3.8's restart files (io/liggghts_restart.h), told apart by
// their first bytes: atoms and box only, every fix and contact starting afresh.

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <optional>

#include "interp/sim_session.h"
#include "io/dump_base.h"
#include "io/liggghts_restart.h"
#include "io/restart.h"
#include "util/error.h"
#include "util/stop_request.h"

namespace servodem::interp {

namespace {

/// Writes a restart every N steps, toggling between two names when given two.
class PeriodicRestart : public core::StepObserver {
 public:
  std::int64_t every = 0;
  std::vector<std::string> files;
  std::size_t next_file = 0;
  SourceSpan defined_at;

  std::int64_t last_written = -1;  ///< step of the last file written
  std::string last_path;

  void after_step(core::Simulation& sim) override {
    if (every <= 0 || files.empty() || sim.step % every != 0) return;
    write(sim);
  }

  /// Writes the next file now (a run stopped by a signal); "" when no restarts are asked for.
  std::string write_final(core::Simulation& sim) {
    if (every <= 0 || files.empty()) return "";
    if (last_written != sim.step) write(sim);
    return last_path;
  }

  void write(core::Simulation& sim) {
    std::string path = files[next_file];
    if (files.size() == 2) next_file = 1 - next_file;
    path = io::snapshot_path(path, sim.step);
    try {
      io::write_restart_file(path, io::collect_restart_state(sim, program_version));
    } catch (Error& e) {
      throw Error(
          e.kind(),
          fmt::format("{} (restart every {} steps, at step {})", e.message(), every, sim.step),
          defined_at);
    }
    last_written = sim.step;
    last_path = path;
  }
};

// `read_restart file.*`: the file of that pattern with the largest step (LAMMPS semantics).
// With a '%' too (LIGGGHTS' one file per processor), the base files are searched.
std::optional<std::string> newest_matching(const std::string& given) {
  std::string pattern = given;
  if (const auto percent = pattern.find('%'); percent != std::string::npos)
    pattern.replace(percent, 1, "base");
  const auto star = given.find('*');
  const std::filesystem::path p(pattern);
  const std::filesystem::path dir =
      p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  const std::string name = p.filename().string();
  const auto name_star = name.find('*');
  const std::string before = name.substr(0, name_star), after = name.substr(name_star + 1);
  std::optional<std::string> best;
  long long best_step = -1;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.size() <= before.size() + after.size() || f.rfind(before, 0) != 0 ||
        f.compare(f.size() - after.size(), after.size(), after) != 0)
      continue;
    const std::string digits = f.substr(before.size(), f.size() - before.size() - after.size());
    if (digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
      continue;
    const long long step = std::stoll(digits);
    if (step > best_step) {
      best_step = step;
      best = given.substr(0, star) + digits + given.substr(star + 1);
    }
  }
  return best;
}

}  // namespace

struct SimulationSession::RestartState {
  struct Pending {
    std::string id, style, label;
    std::uint32_t version = 0;
    std::vector<std::uint8_t> payload;
    bool claimed = false;
  };
  std::string path;  ///< the file read_restart read
  io::RestartMeta meta;
  int pair_history_size = 0;
  std::size_t pair_contacts = 0;
  std::vector<Pending> pending;
  PeriodicRestart periodic;
  bool observer_added = false;
};

void SimulationSession::cmd_write_restart(Command& c) {
  require_box(c);
  const script::Word& file = c.args.next("a restart file name");
  if (!c.args.done()) {
    const script::Word& w = c.args.peek();
    if (w.text == "fileper" || w.text == "nfile")
      c.args.fail(
          w,
          fmt::format(
              "write_restart {} writes one file per processor group in parallel LIGGGHTS; servodem "
              "is serial and writes one file",
              w.text));
    c.args.expect_end();
  }
  const std::string path = io::snapshot_path(file.text, sim_.step);
  at_location(file.span, [&] {
    io::write_restart_file(path, io::collect_restart_state(sim_, program_version));
  });
}

void SimulationSession::cmd_restart(Command& c) {
  const long long every = c.args.integer("a restart interval in steps (0 turns restart files off)");
  if (every < 0) c.args.fail(c.args.previous(), "the restart interval must be >= 0");
  if (!restart_) restart_ = std::make_shared<RestartState>();
  PeriodicRestart& p = restart_->periodic;
  if (every == 0) {
    c.args.expect_end();
    p.every = 0;
    p.files.clear();
    return;
  }
  std::vector<std::string> files;
  // As dumps do: the folder is created now, and a path that cannot be written is an error
  // here rather than at the first write, perhaps hours in.
  const auto folder_exists = [&](const script::Word& w) {
    at_location(w.span, [&] { io::check_writable(w.text, "restart file"); });
    return w.text;
  };
  files.push_back(folder_exists(c.args.next("a restart file name")));
  if (!c.args.done()) {
    const script::Word& w = c.args.peek();
    if (w.text == "fileper" || w.text == "nfile")
      c.args.fail(
          w, fmt::format(
                 "restart {} writes one file per processor group in parallel LIGGGHTS; servodem is "
                 "serial and writes one file",
                 w.text));
    files.push_back(folder_exists(c.args.next("a second restart file name")));
  }
  c.args.expect_end();
  if (files.size() == 2 && files[0] == files[1])
    c.args.fail(c.args.previous(),
                "the two restart file names must differ (they are written in turn)");
  p.every = every;
  p.files = files;
  p.next_file = 0;
  p.defined_at = c.name.span;
  if (!restart_->observer_added) {
    sim_.observers.push_back(&p);
    restart_->observer_added = true;
  }
}

void SimulationSession::cmd_read_restart(Command& c) {
  const script::Word& file = c.args.next("a restart file name");
  while (!c.args.done()) {
    // `remap` only matters for parallel runs where atoms are redistributed.
    if (!c.args.accept("remap"))
      c.args.fail(c.args.peek(),
                  fmt::format("unknown read_restart keyword '{}'", c.args.peek().text));
  }
  if (sim_.box.defined)
    c.args.fail(c.name,
                "read_restart must come before the simulation box is defined (it creates the box)");
  std::string path = file.text;
  if (path.find('*') != std::string::npos) {
    auto found = newest_matching(path);
    if (!found) script_error(file.span, fmt::format("read_restart: no file matches '{}'", path));
    path = *found;
  }
  if (!restart_) restart_ = std::make_shared<RestartState>();
  RestartState& r = *restart_;
  bool liggghts = false;
  at_location(file.span, [&] { liggghts = io::is_liggghts_restart_path(path); });
  if (liggghts) {
    read_liggghts_restart(file, path);
    return;
  }
  at_location(file.span, [&] {
    const io::RestartFile f = io::read_restart_file(path);
    r.meta = io::restore_meta(sim_, f);
    io::restore_particles(sim_, f, r.meta);
    r.pair_contacts = io::restore_pair_history(sim_, f);
    r.pair_history_size = sim_.pair_contacts.history_size;
    r.path = path;
    r.pending.clear();
    for (const io::InSection& s : f.sections) {
      if (s.kind != static_cast<std::uint32_t>(io::SectionKind::fix_state)) continue;
      RestartState::Pending pend;
      pend.id = s.id;
      pend.style = s.style;
      pend.label = s.label;
      pend.version = s.version;
      pend.payload.assign(f.data + s.payload_offset, f.data + s.payload_offset + s.payload_size);
      r.pending.push_back(std::move(pend));
    }
  });
  pending_restart_ = true;
  console_.to_both(fmt::format("Reading restart file '{}' written by {} at step {}\n", path,
                               r.meta.program_version, sim_.step));
  console_.to_both(fmt::format("  orthogonal box = ({} {} {}) to ({} {} {})\n", sim_.box.lo.x,
                               sim_.box.lo.y, sim_.box.lo.z, sim_.box.hi.x, sim_.box.hi.y,
                               sim_.box.hi.z));
  console_.to_both(fmt::format("  {} atoms\n", sim_.particles.size()));
}

void SimulationSession::read_liggghts_restart(const script::Word& file, const std::string& path) {
  RestartState& r = *restart_;
  io::LiggghtsRestart f;
  at_location(file.span, [&] {
    f = io::read_liggghts_restart(path);
    io::restore_liggghts_restart(sim_, f);
  });
  // Nothing for fixes to claim: every fix and the pair style start afresh.
  r.meta = io::RestartMeta{};
  r.meta.program_version = f.version;
  r.meta.particles = static_cast<std::int64_t>(f.atoms.size());
  r.path = path;
  r.pending.clear();
  r.pair_contacts = 0;
  r.pair_history_size = 0;
  pending_restart_ = true;
  console_.to_both(
      fmt::format("Reading restart file '{}' ({}) at step {}\n", path, f.version, sim_.step));
  console_.to_both(fmt::format("  orthogonal box = ({} {} {}) to ({} {} {})\n", sim_.box.lo.x,
                               sim_.box.lo.y, sim_.box.lo.z, sim_.box.hi.x, sim_.box.hi.y,
                               sim_.box.hi.z));
  console_.to_both(fmt::format("  {} atoms\n", sim_.particles.size()));
  std::string states;
  for (const std::string& s : f.fix_states) states += (states.empty() ? "" : ", ") + s;
  console_.warning(fmt::format(
      "restart file '{}' is LIGGGHTS': its contact history and fix states{} are not carried "
      "over; contacts start afresh at the next run, and the time step is {} s unless the script "
      "sets it",
      path, states.empty() ? std::string() : " (" + states + ")", sim_.dt));
}

void SimulationSession::stop_run(const SourceSpan& at) {
  const std::string reason = stop_reason_text(stop_reason());
  std::string message =
      fmt::format("stopped by {} after step {} (the run at {} was to end at step {})", reason,
                  sim_.step, location_string(at), sim_.run_last_step);
  if (restart_) {
    // The state after the last complete step, as `restart N` would have written it.
    const std::string path = restart_->periodic.write_final(sim_);
    if (!path.empty()) message += fmt::format("; restart file '{}' holds step {}", path, sim_.step);
  }
  throw Interrupted(message);
}

void SimulationSession::claim_restart_state(core::Fix& f) {
  RestartState& r = *restart_;
  const bool was_defined =
      std::any_of(r.meta.fixes.begin(), r.meta.fixes.end(),
                  [&](const auto& x) { return x.first == f.id && x.second == f.style; });
  // A fix the file did not have changes the physics: the next run recomputes the forces.
  if (!was_defined) sim_.forces_current = false;
  for (RestartState::Pending& p : r.pending) {
    if (p.id != f.id || p.claimed) continue;
    if (p.style != f.style)
      setup_error(
          fmt::format(
              "fix {} {}: the restart file '{}' holds the state of fix {} with style {}; define it "
              "with style {} to continue from that state, or use another fix ID to start afresh",
              f.id, f.style, r.path, p.id, p.style, p.style),
          f.defined_at);
    p.claimed = true;
    if (!f.has_restart_state()) {
      console_.warning(fmt::format(
          "fix {} {}: the restart file '{}' holds state for it, but this fix keeps none; ignored",
          f.id, f.style, r.path));
      return;
    }
    core::StateReader in(p.payload.data(), p.payload.size(),
                         fmt::format("restart file '{}', {}", r.path, p.label));
    f.read_restart(in, static_cast<int>(p.version));
    if (in.remaining() != 0)
      io_error(
          fmt::format("{}: {} byte(s) left over after fix {} read its state (corrupt section or "
                      "another version)",
                      in.what(), in.remaining(), f.id));
    return;
  }
}

void SimulationSession::finish_pending_restart() {
  if (!restart_) return;
  RestartState& r = *restart_;
  for (const RestartState::Pending& p : r.pending)
    // A distribution's generator matters only to an insertion that continues, and an
    // insertion cannot run without its distribution: no word for one left undefined.
    if (!p.claimed && p.style.rfind("particledistribution/", 0) != 0)
      console_.warning(fmt::format(
          "restart file '{}': no fix claimed the state of fix {} ({}); define 'fix {} … {} …' "
          "before the first run to continue it",
          r.path, p.id, p.style, p.id, p.style));
  const std::string now = sim_.pair ? sim_.pair->style : std::string();
  if (now != r.meta.pair_style) sim_.forces_current = false;
  if (r.pair_contacts > 0) {
    const int hs = sim_.pair ? sim_.pair->history_size() : 0;
    if (hs != r.pair_history_size)
      console_.warning(fmt::format(
          "restart file '{}': the history of {} particle-particle contact(s) was not used: "
          "the pair style now keeps {} history value(s) per contact, the file {}",
          r.path, r.pair_contacts, hs, r.pair_history_size));
  }
  r.pending.clear();
  r.pair_contacts = 0;
}

}  // namespace servodem::interp
