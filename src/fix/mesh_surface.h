#pragma once
// `fix ID group mesh/surface file F type T …` (and /planar, /stress): a triangle-mesh wall
// surface. The geometry lives here; `fix wall/gran … mesh` computes the contacts and, when
// stress is on, adds the wall force and torque to this fix's accumulators.

#include <functional>
#include <string>
#include <vector>

#include "fix/fix_args.h"
#include "mesh/tri_mesh.h"

namespace servodem::fix {

struct MeshTransform {
  enum class Kind { scale, move, rotate } kind;
  double factor = 1.0;   ///< scale [-]
  Vec3 vector;           ///< move [m] or rotation axis [-]
  double angle_deg = 0;  ///< rotate [deg]
};

/// The mesh part of the fix line (LIGGGHTS' pre-mesh, transform and surface keywords).
struct MeshParams {
  std::string file;
  SourceSpan file_span;
  int type = 0;  ///< material type of the wall, 1..ntypes
  SourceSpan type_span;
  bool verbose = false;
  double precision = 1e-8;  ///< node merging distance [m]
  bool heal = false;
  std::vector<MeshTransform> transforms;  ///< applied in the order written
  bool has_surface_vel = false;
  Vec3 surface_vel;  ///< conveyor velocity of the surface [m/s]
  bool has_surface_ang_vel = false;
  Vec3 surface_origin, surface_axis;  ///< turntable origin [m] and unit axis [-]
  double surface_omega = 0;           ///< turntable angular speed [rad/s]
  double curvature_deg = -1;          ///< coplanarity angle [deg]; < 0: LIGGGHTS' default
  bool curvature_tolerant = false;
  bool planar = false;  ///< mesh/surface/planar: the mesh must be flat
};

/// The stress part (`stress on|off`, `reference_point x y z`).
struct StressParams {
  bool stress = false;
  bool has_reference_point = false;
  Vec3 reference_point;  ///< torque reference [m]
};

/// Consumes one mesh keyword with its values; false if the next word is not one.
bool parse_mesh_keyword(script::ArgReader& args, MeshParams& p);
/// Consumes one stress keyword with its values; false if the next word is not one.
bool parse_stress_keyword(script::ArgReader& args, StressParams& p);
const std::vector<std::string>& mesh_keyword_names();
const std::vector<std::string>& stress_keyword_names();
/// Checks the mesh part once the line is read (file and type given).
void check_mesh_params(const FixArgs& a, const MeshParams& p, const script::Word& style_word);

class MeshSurface : public core::Fix {
 public:
  MeshSurface(FixArgs& a, MeshParams mesh_params, StressParams stress_params, std::string style);

  unsigned stages() const override { return stress_.stress ? core::stage_pre_force : 0u; }
  void init(core::Simulation& sim) override;
  void pre_force(core::Simulation&) override { clear_accumulators(); }
  bool needs_rebuild(const core::Simulation& sim) const override;
  bool bounds(Vec3& lo, Vec3& hi) const override;
  int vector_size() const override { return stress_.stress ? 9 : 0; }
  double vector(core::Simulation& sim, int i) override;
  bool vector_extensive() const override { return true; }
  std::string vector_hint() const override;

  /// Restart (stress meshes): the last force pass's accumulators, which the thermo row of the
  /// first step after a restart prints, and the triangle count to catch another mesh file.
  bool has_restart_state() const override { return stress_.stress; }
  void write_restart(core::StateWriter& out) const override;
  void read_restart(core::StateReader& in, int version) override;

  mesh::TriMesh& mesh() { return mesh_; }
  const mesh::TriMesh& mesh() const { return mesh_; }
  int type() const { return params_.type; }
  bool stress_enabled() const { return stress_.stress; }
  const MeshParams& params() const { return params_; }

  /// Adds one particle–triangle contact: `force_on_particle` [N] at `contact_point` [m];
  /// the wall feels the opposite. kn [N/m] and gamma_n [kg/s] feed the servo's estimates,
  /// weighted by how much the servo's motion compresses the contact (see set_motion_projection).
  void add_contact(int tri, const Vec3& force_on_particle, const Vec3& contact_point, double kn,
                   double gamma_n) {
    const Vec3 on_wall = -force_on_particle;
    total_force_ += on_wall;
    total_torque_ += cross(contact_point - reference_point_, on_wall);
    if (!triangle_force_.empty()) {
      triangle_force_[static_cast<std::size_t>(tri)] += on_wall;
      if (track_forced_) forced_.push_back(tri);  // cleared next step, this entry alone
    }
    double weight = 1.0;
    if (projection_ != MotionProjection::none) {
      // Overlap change per unit of servo motion: n·a (translation) or n·(a × r) (rotation);
      // the face normal stands for the contact normal (exact for face contacts).
      const Vec3& n = mesh_.face(tri).normal;
      const double c = projection_ == MotionProjection::translation
                           ? dot(n, projection_axis_)
                           : dot(n, cross(projection_axis_, contact_point - projection_centre_));
      weight = c * c;
    }
    stiffness_sum_ += kn * weight;
    damping_sum_ += gamma_n * weight;
    ++contacts_;
  }
  /// How the stiffness and damping sums are weighted: none (Σ kn [N/m]), translation along
  /// unit `axis` (Σ kn (n·a)² [N/m]) or rotation about `axis` through `centre` [m]
  /// (Σ kn (n·(a × r))² [N m/rad]): the servo's view of the bed.
  enum class MotionProjection { none, translation, rotation };
  void set_motion_projection(MotionProjection p, const Vec3& axis, const Vec3& centre) {
    projection_ = p;
    projection_axis_ = axis;
    projection_centre_ = centre;
  }
  void clear_accumulators();
  const Vec3& total_force() const { return total_force_; }  ///< force on the mesh [N]
  const Vec3& total_torque() const {
    return total_torque_;
  }  ///< torque about the reference point [N m]
  const Vec3& reference_point() const { return reference_point_; }
  void set_reference_point(const Vec3& p) { reference_point_ = p; }
  const std::vector<Vec3>& triangle_forces() const { return triangle_force_; }
  /// Σ kn of this step's contacts, weighted as set_motion_projection says [N/m or N m/rad].
  double stiffness_sum() const { return stiffness_sum_; }
  /// Σ γn, weighted the same way [kg/s or kg m²/(s rad)].
  double damping_sum() const { return damping_sum_; }
  int contact_count() const { return contacts_; }
  /// Particle–triangle pairs within one skin of a moving mesh in this step's force pass.
  void note_in_reach() { ++in_reach_; }
  int in_reach_count() const { return in_reach_; }

