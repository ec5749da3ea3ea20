#pragma once
// `fix ID group insert/stream seed S distributiontemplate D nparticles N | mass M
// particlerate R | massrate R [insert_every N] insertion_face MESH extrude_length L
// [vel constant vx vy vz] [omega constant wx wy wz] [overlapcheck yes|no] [all_in yes|no]
// [maxattempt n] [start step] [verbose yes|no]`: a steady stream of particles entering
// through a planar mesh face.
//
// Every N steps it places rate·N·dt particles (fractions carry over) in the prism swept by
// the face moving back against the velocity by `extrude_length` (measured along the face
// normal), so each particle crosses the face. Without insert_every, N is the number of steps the
// stream takes to cross that depth, floor(L / (v_n dt)), as LIGGGHTS chooses it. Difference from
// LIGGGHTS: the particles feel forces from the step they appear (LIGGGHTS moves them ballistically
// until they pass the face); keep the prism free of other particles.

#include <cstdint>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "fix/insertion.h"

namespace servodem::fix {

class MeshSurface;

/// The shared keywords (`every` 0 = from extrude_length, at init), the face and the feed.
struct InsertStreamParams : InsertionParams {
  std::string face_id;
  SourceSpan face_span;
  double extrude_length = 0;  ///< depth of the insertion prism along the face normal [m]
  FeedRate feed;              ///< total and rate
};

InsertStreamParams parse_insert_stream(FixArgs& a);

/// Samples the prism behind the face, area-weighted; inserts every period what the rate owes.
class InsertStream : public Insertion {
 public:
  InsertStream(std::string fix_id, std::uint32_t group_bit, InsertStreamParams p,
               std::int64_t step_now);

 private:
  void init_style(core::Simulation& sim) override;
  std::int64_t period() const override { return every_; }
  std::int64_t due(core::Simulation& sim) override {
    return feed_.due(sim.dt, every_, dist_->mean_mass(), progress_);
  }
  void sampling_bounds(Vec3& lo, Vec3& hi) const override;
  bool prepare(const DistributionEntry& e) override;
  bool sample(core::Simulation& sim, const DistributionEntry& e, Vec3& x) override;
  std::string shortfall_advice(double mass_added, double mass_wanted) const override;
  void write_style_state(core::StateWriter& out) const override { feed_.write(out); }
  void read_style_state(core::StateReader& in) override { feed_.read(in, id); }

  InsertStreamParams params_;
  FeedRate feed_;  // the feed with its carry (params_.feed as given)
  // The face: triangle corners, cumulative areas for area-weighted sampling, the unit normal
  // pointing along the velocity, and the sweep direction per unit normal depth.
  std::vector<Vec3> corners_;
  std::vector<double> cumulative_area_;
  Vec3 normal_, sweep_;
  double s_lo_ = 0, s_hi_ = 0;  // depth range of the current template's centres [m]
  std::int64_t every_ = 0;      // insertion period [steps], fixed at the first init
};

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a);

}  // namespace servodem::fix
