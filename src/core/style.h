#pragma once
// Base classes for what scripts create: fixes, computes and the pair style. The run loop
// calls each fix only at the stages it declares, so a scene pays only for what it uses.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/contact_report.h"
#include "core/contact_table.h"
#include "core/state_io.h"
#include "util/source.h"
#include "util/vec3.h"

namespace servodem::core {

class Simulation;

/// Stages of one time step, in the order the run loop calls them.
enum Stage : unsigned {
  stage_initial_integrate = 1u << 0,  ///< first half kick, drift, mesh motion
  stage_pre_exchange = 1u << 1,       ///< insertion (may add particles)
  stage_pre_force = 1u << 2,          ///< zero per-step accumulators (mesh stress)
  stage_post_force = 1u << 3,         ///< walls, gravity
  stage_final_integrate = 1u << 4,    ///< second half kick, controllers
  stage_end_of_step = 1u << 5,        ///< checks, prints
};

class Fix {
 public:
  Fix(std::string fix_id, std::string fix_style, std::uint32_t group_bit)
      : id(std::move(fix_id)), style(std::move(fix_style)), groupbit(group_bit) {}
  virtual ~Fix() = default;

  virtual unsigned stages() const { return 0; }
  /// Run start: validate against the whole simulation, cache what the steps need.
  virtual void init(Simulation&) {}
  /// Run start, after the neighbour build and the setup forces.
  virtual void setup(Simulation&) {}
  virtual void initial_integrate(Simulation&) {}
  /// Returns true when it changed the particle set (a rebuild is needed).
  virtual bool pre_exchange(Simulation&) { return false; }
  virtual void pre_force(Simulation&) {}
  virtual void post_force(Simulation&) {}
  virtual void final_integrate(Simulation&) {}
  virtual void end_of_step(Simulation&) {}
  /// After the last step of each run (also one stopped early), before the run summary; its
  /// warnings go through Simulation::warn, so they follow the thermo block.
  virtual void run_end(Simulation&) {}
  /// Whether the fix needs a neighbour rebuild now (a mesh that moved beyond half the skin).
  virtual bool needs_rebuild(const Simulation&) const { return false; }
  /// After a neighbour rebuild; `remap` tells how local indices changed since the last one.
  virtual void after_rebuild(Simulation&, const IndexRemap&) {}
  /// After delete_atoms' `compress yes` renumbered the particles: `new_id(old id)` is the
  /// survivor's new id, 0 for a removed particle. Fixes that hold particles by id follow.
  virtual void ids_renumbered(const std::function<std::int64_t(std::int64_t)>& /*new_id*/) {}
  /// Setup-force pass at run start (walls compute their forces without history update).
  virtual void setup_force(Simulation&) {}
  /// Extent of geometry the fix owns (mesh nodes) for shrink-wrapped boxes [m].
  virtual bool bounds(Vec3& /*lo*/, Vec3& /*hi*/) const { return false; }

  // Output: global scalar / vector (1-based index in scripts, 0-based here).
  virtual bool has_scalar() const { return false; }
  virtual double scalar(Simulation&) { return 0.0; }
  virtual int vector_size() const { return 0; }
  virtual double vector(Simulation&, int) { return 0.0; }
  /// Per-particle output (f_ID, f_ID[i] in dumps and atom formulas): number of columns.
  virtual int peratom_columns() const { return 0; }
  /// Fills one per-particle column (0-based), indexed by local particle index.
  virtual void peratom(Simulation&, int /*column*/, std::vector<double>& /*out*/) {}
  /// Whether `thermo_modify norm yes` divides the vector by the atom count (LIGGGHTS: yes for
  /// extensive values).
  virtual bool vector_extensive() const { return false; }
  /// Whether vector element `i` (0-based) is servodem's own, which LIGGGHTS 3.8 rejects (the
  /// servo's f_ID[13..16]): the reference's resolver prints Console::extension_note for it.
  virtual bool is_extension_column(int /*i*/) const { return false; }
  /// Why the vector is shorter than a script asked ("" if nothing to add): appended to the
  /// "accessed out of range" error (a plain mesh/surface: "use mesh/surface/stress").
  virtual std::string vector_hint() const { return {}; }

  // Restart: each fix with state writes one section keyed by (id, style).
  virtual bool has_restart_state() const { return false; }
  virtual int restart_version() const { return 1; }
  virtual void write_restart(StateWriter&) const {}
  virtual void read_restart(StateReader&, int /*version*/) {}

