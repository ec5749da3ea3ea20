// The session: construction, the command table (one row per simulation command, with whether
// it keeps the stored forces) and the checks every command shares.

#include "interp/sim_session.h"

#include <fmt/format.h>

#include "interp/formula_context.h"
#include "util/error.h"

namespace servodem::interp {

SimulationSession::SimulationSession(Interpreter& interp, Console& console)
    : interp_(interp), console_(console), sim_(console) {
  context_ = make_formula_context(sim_);
  bridge_ = std::make_unique<VariableBridge>(interp_.variables());
  sim_.variables = bridge_.get();
  sim_.observers.push_back(&thermo_);
  interp_.set_expression_context(context_.get());
  register_commands();
  interp_.before_command = [this](const Command& c, const CommandFlags& flags) {
    before_command(c, flags);
  };
}

SimulationSession::~SimulationSession() { interp_.set_expression_context(nullptr); }

void SimulationSession::before_command(const Command& c, const CommandFlags& flags) {
  // A command that may change the physics makes the stored forces stale; the next run's
  // setup recomputes them. Output and control commands keep them, so `run N` twice or a
  // restart continues exactly.
  // After read_restart the script redefines pair style, fixes and groups: the stored forces
  // stay valid (a fix that was not in the file resets them in claim_restart_state).
  const std::string& name = c.name.text;
  const bool redefinition =
      name == "fix" || name == "pair_style" || name == "pair_coeff" || name == "group";
  if (!flags.keeps_forces && !(pending_restart_ && redefinition)) sim_.forces_current = false;
}

void SimulationSession::require_box(const Command& c) const {
  if (!sim_.box.defined)
    c.args.fail(
        c.name,
        fmt::format("{}: no simulation box yet; define one with create_box or read_data first",
                    c.name.text));
}

void SimulationSession::require_no_box(const Command& c) const {
  if (sim_.box.defined)
    c.args.fail(c.name,
                fmt::format("{} must come before the simulation box is defined", c.name.text));
}

void SimulationSession::register_commands() {
  using Handler = void (SimulationSession::*)(Command&);
  struct Row {
    const char* name;
    Handler handler;
    bool keeps_forces;
  };
  static const Row rows[] = {
      {"units", &SimulationSession::cmd_units, false},
      {"atom_style", &SimulationSession::cmd_atom_style, false},
      {"atom_modify", &SimulationSession::cmd_atom_modify, true},
      {"boundary", &SimulationSession::cmd_boundary, false},
      {"newton", &SimulationSession::cmd_newton, true},
      {"hard_particles", &SimulationSession::cmd_hard_particles, true},
      {"soft_particles", &SimulationSession::cmd_hard_particles, true},
      {"communicate", &SimulationSession::cmd_communicate, true},
      {"comm_modify", &SimulationSession::cmd_communicate, true},
      {"region", &SimulationSession::cmd_region, true},
      {"create_box", &SimulationSession::cmd_create_box, false},
      {"change_box", &SimulationSession::cmd_change_box, false},
      {"create_atoms", &SimulationSession::cmd_create_atoms, false},
      {"delete_atoms", &SimulationSession::cmd_delete_atoms, false},
      {"read_data", &SimulationSession::cmd_read_data, false},
      {"write_data", &SimulationSession::cmd_write_data, true},
      {"set", &SimulationSession::cmd_set, false},
      {"group", &SimulationSession::cmd_group, false},
      {"timestep", &SimulationSession::cmd_timestep, true},
      {"neighbor", &SimulationSession::cmd_neighbor, true},
      {"neigh_modify", &SimulationSession::cmd_neigh_modify, true},
      {"pair_style", &SimulationSession::cmd_pair_style, false},
      {"pair_coeff", &SimulationSession::cmd_pair_coeff, false},
      {"fix", &SimulationSession::cmd_fix, false},
      {"unfix", &SimulationSession::cmd_unfix, false},
      {"fix_modify", &SimulationSession::cmd_fix_modify, true},
      {"compute", &SimulationSession::cmd_compute, true},
      {"compute_modify", &SimulationSession::cmd_compute_modify, true},
      {"uncompute", &SimulationSession::cmd_uncompute, true},
      {"thermo", &SimulationSession::cmd_thermo, true},
      {"thermo_style", &SimulationSession::cmd_thermo_style, true},
      {"thermo_modify", &SimulationSession::cmd_thermo_modify, true},
      {"run", &SimulationSession::cmd_run, true},
      {"reset_timestep", &SimulationSession::cmd_reset_timestep, true},
      {"velocity", &SimulationSession::cmd_velocity, false},
      {"dump", &SimulationSession::cmd_dump, true},
      {"dump_modify", &SimulationSession::cmd_dump_modify, true},
      {"undump", &SimulationSession::cmd_undump, true},
      {"thermo_log", &SimulationSession::cmd_thermo_log, true},
      {"write_restart", &SimulationSession::cmd_write_restart, true},
      {"restart", &SimulationSession::cmd_restart, true},
      {"read_restart", &SimulationSession::cmd_read_restart, true},
  };
  // LIGGGHTS 3.8 commands servodem does not have yet.
  interp_.set_liggghts_only_commands({"bond_coeff", "bond_style", "delete_bonds", "dimension",
                                      "displace_atoms", "lattice", "mass", "min_modify",
                                      "min_style", "minimize", "read_dump", "replicate", "rerun",
                                      "run_style", "write_dump"});
  for (const Row& r : rows) {
    Handler h = r.handler;
    CommandFlags flags;
    flags.keeps_forces = r.keeps_forces;
    interp_.add_command(
        r.name, [this, h](Command& c) { (this->*h)(c); }, flags);
  }
  register_output();
}

}  // namespace servodem::interp