  /// Set by the wall fix at each rebuild: particle–triangle candidates in the neighbour list.
  std::int64_t candidate_count = 0;
  /// The wall/gran fix using this mesh (checked at run start).
  std::string used_by_wall;
  /// Whether an insert/stream uses the mesh as its insertion face (then no wall is expected).
  bool used_as_insertion_face = false;
  /// Counts the fixes that move this mesh: itself if it moves itself (a servo), plus each
  /// `move/mesh` on it. The one place that counts; the mesh calls it in its run-start init,
  /// which comes before every mesh build of the run.
  void count_movers(const core::Simulation& sim);
  /// The fixes that moved this mesh at the last count_movers.
  int mover_count() const { return movers_; }
  /// Whether the geometry moves during a run (a servo or move/mesh); moving meshes use the
  /// full skin in the candidate test and count their motion toward the rebuild trigger.
  bool moving() const { return movers_ > 0; }
  /// Moving meshes, after each move: stops the run when a triangle's centroid has crossed a
  /// fixed boundary of the box (LIGGGHTS stops too: such elements would be lost). The message
  /// names the step, the triangle (1-based) and the boundary; `consequence` is appended.
  /// `consequence` is called only then (building text every step would cost time).
  void check_inside_box(const core::Simulation& sim,
                        const std::function<std::string()>& consequence = {}) const;
  /// Run start (exit 3, before step 1): a mesh many times larger than the box (a file in mm or
  /// cm: suggests the `scale`), a mesh entirely outside the box, and a moving mesh with a
  /// triangle beyond a fixed boundary (it would stop the run at step 1).
  void check_placement(const core::Simulation& sim) const;
  /// Called by the wall fix after it rebuilt its candidates.
  void record_build() { mesh_.record_reference(); }
  /// Whether the node positions of the last build match this mesh (one per node).
  bool has_build_reference() const { return mesh_.has_reference(); }
  const std::vector<Vec3>* build_reference() const override {
    return moving() ? &mesh_.reference_nodes() : nullptr;
  }
  void set_build_reference(std::vector<Vec3> nodes) override {
    mesh_.set_reference(std::move(nodes));
  }
  std::int64_t mesh_triangles() const override { return mesh_.size(); }
  /// Bytes held by the mesh and this fix's per-triangle arrays.
  std::size_t mesh_memory_bytes() const override {
    return mesh_.memory_bytes() + triangle_force_.capacity() * sizeof(Vec3) +
           forced_.capacity() * sizeof(int);
  }

 protected:
  /// Whether this fix moves its own mesh (the servo wall does).
  virtual bool moves_itself() const { return false; }

  MeshParams params_;
  StressParams stress_;
  mesh::TriMesh mesh_;
  Vec3 total_force_, total_torque_, reference_point_;
  std::vector<Vec3> triangle_force_;
  // Triangles given a force since the last clear (repeats allowed); forced_all_: every entry
  // may be set (restored from a restart), clear them all.
  std::vector<int> forced_;
  bool forced_all_ = true;
  bool track_forced_ = false;  // large meshes only: a small one is cleared whole, cheaper
  double stiffness_sum_ = 0, damping_sum_ = 0;
  MotionProjection projection_ = MotionProjection::none;
  Vec3 projection_axis_, projection_centre_;
  int contacts_ = 0;
  int in_reach_ = 0;

 private:
  int movers_ = 0;
};

/// Reads, transforms and heals the mesh file of `p`; warnings go to the console.
mesh::TriMesh load_mesh(core::Simulation& sim, const MeshParams& p, const std::string& fix_id);

std::unique_ptr<core::Fix> make_mesh_surface(FixArgs& a);

/// "could not find the mesh fix ID 'x'" with ", did you mean 'y'?" and the mesh fixes there
/// are (or that none is defined yet): for the commands that name meshes.
std::string unknown_mesh_fix_message(const core::Simulation& sim, const std::string& id);

}  // namespace servodem::fix
