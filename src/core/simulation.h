#pragma once
// The whole state of one simulation and the velocity-Verlet run loop that advances it.

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/neighbor.h"
#include "core/particles.h"
#include "core/region.h"
#include "core/style.h"
#include "util/console.h"

namespace servodem::core {

/// Named particle groups as bits of Particles::mask; bit 0 is "all".
class GroupTable {
 public:
  GroupTable() { names_.push_back("all"); }
  /// The bit of a group, or 0 if there is none of that name.
  std::uint32_t bit(const std::string& name) const;
  /// Finds or creates a group (in the first free bit); throws a setup error beyond 32 groups.
  std::uint32_t define(const std::string& name);
  /// Frees a group's bit (`group ID delete`); the caller clears it from the particles.
  void remove(const std::string& name);
  /// Appends the next bit as it was in a restart file ("" for a free bit).
  void restore_slot(const std::string& name) { names_.push_back(name); }
  /// Names by bit; "" marks a bit freed by `group delete`.
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

/// A `fix property/global` value table (materials and the like).
struct GlobalProperty {
  std::string name;   ///< youngsModulus, coefficientFriction, …
  std::string style;  ///< scalar, vector, peratomtype, peratomtypepair, matrix
  int columns = 1;
  std::vector<double> values;
  std::string fix_id;
  SourceSpan defined_at;
};

/// Equal-style variables as fixes see them (implemented by the interpreter).
class VariableAccess {
 public:
  virtual ~VariableAccess() = default;
  virtual bool is_equal_style(const std::string& name) const = 0;
  virtual double evaluate_equal(const std::string& name) = 0;
};

/// Output that follows the run (thermo, dumps, fix print files, progress).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void run_setup(Simulation&) {}
  virtual void after_step(Simulation&) {}
  virtual void run_end(Simulation&) {}
};

/// One particle's pair virial [N·m]: xx yy zz xy xz yz (LAMMPS' vatom order).
using PairVirial = std::array<double, 6>;

enum class LostPolicy { ignore, warn, error };

struct RunOptions {
  std::int64_t steps = 0;
  bool pre = true;   ///< run setup (init, neighbour build, setup forces)
  bool post = true;  ///< print the timing summary
  std::int64_t start_step = -1, stop_step = -1;  ///< for `ramp()` over a sequence of runs
};

/// Wall-clock seconds spent in each part of the step.
struct Timing {
  double pair = 0, neighbor = 0, walls = 0, integrate = 0, output = 0, other = 0, total = 0;
};

class Simulation {
 public:
  /// The console names this simulation's step when a write to the log fails.
  explicit Simulation(Console& out) : console(out) { console.set_step_source(&step); }
  /// Fixes go first: some unregister themselves from tables below them.
  ~Simulation() {
    fixes.clear();
    computes.clear();
    if (console.step_source() == &step) console.set_step_source(nullptr);
  }
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  Console& console;
  std::string units = "si";
  Box box;
  int ntypes = 0;
  Particles particles;
  GroupTable groups;
  std::map<std::string, std::unique_ptr<Region>> regions;
  NeighborSearch neighbor;
  /// The pair list with its contact history; `previous` keeps the last one for transfer.
  ContactTable pair_contacts, previous_pair_contacts;
  /// Build references of moving geometry read from a restart file, by fix id; each fix that
  /// is defined again takes its own at the next run's set-up.
  std::map<std::string, std::vector<Vec3>> pending_build_references;
  std::unique_ptr<PairStyle> pair;
  std::vector<std::unique_ptr<Fix>> fixes;
  std::vector<std::unique_ptr<Compute>> computes;
  std::map<std::string, GlobalProperty> properties;
  std::vector<StepObserver*> observers;
  VariableAccess* variables = nullptr;

  double dt = 1e-8;  ///< time step [s] (LIGGGHTS' si default)
  std::int64_t step = 0;
  double atime = 0;  ///< simulation time at step `atimestep` [s]
  std::int64_t atimestep = 0;
  bool newton_pair = true;
  /// `hard_particles yes` / `soft_particles yes` (LIGGGHTS' top-level commands): allow
  /// Young's moduli above 1e9 Pa / below 5e6 Pa in si units.
  bool hard_particles = false;
  bool soft_particles = false;
  bool ghost_velocities = false;  ///< `communicate … vel yes` (recorded for compatibility)
  LostPolicy lost_policy = LostPolicy::ignore;
  std::int64_t lost_particles = 0;
  /// Whether this run's first lost particle was described already (one warning per run).
  bool loss_described_this_run = false;
  /// True while f and torque hold the forces of the current state (set by a step, by a
  /// restart file; cleared by commands that change the physics). A run does not recompute
  /// them at setup, which makes continued runs exact.
  bool forces_current = false;
  bool first_run_done = false;
  bool dt_set = false;

