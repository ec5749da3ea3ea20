#pragma once
// `fix ID group massflow/mesh mesh MESH vec_side x y z [count once|multiple]
// [point_at_outlet x y z [inside_out]] [file|append F] [writeTime] [screen no]`: the mass and
// the number of particles that cross a mesh face from its inner to its outer side, as
// LIGGGHTS 3.8 counts them. Global vector (f_ID[1..6]): mass crossed [kg], particles crossed,
// mass rate [kg/s] and particle rate [1/s] since the previous output, deleted mass [kg] and
// deleted particles (0: `delete_atoms` is not in servodem yet).

#include <cstdint>
#include <optional>
#include <unordered_map>

#include "fix/fix_args.h"
#include "util/output_file.h"

namespace servodem::fix {

class MeshSurface;

struct MassflowMeshParams {
  std::string mesh_id;  ///< the fix mesh/surface whose triangles are the face
  SourceSpan mesh_at;
  Vec3 side;                ///< vec_side: points to the outer side [-]; zero when not given
  bool once = false;        ///< count once: a particle counts at its first crossing only
  bool point_mode = false;  ///< point_at_outlet given
  Vec3 outlet_point;        ///< point_at_outlet [m]
  bool inside_out = false;  ///< flips the point_at_outlet direction
  std::string file;         ///< `file`/`append`: one line per counted particle
  SourceSpan file_at;
  bool append = false;
  bool write_time = false;  ///< `writeTime`: the time [s] in each file line
};

MassflowMeshParams parse_massflow_mesh(FixArgs& a);

class MassflowMesh : public core::Fix {
 public:
  MassflowMesh(std::string fix_id, std::uint32_t group_bit, MassflowMeshParams params);
  // LIGGGHTS counts after the drift, before particles are exchanged: the first stage
  // after the drift here.
  unsigned stages() const override { return core::stage_pre_exchange; }
  void init(core::Simulation& sim) override;
  bool pre_exchange(core::Simulation& sim) override;
  int vector_size() const override { return 6; }
  double vector(core::Simulation& sim, int i) override;
  /// LIGGGHTS 3.8 does not divide these by the atom count with `thermo_modify norm yes`.
  bool vector_extensive() const override { return false; }

  /// Restart: the totals, the rate window and each tracked particle's side, so a continued
  /// run counts as the uninterrupted one.
  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;
  std::size_t memory_bytes() const override;

  double mass() const { return mass_; }          ///< crossed so far [kg]
  std::int64_t count() const { return count_; }  ///< particles crossed so far

 private:
  // Where a particle was at its last look: LIGGGHTS' per-particle counter values.
  enum Side : std::int8_t { inner = 0, outer = 1, counted = 2 };
  void count_particle(core::Simulation& sim, std::size_t i);

  MassflowMeshParams params_;
  MeshSurface* mesh_ = nullptr;
  Vec3 ref_point_;                                   ///< corner 0 of triangle 0 [m]
  Vec3 normal_;                                      ///< triangle 0's normal turned to vec_side [-]
  std::unordered_map<core::ParticleId, Side> side_;  ///< tracked particles only
  double mass_ = 0;
  std::int64_t count_ = 0;
  // Rates: what had crossed when the previous output window closed, and its length [s].
  double mass_last_ = 0, count_last_ = 0;
  double window_ = 0, window_shown_ = 0;
  bool window_open_ = true;
  std::optional<OutputFile> file_;
};

std::unique_ptr<core::Fix> make_massflow_mesh(FixArgs& a);

}  // namespace servodem::fix
