#pragma once
// `fix ID group check/timestep/gran N fraction_rayleigh fraction_hertz [warn yes|no]
// [error yes|no] [vmax v]`: every N steps, compares the time step with the Rayleigh time
// and the Hertz contact time of the particles (LIGGGHTS 3.8 §6.7), and the distance
// particles travel per step with the skin and the smallest radius.
//
// Also the one line every run prints at its start (report_timestep_at_run_start).

#include <string>

#include "fix/fix_args.h"

namespace servodem::fix {

/// The time scales of the particles in `groupbit` as LIGGGHTS estimates them.
struct TimestepEstimate {
  bool have_particles = false;
  bool have_materials = false;  ///< youngsModulus and poissonsRatio are defined per type
  double rayleigh = 0;          ///< min π r sqrt(ρ/G)/(0.1631 ν + 0.8766) [s]
  double hertz = 0;       ///< min 2.87 (m²/(R Y*² v_rel))^(1/5), R = r/2; 0 when v_rel = 0 [s]
  double v_rel = 0;       ///< max(2 v_max, v_max + v_mesh, vmax floor) [m/s]
  double v_particle = 0;  ///< fastest particle [m/s]
  double v_mesh = 0;      ///< fastest mesh node [m/s]
  double r_min = 0;       ///< smallest radius [m]
};

/// Computes the estimate over the particles of `groupbit` (1 = all); `vmax_floor` [m/s] is a
/// lower bound for the relative speed (the `vmax` keyword).
TimestepEstimate estimate_timestep(const core::Simulation& sim, std::uint32_t groupbit = 1u,
                                   double vmax_floor = 0.0);

/// The run-start line: "Time step: dt = … s is … % of the Rayleigh time (… s) and … % of the
/// Hertz time (… s at a relative speed of … m/s)", with a warning above 20 % of the Rayleigh
/// time or 10 % of the Hertz time. Prints nothing without particles or materials. The lead
/// calls this from the run setup (before the thermo header).
void report_timestep_at_run_start(core::Simulation& sim);

/// The line itself (exposed for tests); empty when there is nothing to say.
std::string timestep_report_line(const core::Simulation& sim, const TimestepEstimate& e);

struct CheckTimestepParams {
  std::int64_t every = 1;
  double fraction_rayleigh = 0.2;  ///< [-]
  double fraction_hertz = 0.1;     ///< [-]
  bool warn = true;
  bool error = false;
  double vmax = 0;  ///< lower bound of the relative speed [m/s]
};

CheckTimestepParams parse_check_timestep_gran(FixArgs& a);

class CheckTimestepGran : public core::Fix {
 public:
  CheckTimestepGran(std::string fix_id, std::uint32_t group_bit, CheckTimestepParams p);
  unsigned stages() const override { return core::stage_end_of_step; }
  void init(core::Simulation& sim) override;
  void setup(core::Simulation& sim) override { check(sim); }
  void end_of_step(core::Simulation& sim) override {
    if (sim.step % params_.every == 0) check(sim);
  }
  /// [0] dt / Rayleigh time, [1] dt / Hertz time, [2] v_rel·dt / skin [-].
  int vector_size() const override { return 3; }
  double vector(core::Simulation&, int i) override { return fractions_[i]; }

 private:
  void check(core::Simulation& sim);
  CheckTimestepParams params_;
  double fractions_[3] = {0, 0, 0};
};

std::unique_ptr<core::Fix> make_check_timestep_gran(FixArgs& a);

}  // namespace servodem::fix