  // The run in progress.
  std::int64_t run_first_step = 0, run_last_step = 0;  ///< of this `run` command
  std::int64_t ramp_begin = 0, ramp_end = 0;           ///< of `run … start stop` (ramp())
  bool running = false;
  Timing timing;
  std::chrono::steady_clock::time_point run_started;
  std::int64_t run_neighbor_builds = 0;
  /// Builds of this run that came on the first step the check was allowed to look (delay,
  /// every > 1) and may have come late; warned about at the end of the run.
  std::int64_t run_dangerous_builds = 0;
  /// Per-particle pair virial Σ ½ d⊗F over each particle's contacts, d = x_i - x_j (LAMMPS'
  /// per-atom virial), tallied by the pair pass while `tally_pair_virial` is set (a compute
  /// stress/atom exists); indexed by local particle index of that pass.
  std::vector<PairVirial> pair_virial;
  bool tally_pair_virial = false;
  std::int64_t pair_virial_step = -1;  ///< the step pair_virial was tallied on (-1: never)
  /// Touching particle pairs in the last force pass (for the contacts-per-particle figure).
  std::int64_t touching_pairs = 0;

  double time() const { return atime + static_cast<double>(step - atimestep) * dt; }
  /// A warning that never breaks a thermo block: kept until the block ends while a run
  /// prints, written at once otherwise.
  void warn(std::string text) {
    if (running)
      console.deferred_warning(std::move(text));
    else
      console.warning(text);
  }
  void set_timestep(double new_dt);

  Fix* find_fix(const std::string& fix_id) const;
  Compute* find_compute(const std::string& compute_id) const;
  const GlobalProperty* find_property(const std::string& name) const;
  template <class T>
  std::vector<T*> fixes_of_type() const {
    std::vector<T*> out;
    for (const auto& f : fixes)
      if (auto* t = dynamic_cast<T*>(f.get())) out.push_back(t);
    return out;
  }
  double max_radius() const;
  double min_radius() const;

  /// Runs `options.steps` steps of velocity Verlet.
  void run(const RunOptions& options);
  /// Requests a neighbour rebuild at the next opportunity (new particles, radius change).
  void request_rebuild() { rebuild_requested_ = true; }
  /// Marks that local particle indices changed (removal, external reorder) since the build.
  void note_order_changed() { order_changed_ = true; }
  /// Builds the neighbour lists now (and transfers history); used by setup and by commands.
  /// `drop_separated_history`: a rebuild inside a run, where a pair that no longer touches
  /// leaves its history behind (see NeighborSettings::history_until_rebuild).
  /// `restart_skin_check` false: a rebuild only for a sort, after which the half-skin test
  /// still measures from the last full build.
  void rebuild_neighbors(bool drop_separated_history = false, bool restart_skin_check = true);
  /// Zeroes forces and computes pair and wall forces for the current state.
  void compute_forces(bool update_history);

  /// Sets shrink-wrapped sides to the particles' and meshes' extent (padded as LIGGGHTS).
  void update_shrink_wrap();
  /// Removes particles flagged `remove` (lost or deleted) and records the order change.
  void remove_particles(const std::vector<char>& remove);
  /// Gives local particle i the id `new_ids[i]` (delete_atoms' `compress yes`). The
  /// neighbour list's record of ids is translated too, so contact history still follows
  /// each particle at the next rebuild.
  void renumber_particles(const std::vector<ParticleId>& new_ids);

 private:
  void setup_run(const RunOptions& options);
  void one_step();
  bool boundary_pass();  // wraps periodic particles, removes lost ones; true if removed
  void sort_particles();
  void check_finite_state() const;
  void prepare_stage_lists();

  std::vector<Fix*> initial_integrate_, pre_exchange_, pre_force_, post_force_, final_integrate_,
      end_of_step_;
  bool rebuild_requested_ = true;
  bool order_changed_ = false;
};

/// Whether this force pass runs the per-contact guard (instability, passing through): every
/// set-up pass, every 8th step, and every step that rebuilt the neighbour lists: a contact
/// that runs away moves particles past half the skin within a few steps, so from then on it is
/// checked every step, while a scene at rest pays for one step in eight.
inline bool guard_step(const Simulation& sim, bool update_history) {
  return !update_history || sim.step % 8 == 0 || sim.neighbor.last_build_step == sim.step;
}

}  // namespace servodem::core