  /// Moving geometry: positions at the last neighbour build [m], from which the half-skin
  /// rebuild trigger measures (nullptr: none). Restart files carry them, so a continued run
  /// rebuilds on the steps the uninterrupted run does.
  /// Mesh fixes: their triangle count and the bytes of their per-triangle arrays (the run
  /// summary's "Mesh memory" line).
  virtual std::int64_t mesh_triangles() const { return 0; }
  virtual std::size_t mesh_memory_bytes() const { return 0; }
  virtual const std::vector<Vec3>* build_reference() const { return nullptr; }
  virtual void set_build_reference(std::vector<Vec3> /*positions*/) {}

  virtual std::size_t memory_bytes() const { return 0; }
  /// The global output is valid on multiples of this step count only (fix ave/time's Nfreq):
  /// thermo and variables must ask for it then.
  virtual std::int64_t global_freq() const { return 1; }

  /// A granular wall on meshes (compute wall/gran/local reports the last one defined).
  virtual bool is_mesh_wall() const { return false; }
  /// Doubles of contact history per wall contact.
  virtual int wall_history_size() const { return 0; }
  /// Evaluates every touching wall contact now (see core/contact_report.h), in table order.
  virtual void report_wall_contacts(Simulation&, const WallContactVisitor&) {}
  /// Whether one of this fix's walls closes the box's face normal to axis `dim` (0..2) on the
  /// `high` or low side at the place `x` [m]: a plane normal to the axis on that side of `mid`
  /// (the box's middle along it [m]), a cylinder around another axis, a mesh covering x
  /// sideways and reaching that side. The lost-particle warning tells a missing wall from a
  /// wall passed through.
  virtual bool walls_face(int /*dim*/, bool /*high*/, const Vec3& /*x*/, double /*mid*/) const {
    return false;
  }
  /// Whether this fix creates particles without checking overlaps (`overlapcheck no`).
  virtual bool inserts_unchecked() const { return false; }

  std::string id;
  std::string style;
  std::uint32_t groupbit;
  SourceSpan defined_at;
  /// `fix_modify ID energy yes`: compute pe adds this fix's scalar (gravity: its potential
  /// energy [J]), as LIGGGHTS' thermo_energy.
  bool thermo_energy = false;
};

class Compute {
 public:
  Compute(std::string compute_id, std::string compute_style, std::uint32_t group_bit)
      : id(std::move(compute_id)), style(std::move(compute_style)), groupbit(group_bit) {}
  virtual ~Compute() = default;
  virtual void init(Simulation&) {}
  virtual bool has_scalar() const { return false; }
  virtual double scalar(Simulation&) { return 0.0; }
  virtual int vector_size() const { return 0; }
  virtual double vector(Simulation&, int) { return 0.0; }
  virtual bool extensive() const { return false; }
  /// Per-particle output: number of columns (0 = none; 1 = a per-atom vector).
  virtual int peratom_columns() const { return 0; }
  /// Fills one per-particle column (0-based) indexed by local particle index.
  virtual void peratom(Simulation&, int /*column*/, std::vector<double>& /*out*/) {}
  /// Local output (one row per contact): number of columns (0 = none).
  virtual int local_columns() const { return 0; }
  /// Evaluates the rows of the current step (once per step, whoever asks) and returns them
  /// row-major, local_columns() values per row.
  virtual const std::vector<double>& local_rows(Simulation&) {
    static const std::vector<double> none;
    return none;
  }
  /// Whether the pair pass must tally the per-particle virial (Simulation::pair_virial).
  virtual bool needs_pair_virial() const { return false; }

  std::string id;
  std::string style;
  std::uint32_t groupbit;
  SourceSpan defined_at;
};

class PairStyle {
 public:
  virtual ~PairStyle() = default;
  /// Doubles of contact history per pair (0 for a frictionless scene).
  virtual int history_size() const = 0;
  /// Interaction reach factor (contact_distance_factor for cohesion) [-].
  virtual double reach_factor() const { return 1.0; }
  virtual void init(Simulation&) = 0;
  /// Adds pair forces and torques; `update_history` is false in setup passes.
  virtual void compute(Simulation&, bool update_history) = 0;
  virtual bool has_restart_state() const { return false; }
  /// Evaluates every touching pair now (see core/contact_report.h), in pair-list order; false
  /// if the style cannot.
  virtual bool report_contacts(Simulation&, const PairContactVisitor&) { return false; }
  std::string style = "gran";
  SourceSpan defined_at;
};

}  // namespace servodem::core
