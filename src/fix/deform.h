#pragma once
// `fix ID group deform N x|y|z STYLE ARGS … [remap x|v|none] [flip yes|no] [units box]`:
// every N steps, at the end of the step, the box sides follow a ramp from the box at the run
// start (LIGGGHTS 3.8 / LAMMPS rules), and with `remap x` the group's positions are mapped
// affinely into the new box. Meshes are not moved (LIGGGHTS moves atoms only).

#include <array>
#include <cstdint>
#include <string>

#include "fix/fix_args.h"

namespace servodem::fix {

enum class DeformStyle { none, final, delta, scale, vel, erate, trate, volume, wiggle, variable };
enum class DeformRemap { x, v, none };

/// How one box dimension changes.
struct DeformDim {
  DeformStyle style = DeformStyle::none;
  /// final: lo, hi [m]; delta: dlo, dhi [m]; scale: factor [-]; vel: V [m/s] in `a`;
  /// erate, trate: R [1/s] in `a`; wiggle: amplitude A [m], period Tp [s].
  double a = 0, b = 0;
  std::string length_variable, rate_variable;  ///< variable: length change [m], its rate [m/s]
  SourceSpan span;                             ///< the dimension word
  /// volume: the dimensions it follows (LAMMPS' substyles: one from one, one from two, two
  /// from one); -1 where unused.
  int fixed = -1, dynamic1 = -1, dynamic2 = -1;
  enum class VolumeKind { one_from_one, one_from_two, two_from_one } volume_kind{};
};

struct DeformParams {
  long long every = 1;  ///< N [steps]
  std::array<DeformDim, 3> dims;
  DeformRemap remap = DeformRemap::x;
  bool flip = true;  ///< accepted; an orthogonal box never flips
};

DeformParams parse_deform(FixArgs& a, const core::Box& box);

/// The ramp of one run: the box it starts from and where the ramped styles end.
struct DeformRamp {
  Vec3 lo_start, hi_start;          ///< [m]
  double vol_start = 0;             ///< [m^3]
  Vec3 lo_stop, hi_stop;            ///< [m] (final, delta, scale, vel, erate, trate, wiggle)
  std::int64_t begin = 0, end = 0;  ///< the steps the ramp runs between
  double dt = 0;                    ///< [s]
};

/// Sets the stop values from the start box (LAMMPS' FixDeform::init). Throws a setup error
/// for an erate that shrinks a side below zero.
void plan_deform(const DeformParams& p, DeformRamp& ramp);

/// The box at `step`: `lo`, `hi` hold the current box on entry (kept for unset dimensions)
/// and the target on return. `length_change` [m] are the variable style's values.
void deform_targets(const DeformParams& p, const DeformRamp& ramp, std::int64_t step,
                    const std::array<double, 3>& length_change, Vec3& lo, Vec3& hi);

class Deform : public core::Fix {
 public:
  Deform(std::string fix_id, std::uint32_t group_bit, DeformParams params, const core::Box& box);
  unsigned stages() const override { return core::stage_end_of_step; }
  void init(core::Simulation& sim) override;
  void end_of_step(core::Simulation& sim) override;

  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  const DeformParams& params() const { return params_; }
  const DeformRamp& ramp() const { return ramp_; }

 private:
  DeformParams params_;
  DeformRamp ramp_;
  // The box when the fix was defined: the start of runs with `run … start S` after the first.
  Vec3 lo_initial_, hi_initial_;
  double vol_initial_ = 0;
  bool planned_ = false;  // a run has set ramp_
  // A ramp read from a restart file: the next run goes on with it while it is unfinished.
  bool restored_ = false;
  DeformRamp restored_ramp_;
};

std::unique_ptr<core::Fix> make_deform(FixArgs& a);

}  // namespace servodem::fix
