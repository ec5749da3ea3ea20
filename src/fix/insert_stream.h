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

/// The prism swept by a planar face moving back against the insertion velocity, `depth`
/// measured along the face normal; sampled area-weighted over the face.
class FacePrism final : public InsertionVolume {
 public:
  /// Reads the face's triangles at run start and returns |v·n| [m/s] for the velocity
  /// [m/s]; depth [m]. `me`, face_id and span name the caller and the face in errors.
  double init(const MeshSurface& face, const Vec3& velocity, double depth, const std::string& me,
              const std::string& face_id, const SourceSpan& span);
  void bounds(Vec3& lo, Vec3& hi) const override;
  /// Centres at depths r..depth-r with all_in, else 0..depth.
  bool prepare(double r, bool all_in) override;
  bool sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) override;

 private:
  // Triangle corners, cumulative areas for area-weighted sampling, and the sweep direction
  // per unit normal depth.
  std::vector<Vec3> corners_;
  std::vector<double> cumulative_area_;
  Vec3 sweep_;
  double depth_ = 0;            // [m]
  double s_lo_ = 0, s_hi_ = 0;  // depth range of the current template's centres [m]
};

/// The shared keywords (`every` 0 = from extrude_length, at init), the face and the feed.
struct InsertStreamParams : InsertionParams {
  static constexpr const char* style_name = "insert/stream";
  std::string face_id;
  SourceSpan face_span;
  double extrude_length = 0;  ///< depth of the insertion prism along the face normal [m]
  FeedRate feed;              ///< total and rate
};

InsertStreamParams parse_insert_stream(FixArgs& a);

/// Inserts into the face's prism, every period, what the feed rate owes.
class InsertStream : public InsertionStyle<InsertStreamParams> {
 public:
  using InsertionStyle::InsertionStyle;

 private:
  // Where: the prism; when: every period_ steps (fixed at the first init), what the feed owes.
  InsertionVolume& volume() override { return prism_; }
  void init_style(core::Simulation& sim) override;
  std::int64_t due(core::Simulation& sim) override {
    return feed_.due(sim.dt, period_, dist_->mean_mass(), progress_);
  }
  // The feed's carry follows the shared restart state.
  void write_style_state(core::StateWriter& out) const override { feed_.write(out); }
  void read_style_state(core::StateReader& in) override { feed_.read(in, id); }
  std::string shortfall_advice(double, double) const override;

  FeedRate feed_ = params_.feed;  // the feed with its carry
  FacePrism prism_;
};

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a);

}  // namespace servodem::fix
