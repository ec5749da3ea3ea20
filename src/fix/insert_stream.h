#pragma once
// `fix ID group insert/stream seed S distributiontemplate D nparticles N | mass M
// particlerate R | massrate R [insert_every N] [vel constant vx vy vz]
// [omega constant wx wy wz] [overlapcheck yes|no] [all_in yes|no] [maxattempt n] [start step]
// [verbose yes|no] insertion_face MESH extrude_length L`: a steady stream of particles entering
// through a planar mesh face (seed first, the shared keywords before insertion_face, as
// LIGGGHTS reads them). all_in keeps the centres r inside the face's rim.
//
// Every N steps it places rate·N·dt particles (fractions carry over) in the right prism behind
// the face, depths r..L+r along its normal (r..L-r without overlapcheck). Without insert_every,
// N is the number of steps the stream takes to cross that depth, floor(L / (v_n dt)), as
// LIGGGHTS chooses it. As in LIGGGHTS, a new particle is carried through the prism at the
// normal component v_n of `vel` (no gravity, no contact forces on it, no spin) and released
// with the full `vel` and `omega` at the step it reaches the face; the particles in flight are
// part of the restart state.

#include <cstdint>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "fix/insertion.h"

namespace servodem::fix {

class MeshSurface;

/// The right prism behind a planar face (against the insertion velocity), `depth` deep along
/// the face normal; sampled area-weighted over the face.
class FacePrism final : public InsertionVolume {
 public:
  /// Reads the face's triangles at run start and returns |v·n| [m/s] for the velocity
  /// [m/s]; depth [m]. `me`, face_id and span name the caller and the face in errors.
  double init(const MeshSurface& face, const Vec3& velocity, double depth, const std::string& me,
              const std::string& face_id, const SourceSpan& span);
  /// Whether new particles are checked for overlaps: then centres go r..depth+r deep, else
  /// r..depth-r (LIGGGHTS' ranges).
  void set_overlapcheck(bool on) { overlapcheck_ = on; }
  /// The largest radius inserted [m] (the prism's bounds reach that far past its depth).
  void set_max_radius(double r) { r_max_ = r; }
  void bounds(Vec3& lo, Vec3& hi) const override;
  bool prepare(double r, bool all_in) override;
  /// How far x lies behind the face along its normal [m].
  double depth_of(const Vec3& x) const { return dot(x - corners_.front(), back_); }
  /// The unit normal pointing through the face in the direction of the stream.
  Vec3 forward() const { return -1.0 * back_; }
  /// With all_in, only points of the face at least r from its rim (LIGGGHTS' "within").
  bool sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) override;

 private:
  // Triangle corners, cumulative areas for area-weighted sampling, and the unit normal
  // pointing back into the prism.
  Vec3 face_point(RandomPark& rng) const;
  bool within(const Vec3& q, double r) const;  // q at least r from the rim

  std::vector<Vec3> corners_;
  std::vector<Vec3> rim_;  // boundary edges, two ends each
  std::vector<double> cumulative_area_;
  Vec3 back_;
  double depth_ = 0;  // [m]
  bool overlapcheck_ = true;
  double r_max_ = 0;            // [m]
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

/// A particle carried through the prism: released at step `release` [step].
struct StreamFlight {
  core::ParticleId id = 0;
  Vec3 x0;                   ///< position at `start` [m]
  std::int64_t start = 0;    ///< insertion step
  std::int64_t release = 0;  ///< step it reaches the face
};

/// Inserts into the face's prism, every period, what the feed rate owes, and carries the new
/// particles to the face.
class InsertStream : public InsertionStyle<InsertStreamParams> {
 public:
  using InsertionStyle::InsertionStyle;
  unsigned stages() const override { return core::stage_pre_exchange | core::stage_end_of_step; }
  /// Puts the particles in flight where the stream has carried them, at v_n, without spin or
  /// force; releases those reaching the face with `vel` and `omega`.
  void end_of_step(core::Simulation& sim) override;
  const std::vector<StreamFlight>& in_flight() const { return flights_; }
  /// Flights follow their particles' new ids; a removed particle's flight ends.
  void ids_renumbered(const std::function<std::int64_t(std::int64_t)>& new_id) override;

 private:
  // Where: the prism; when: every period_ steps (fixed at the first init), what the feed owes.
  InsertionVolume& volume() override { return prism_; }
  void init_style(core::Simulation& sim) override;
  std::int64_t due(core::Simulation& sim) override {
    return feed_.due(sim.dt, period_, dist_->mean_mass(), progress_);
  }
  void on_placed(core::Simulation& sim, std::size_t i) override;
  void shift_steps(core::Simulation& sim, std::int64_t delta) override;
  // The feed's carry, then (version 2) the particles in flight.
  void write_style_state(core::StateWriter& out) const override;
  void read_style_state(core::StateReader& in, int version) override;
  std::string start_report(const core::Simulation& sim) const override {
    return feed_.start_report(id, period_, sim.dt, dist_->mean_mass());
  }
  std::string shortfall_advice(double, double) const override;

  FeedRate feed_ = params_.feed;  // the feed with its carry
  FacePrism prism_;
  Vec3 v_normal_;                      // the carrying velocity [m/s]
  std::vector<StreamFlight> flights_;  // the particles not yet released
};

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a);

}  // namespace servodem::fix
