#pragma once
// The simulation commands of the script language, bound to one Simulation. The command table
// is register_commands() in sim_session.cpp; the handlers live by concern in
// setup_commands.cpp, particle_commands.cpp, style_commands.cpp, run_commands.cpp,
// output_commands.cpp and restart_commands.cpp; formula_context.cpp lets formulas read the
// simulation.

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compute/compute_styles.h"
#include "core/region_styles.h"
#include "core/simulation.h"
#include "fix/fix_styles.h"
#include "interp/formula_context.h"
#include "interp/interpreter.h"
#include "io/dump_base.h"
#include "io/dump_styles.h"
#include "io/dump_thermo.h"
#include "io/progress.h"
#include "io/thermo.h"
#include "pair/pair_styles.h"

namespace servodem::interp {

inline constexpr const char* program_version = "servodem 0.1.0";

class SimulationSession {
 public:
  SimulationSession(Interpreter& interp, Console& console);
  ~SimulationSession();
  core::Simulation& simulation() { return sim_; }
  /// `-thermo FILE`: the thermo table alone in FILE (CSV when it ends in .csv); "none" stops it.
  void set_thermo_log(const std::string& path, bool append = false);
  /// Fuzzing: every `run` command does at most `steps` steps (default: no limit).
  void set_step_limit(std::int64_t steps) { step_limit_ = steps; }

 private:
  void register_commands();
  void before_command(const Command& c, const CommandFlags& flags);
  void require_box(const Command& c) const;
  void require_no_box(const Command& c) const;

  // set-up commands (setup_commands.cpp)
  void cmd_units(Command& c);
  void cmd_atom_style(Command& c);
  void cmd_atom_modify(Command& c);
  void cmd_boundary(Command& c);
  using Boundaries = std::array<std::array<core::BoundaryStyle, 2>, 3>;
  /// Three boundary words (`p`, `f`, `s`, `m`, one or two letters) for x, y, z.
  static Boundaries read_boundary(script::ArgReader& args);
  void cmd_change_box(Command& c);  // box_commands.cpp
  void cmd_newton(Command& c);
  void cmd_hard_particles(Command& c);  // and soft_particles
  void cmd_communicate(Command& c);
  void cmd_region(Command& c);
  void cmd_create_box(Command& c);
  void cmd_create_atoms(Command& c);  // particle_commands.cpp, as delete_atoms and velocity
  void cmd_delete_atoms(Command& c);
  void cmd_read_data(Command& c);
  void cmd_write_data(Command& c);
  void cmd_set(Command& c);
  void cmd_group(Command& c);
  /// `group G id|type …`: a list of N, A:B, A:B:C, or one comparison (< <= > >= == != <>).
  void select_by_number(Command& c, const std::string& style, std::uint32_t bit);
  void cmd_timestep(Command& c);
  void cmd_neighbor(Command& c);
  void cmd_neigh_modify(Command& c);
  void cmd_velocity(Command& c);
  /// delete_atoms overlap: which particles go (LIGGGHTS' order-dependent rule).
  std::vector<char> overlap_deletions(double cut, std::uint32_t bit1, std::uint32_t bit2) const;
  /// velocity zero linear|angular on a group.
  void zero_group_motion(Command& c, std::uint32_t bit, bool linear);

  // style commands (style_commands.cpp)
  void cmd_pair_style(Command& c);
  void cmd_pair_coeff(Command& c);
  void cmd_fix(Command& c);
  void cmd_unfix(Command& c);
  void cmd_fix_modify(Command& c);
  void cmd_compute(Command& c);
  void cmd_compute_modify(Command& c);
  void cmd_uncompute(Command& c);

  // thermo and run commands (run_commands.cpp)
  void cmd_thermo(Command& c);
  void cmd_thermo_style(Command& c);
  void cmd_thermo_modify(Command& c);
  void cmd_run(Command& c);
  void cmd_reset_timestep(Command& c);
  void run_steps(const core::RunOptions& options, const SourceSpan& at);

  // output commands (output_commands.cpp)
  void register_output();
  void cmd_dump(Command& c);
  void cmd_dump_modify(Command& c);
  void cmd_undump(Command& c);
  void cmd_thermo_log(Command& c);

  // restart files (restart_commands.cpp)
  void cmd_write_restart(Command& c);
  void cmd_restart(Command& c);
  void cmd_read_restart(Command& c);
  /// read_restart of a LIGGGHTS 3.8 file (its format detected by cmd_read_restart).
  void read_liggghts_restart(const script::Word& file, const std::string& path);
  /// After `read_restart`: gives a newly defined fix its stored section (same ID and style).
  void claim_restart_state(core::Fix& f);
  /// At the first run after `read_restart`: warns about state nobody claimed.
  void finish_pending_restart();
  /// After a run stopped by a signal or -timeout: writes the final restart file when `restart N`
  /// asked for them and throws Interrupted naming the step.
  [[noreturn]] void stop_run(const SourceSpan& at);
  struct RestartState;

  Interpreter& interp_;
  Console& console_;
  core::Simulation sim_;
  io::ThermoSettings thermo_settings_;
  io::Thermo thermo_{thermo_settings_};
  SourceSpan thermo_style_at_;
  std::vector<SourceSpan> thermo_keyword_spans_;  ///< one per custom keyword (empty: style one)
  std::unique_ptr<script::ExpressionContext> context_;
  std::unique_ptr<VariableBridge> bridge_;
  // The style tables, one per kind of style (the command table is register_commands()).
  pair::PairStyles pair_styles_ = pair::pair_styles();
  fix::FixStyles fix_styles_ = fix::fix_styles();
  compute::ComputeStyles compute_styles_ = compute::compute_styles();
  core::RegionStyles region_styles_ = core::region_styles();
  io::DumpStyles dump_styles_ = io::dump_styles();
  io::MeshFixes mesh_fixes_;               // what the mesh dumps see of the mesh fixes
  bool pending_restart_ = false;           // read_restart happened; fixes are being redefined
  std::shared_ptr<RestartState> restart_;  // pending sections, `restart N` schedule
  // Output (output_commands.cpp): dumps in definition order, the thermo-only file, the progress
  // line.
  std::vector<std::unique_ptr<io::Dump>> dumps_;
  std::unique_ptr<io::ThermoLog> thermo_log_;
  std::unique_ptr<io::ProgressLine> progress_;
  std::int64_t step_limit_ = std::numeric_limits<std::int64_t>::max();
};

}  // namespace servodem::interp
