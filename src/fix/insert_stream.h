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
#include "fix/insert_pack.h"

namespace servodem::fix {

class MeshSurface;

struct InsertStreamParams {
  std::int64_t seed = 0;
  std::string distribution_id;
  SourceSpan distribution_span;
  std::string face_id;
  SourceSpan face_span;
  double extrude_length = 0;  ///< depth of the insertion prism along the face normal [m]
  bool by_mass = false;       ///< total and rate given as mass (mass, massrate)
  double total = -1;          ///< particles [-] or mass [kg]; < 0: not given
  double rate = -1;           ///< particles/s or kg/s; < 0: not given
  std::int64_t every = 0;     ///< insertion period [steps]; 0 = from extrude_length (at init)
  std::int64_t start = -1;    ///< first insertion step; -1 = next step
  bool overlapcheck = true;
  bool all_in = false;  ///< keep particles inside the prism depth (r ≤ s ≤ L − r)
  int maxattempt = 50;
  Vec3 velocity;  ///< [m/s]
  Vec3 omega;     ///< [rad/s]
  bool verbose = false;
};

InsertStreamParams parse_insert_stream(FixArgs& a);

class InsertStream : public core::Fix {
 public:
  InsertStream(std::string fix_id, std::uint32_t group_bit, InsertStreamParams p,
               std::int64_t step_now);
  unsigned stages() const override { return core::stage_pre_exchange; }
  void init(core::Simulation& sim) override;
  bool pre_exchange(core::Simulation& sim) override;
  /// [0] particles inserted so far, [1] their mass [kg].
  int vector_size() const override { return 2; }
  double vector(core::Simulation&, int i) override {
    return i == 0 ? static_cast<double>(progress_.inserted) : progress_.mass_inserted;
  }
  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;
  /// One insertion now; returns the number of particles added.
  std::int64_t insert(core::Simulation& sim);
  std::int64_t inserted() const { return progress_.inserted; }

 private:
  InsertStreamParams params_;
  ParticleDistributionDiscrete* dist_ = nullptr;
  // The face: triangle corners, cumulative areas for area-weighted sampling, the unit normal
  // pointing along the velocity, and the sweep direction per unit normal depth.
  std::vector<Vec3> corners_;
  std::vector<double> cumulative_area_;
  Vec3 normal_, sweep_;
  RandomPark rng_;
  InsertionProgress progress_;
  double carry_ = 0;        // fraction of a particle (or mass) owed from earlier insertions
  std::int64_t every_ = 0;  // insertion period [steps], fixed at the first init
};

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a);

}  // namespace servodem::fix
