#pragma once
// `fix ID group wall/gran <model words> primitive type T xplane|…|zcylinder …` and
// `… mesh n_meshes N meshes ID…`: granular walls with the same contact laws as pairs.
//
// Candidates (particles near a primitive wall, particle–triangle pairs near a mesh) are
// rebuilt with the neighbour lists; contact history sits in a ContactTable aligned with
// them, keyed by (particle, triangle id), so it survives rebuilds, sorting and restarts.

#include <string>
#include <vector>

#include "contact/materials.h"
#include "contact/model.h"
#include "fix/fix_args.h"
#include "fix/mesh_surface.h"
#include "mesh/sphere_triangle.h"

namespace servodem::fix {

enum class PrimitiveKind { xplane, yplane, zplane, xcylinder, ycylinder, zcylinder };

struct WallGranParams {
  contact::ModelSettings settings;
  bool is_mesh = false;
  // primitive
  PrimitiveKind primitive = PrimitiveKind::zplane;
  int type = 0;
  double position = 0;        ///< plane coordinate [m]
  double radius = 0;          ///< cylinder radius [m]
  double centre[2] = {0, 0};  ///< cylinder axis position in the other two coordinates [m]
  int shear_dim = -1;         ///< `shear x|y|z v`: the wall slides along this axis
  double shear_velocity = 0;  ///< [m/s]
  // mesh
  std::vector<std::string> mesh_ids;
  std::vector<SourceSpan> mesh_spans;
  std::vector<script::Word> legacy_words;  ///< soft_/hard_particles on the line (deprecated)
};

WallGranParams parse_wall_gran(FixArgs& a);

class WallGran : public core::Fix {
 public:
  WallGran(FixArgs& a, WallGranParams params);
  unsigned stages() const override { return core::stage_post_force; }
  void init(core::Simulation& sim) override;
  void post_force(core::Simulation& sim) override { compute(sim, true); }
  void setup_force(core::Simulation& sim) override { compute(sim, false); }
  void after_rebuild(core::Simulation& sim, const core::IndexRemap& remap) override;
  std::size_t memory_bytes() const override { return table_.memory_bytes(); }
  bool is_mesh_wall() const override { return params_.is_mesh; }
  int wall_history_size() const override { return params_.settings.history_size(); }
  /// Mesh walls: every kept contact evaluated again now, as the force pass selects them.
  void report_wall_contacts(core::Simulation& sim, const core::WallContactVisitor& visit) override;
  bool walls_face(int dim, bool high, const Vec3& x, double mid) const override;

  /// Restart: the live contact history keyed by particle id and (mesh, triangle id), plus the
  /// mesh list with triangle counts so a redefinition with another mesh is caught.
  bool has_restart_state() const override { return true; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  const WallGranParams& params() const { return params_; }
  const core::ContactTable& contacts() const { return table_; }
  core::ContactTable& contacts() { return table_; }
  const std::vector<MeshSurface*>& meshes() const { return meshes_; }
  /// Global triangle index = mesh offset + triangle id (partners in the contact table).
  int mesh_offset(std::size_t m) const { return mesh_offsets_[m]; }
  /// Number of touching contacts in the last force pass.
  std::int64_t touching() const { return touching_; }

 private:
  void compute(core::Simulation& sim, bool update_history);
  /// compute() for a primitive wall (wall_gran_primitive.cpp).
  void compute_primitive(core::Simulation& sim, bool update_history);
  void build_primitive_candidates(core::Simulation& sim, core::ContactTable& out) const;
  void build_mesh_candidates(core::Simulation& sim, core::ContactTable& out);
  /// The primitive wall's force pass; Axis 0..2: a plane normal to that axis, -1: a cylinder.
  template <class Law, int Axis>
  void primitive_forces(core::Simulation& sim, bool update_history);
  template <class Law>
  void mesh_forces(core::Simulation& sim, bool update_history);
  /// The mesh contact pass: selects the touching contacts and hands each to `sink`;
  /// `Report`: an output pass, which leaves the wall's counters alone.
  template <class Law, bool Report, class Sink>
  void mesh_contacts(core::Simulation& sim, bool update_history, Sink&& sink);
  /// Signed distance data of a particle to the primitive: fills n (into the particle) and
  /// returns the centre-to-wall distance [m].
  double primitive_distance(const Vec3& x, Vec3& n) const;
  /// Stops the run for particle i, whose centre crossed the wall surface this step (it passed
  /// through); dist [m] from the surface now, vn [m/s] its normal speed, tri the triangle
  /// (-1: a primitive).
  [[noreturn]] void stop_at_crossing(const core::Simulation& sim, std::uint32_t i, double dist,
                                     double vn, int tri) const;
  /// Stops the run for particle i, whose contact (stiffness kn [N/m], overlap [m], normal
  /// speed vn [m/s]) is beyond velocity Verlet's stability limit.
  [[noreturn]] void stop_at_unstable(const core::Simulation& sim, std::uint32_t i, double kn,
                                     double overlap, double vn, int tri) const;

  /// One particle–triangle candidate of a row in the mesh contact pass.
  struct MeshCandidate {
    mesh::TriangleContact c;
    int mesh_index;
    int tri;
    bool touching;
    bool keep;
  };

  WallGranParams params_;
  std::vector<MeshCandidate> row_;  // scratch of mesh_contacts()
  contact::MaterialTable materials_;
  core::ContactTable table_, previous_;
  std::vector<MeshSurface*> meshes_;
  std::vector<int> mesh_offsets_;
  std::int64_t touching_ = 0;
  const core::Simulation* sim_ = nullptr;  // particle ids and mesh fixes for restarts
};

std::unique_ptr<core::Fix> make_wall_gran(FixArgs& a);

}  // namespace servodem::fix
