#include "fix/mesh_surface.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <cmath>

#include "fix/move_mesh.h"
#include "mesh/mesh_io.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

const std::vector<std::string>& mesh_keyword_names() {
  static const std::vector<std::string> names{"file",
                                              "type",
                                              "verbose",
                                              "precision",
                                              "heal",
                                              "scale",
                                              "move",
                                              "rotate",
                                              "temperature",
                                              "surface_vel",
                                              "surface_ang_vel",
                                              "curvature",
                                              "curvature_tolerant"};
  return names;
}

const std::vector<std::string>& stress_keyword_names() {
  static const std::vector<std::string> names{"stress", "reference_point", "wear"};
  return names;
}

bool parse_mesh_keyword(script::ArgReader& args, MeshParams& p) {
  if (args.done()) return false;
  const std::string& word = args.peek().text;
  if (word == "file") {
    args.next("file");
    const script::Word& f = args.next("a mesh file name");
    p.file = f.text;
    p.file_span = f.span;
  } else if (word == "type") {
    args.next("type");
    const long long t = args.integer("a wall material type");
    p.type = static_cast<int>(t);
    p.type_span = args.previous().span;
  } else if (word == "verbose") {
    args.next("verbose");
    p.verbose = args.yes_no();
  } else if (word == "precision") {
    args.next("precision");
    p.precision = args.number("a precision in length units");
    if (!(p.precision > 0)) args.fail(args.previous(), "precision must be > 0");
  } else if (word == "heal") {
    args.next("heal");
    p.heal =
        args.choice("a heal mode", {"auto_remove_duplicates", "no"}) == "auto_remove_duplicates";
  } else if (word == "scale") {
    args.next("scale");
    MeshTransform t{MeshTransform::Kind::scale, 1.0, {}, 0.0};
    t.factor = args.number("a scale factor");
    if (!(t.factor > 0)) args.fail(args.previous(), "scale factor must be > 0");
    p.transforms.push_back(t);
  } else if (word == "move") {
    args.next("move");
    MeshTransform t{MeshTransform::Kind::move, 1.0, {}, 0.0};
    t.vector = args.vec3("a displacement component");
    p.transforms.push_back(t);
  } else if (word == "rotate") {
    args.next("rotate");
    MeshTransform t{MeshTransform::Kind::rotate, 1.0, {}, 0.0};
    if (!args.accept("axis")) args.fail_expected("'axis'");
    t.vector = args.vec3("an axis component");
    if (!args.accept("angle")) args.fail_expected("'angle'");
    t.angle_deg = args.number("an angle in degrees");
    if (norm(t.vector) < 1e-5) args.fail(args.previous(), "illegal magnitude of rotation axis");
    p.transforms.push_back(t);
  } else if (word == "temperature") {
    args.next("temperature");
    args.number("a temperature");  // accepted for compatibility; no heat transfer here
  } else if (word == "surface_vel") {
    args.next("surface_vel");
    p.has_surface_vel = true;
    p.surface_vel = args.vec3("a velocity component");
  } else if (word == "surface_ang_vel") {
    args.next("surface_ang_vel");
    p.has_surface_ang_vel = true;
    if (!args.accept("origin")) args.fail_expected("'origin'");
    p.surface_origin = args.vec3("an origin component");
    if (!args.accept("axis")) args.fail_expected("'axis'");
    p.surface_axis = args.vec3("an axis component");
    const double len = norm(p.surface_axis);
    if (len == 0) args.fail(args.previous(), "surface_ang_vel axis has zero length");
    p.surface_axis /= len;
    if (!args.accept("omega")) args.fail_expected("'omega'");
    p.surface_omega = args.number("an angular velocity in rad/s");
  } else if (word == "curvature") {
    args.next("curvature");
    p.curvature_deg = args.number("an angle in degrees");
    if (!(p.curvature_deg > 0 && p.curvature_deg <= 60))
      args.fail(args.previous(), "0° < curvature < 60° required");
  } else if (word == "curvature_tolerant") {
    args.next("curvature_tolerant");
    p.curvature_tolerant = args.yes_no();
  } else {
    return false;
  }
  return true;
}

bool parse_stress_keyword(script::ArgReader& args, StressParams& p) {
  if (args.done()) return false;
  const std::string& word = args.peek().text;
  if (word == "stress") {
    args.next("stress");
    p.stress = args.choice("'on' or 'off'", {"on", "off"}) == "on";
  } else if (word == "reference_point") {
    args.next("reference_point");
    p.has_reference_point = true;
    p.reference_point = args.vec3("a reference point component");
  } else if (word == "wear") {
    args.next("wear");
    if (args.choice("a wear model", {"off", "finnie"}) == "finnie")
      args.fail(args.previous(),
                "wear finnie is not supported by servodem (no wear model); use 'wear off'");
  } else {
    return false;
  }
  return true;
}

namespace {

constexpr const char* side_name[3][2] = {{"xlo", "xhi"}, {"ylo", "yhi"}, {"zlo", "zhi"}};

// The first triangle whose centroid is beyond a fixed boundary of the box.
struct OutsideTriangle {
  int triangle = -1;  ///< 0-based; -1: none
  int dim = 0, side = 0;
  double bound = 0;  ///< [m]
  Vec3 centroid;     ///< [m]
};

OutsideTriangle first_outside(const mesh::TriMesh& mesh, const core::Box& box) {
  // Every centroid surely inside the fixed sides: no need to form them (a moved mesh).
  const mesh::Box3 c = mesh.centroid_bound();
  bool inside = true;
  for (int d = 0; d < 3; ++d) {
    if (box.boundary[d][0] == core::BoundaryStyle::fixed && !(c.lo[d] >= box.lo[d])) inside = false;
    if (box.boundary[d][1] == core::BoundaryStyle::fixed && !(c.hi[d] <= box.hi[d])) inside = false;
  }
  if (inside) return {};
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      if (box.boundary[d][side] != core::BoundaryStyle::fixed) continue;
      const double bound = side == 0 ? box.lo[d] : box.hi[d];
      for (int t = 0; t < mesh.size(); ++t) {
        const double c = (mesh.node(t, 0)[d] + mesh.node(t, 1)[d] + mesh.node(t, 2)[d]) / 3.0;
        if (side == 0 ? c >= bound : c <= bound) continue;
        return {t, d, side, bound, (mesh.node(t, 0) + mesh.node(t, 1) + mesh.node(t, 2)) / 3.0};
      }
    }
  return {};
}

}  // namespace

void MeshSurface::check_inside_box(const core::Simulation& sim,
                                   const std::function<std::string()>& consequence) const {
  const OutsideTriangle o = first_outside(mesh_, sim.box);
  if (o.triangle < 0) return;
  runtime_error(fmt::format(
      "fix {}: triangle {} of '{}' left the box through the fixed boundary {} = {} m at step {} "
      "(its centroid is at ({:.9g}, {:.9g}, {:.9g}) m){}",
      id, mesh_.file_index(o.triangle), params_.file, side_name[o.dim][o.side], o.bound, sim.step,
      o.centroid.x, o.centroid.y, o.centroid.z, consequence ? consequence() : std::string{}));
}

void MeshSurface::check_placement(const core::Simulation& sim) const {
  if (mesh_.size() == 0) return;
  static constexpr const char* axis_name = "xyz";
  const core::Box& box = sim.box;
  const mesh::Box3& m = mesh_.bounding_box();
  const Vec3 mesh_size = m.hi - m.lo, box_size = box.lengths();
  const double mesh_side = std::max({mesh_size.x, mesh_size.y, mesh_size.z});
  const double box_side = std::max({box_size.x, box_size.y, box_size.z});
  const std::string name = fmt::format("fix {} {}: the mesh in '{}'", id, style, params_.file);
  // A file written in mm (cm) is 1000 (100) times too large: the commonest misplacement.
  if (box_side > 0 && mesh_side >= 5.0 * box_side) {
    const double ratio = mesh_side / box_side;
    const int decades = std::clamp(static_cast<int>(std::lround(std::log10(ratio))), 1, 3);
    setup_error(
        fmt::format("{} spans {:.4g} m, {:.3g} times the box's largest side ({:.4g} m): is the "
                    "file in mm or cm? add 'scale {}' to the fix line",
                    name, mesh_side, ratio, box_side,
                    decades == 3 ? "0.001" : (decades == 2 ? "0.01" : "0.1")),
        params_.file_span);
  }
  // Along a shrink-wrapped side the box follows the mesh; elsewhere nothing outside is touched.
  for (int d = 0; d < 3; ++d) {
    if (box.shrink_wrapped(d, 0) || box.shrink_wrapped(d, 1)) continue;
    if (m.hi[d] >= box.lo[d] && m.lo[d] <= box.hi[d]) continue;
    setup_error(fmt::format("{} lies entirely outside the box: its {} range {:.6g}..{:.6g} m does "
                            "not meet the box's {:.6g}..{:.6g} m, so no particle can touch it; "
                            "place it with 'move dx dy dz' (or check the file's units)",
                            name, axis_name[d], m.lo[d], m.hi[d], box.lo[d], box.hi[d]),
                params_.file_span);
  }
  if (!moving()) return;
  // A moving mesh is stopped when a triangle crosses a fixed boundary; one that starts beyond
  // it would stop the run at step 1, so say it now, as a placement error.
  const OutsideTriangle o = first_outside(mesh_, box);
  if (o.triangle >= 0)
    setup_error(
        fmt::format("fix {} {}: triangle {} of '{}' starts outside the box, beyond the "
                    "fixed boundary {} = {} m (its centroid is at ({:.9g}, {:.9g}, {:.9g}) "
                    "m); a moving mesh must start inside: place it with 'move dx dy dz' "
                    "or widen the box",
                    id, style, mesh_.file_index(o.triangle), params_.file, side_name[o.dim][o.side],
                    o.bound, o.centroid.x, o.centroid.y, o.centroid.z),
        params_.file_span);
}

void check_mesh_params(const FixArgs& a, const MeshParams& p, const script::Word& style_word) {
  if (p.file.empty())
    a.args.fail(style_word,
                fmt::format("fix {} {}: expecting keyword 'file'", a.id, style_word.text));
  if (p.type == 0)
    a.args.fail(style_word,
                fmt::format("fix {} {}: expecting keyword 'type'", a.id, style_word.text));
  if (p.type < 1 || p.type > a.sim.ntypes)
    script_error(p.type_span,
                 fmt::format("wall type {} is outside 1..{} (the types defined in create_box)",
                             p.type, a.sim.ntypes));
}

mesh::TriMesh load_mesh(core::Simulation& sim, const MeshParams& p, const std::string& fix_id) {
  const std::string prefix = fmt::format("fix {}: ", fix_id);
  mesh::TriangleSoup soup = at_location(
      p.file_span, [&] { return mesh::read_mesh_file(p.file); }, prefix);
  for (const MeshTransform& t : p.transforms) {
    switch (t.kind) {
      case MeshTransform::Kind::scale:
        mesh::scale_soup(soup, t.factor);
        break;
      case MeshTransform::Kind::move:
        mesh::move_soup(soup, t.vector);
        break;
      case MeshTransform::Kind::rotate:
        mesh::rotate_soup(soup, t.vector, t.angle_deg);
        break;
    }
  }
  mesh::MeshBuildOptions options;
  options.precision = p.precision;
  if (p.curvature_deg > 0) options.curvature_cos = std::cos(p.curvature_deg * M_PI / 180.0);
  options.heal = p.heal;
  options.curvature_tolerant = p.curvature_tolerant;
  mesh::MeshBuild built = at_location(
      p.file_span, [&] { return mesh::build_mesh(std::move(soup), options); }, prefix);
  for (const auto& w : built.warnings) sim.console.warning(fmt::format("fix {}: {}", fix_id, w));
  return std::move(built.mesh);
}

MeshSurface::MeshSurface(FixArgs& a, MeshParams mesh_params, StressParams stress_params,
                         std::string fix_style)
    : core::Fix(a.id, std::move(fix_style), a.groupbit),
      params_(std::move(mesh_params)),
      stress_(stress_params) {
  defined_at = a.defined_at;
  mesh_ = load_mesh(a.sim, params_, id);
  if (params_.planar) {
    for (int t = 1; t < mesh_.size(); ++t)
      if (std::abs(dot(mesh_.normal(t), mesh_.normal(0))) < mesh_.curvature_cos())
        setup_error(
            fmt::format("fix {} mesh/surface/planar: the mesh in '{}' is not planar (triangle {})",
                        id, params_.file, mesh_.file_index(t)),
            params_.file_span);
  }
  reference_point_ = stress_.has_reference_point ? stress_.reference_point : Vec3{};
  if (stress_.stress) triangle_force_.assign(static_cast<std::size_t>(mesh_.size()), Vec3{});
  track_forced_ = mesh_.size() > 256;
  mesh_.zero_velocities();
  if (params_.has_surface_vel) mesh_.add_rigid_velocity(params_.surface_vel, Vec3{}, Vec3{});
  if (params_.has_surface_ang_vel)
    mesh_.add_rigid_velocity(Vec3{}, params_.surface_omega * params_.surface_axis,
                             params_.surface_origin);
}

void MeshSurface::init(core::Simulation& sim) {
  // A mesh whose movers were all unfixed stops, and keeps no stale wall velocity.
  const bool moved = moving();
  count_movers(sim);
  if (moved && !moving()) mesh_.zero_velocities();
  check_placement(sim);
  if (used_by_wall.empty() && !used_as_insertion_face)
    sim.console.warning(fmt::format(
        "fix {}: the mesh is not used by any fix wall/gran, so nothing touches it", id));
}

void MeshSurface::count_movers(const core::Simulation& sim) {
  movers_ = (moves_itself() ? 1 : 0) + count_mesh_movers(sim, id);
}

void MeshSurface::clear_accumulators() {
  total_force_ = Vec3{};
  total_torque_ = Vec3{};
  stiffness_sum_ = 0;
  damping_sum_ = 0;
  contacts_ = 0;
  in_reach_ = 0;
  // Only the triangles that were given a force: a large mesh costs nothing per step here.
  if (forced_all_ || !track_forced_) {
    for (auto& f : triangle_force_) f = Vec3{};
    forced_all_ = false;
  } else {
    for (const int t : forced_) triangle_force_[static_cast<std::size_t>(t)] = Vec3{};
  }
  forced_.clear();
}

bool MeshSurface::needs_rebuild(const core::Simulation& sim) const {
  if (!moving()) return false;
  if (!mesh_.has_reference()) return true;
  return mesh_.moved_beyond(0.5 * sim.neighbor.settings.skin);
}

bool MeshSurface::bounds(Vec3& lo, Vec3& hi) const {
  if (mesh_.size() == 0) return false;
  lo = mesh_.bounding_box().lo;
  hi = mesh_.bounding_box().hi;
  return true;
}

double MeshSurface::vector(core::Simulation&, int i) {
  if (i < 3) return total_force_[i];
  if (i < 6) return total_torque_[i - 3];
  return reference_point_[i - 6];
}

std::string MeshSurface::vector_hint() const {
  if (stress_.stress) return {};
  return fmt::format(
      "fix {} ({}) computes no force: its f_{}[1..9] (force, torque, reference "
      "point) need 'fix {} … mesh/surface/stress' (or 'stress on')",
      id, style, id, id);
}

void MeshSurface::write_restart(core::StateWriter& out) const {
  out.put_i32(mesh_.size());
  out.put_vec3(total_force_);
  out.put_vec3(total_torque_);
  out.put_double(stiffness_sum_);
  out.put_double(damping_sum_);
  out.put_i32(contacts_);
  out.put_vec3s(triangle_force_);
}

void MeshSurface::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: {} section version {} is newer than this servodem reads (1)",
                         in.what(), style, version));
  const int n = in.get_i32();
  if (n != mesh_.size())
    setup_error(
        fmt::format("fix {} {}: the restart file holds a mesh of {} triangle(s) but '{}' has {}",
                    id, style, n, params_.file, mesh_.size()),
        defined_at);
  total_force_ = in.get_vec3();
  total_torque_ = in.get_vec3();
  stiffness_sum_ = in.get_double();
  damping_sum_ = in.get_double();
  contacts_ = in.get_i32();
  std::vector<Vec3> forces = in.get_vec3s();
  if (forces.size() == triangle_force_.size()) {
    triangle_force_ = std::move(forces);
    forced_all_ = true;
  }
}

std::unique_ptr<core::Fix> make_mesh_surface(FixArgs& a) {
  MeshParams mp;
  StressParams sp;
  const std::string style = a.style.text;
  const bool with_stress = style == "mesh/surface/stress";
  if (with_stress) sp.stress = true;
  mp.planar = style == "mesh/surface/planar";
  while (!a.args.done()) {
    if (parse_mesh_keyword(a.args, mp)) continue;
    if (with_stress && parse_stress_keyword(a.args, sp)) continue;
    const script::Word& w = a.args.peek();
    std::vector<std::string> known = mesh_keyword_names();
    if (with_stress)
      known.insert(known.end(), stress_keyword_names().begin(), stress_keyword_names().end());
    a.args.fail(w, fmt::format("unknown keyword '{}' for fix {}{}", w.text, style,
                               did_you_mean(w.text, known)));
  }
  check_mesh_params(a, mp, a.style);
  return std::make_unique<MeshSurface>(a, std::move(mp), sp, style);
}

std::string unknown_mesh_fix_message(const core::Simulation& sim, const std::string& id) {
  std::vector<std::string> meshes;
  for (const auto& f : sim.fixes)
    if (dynamic_cast<const MeshSurface*>(f.get())) meshes.push_back(f->id);
  std::string text =
      fmt::format("could not find the mesh fix ID '{}'{}", id, did_you_mean(id, meshes));
  if (meshes.empty())
    text += " (no mesh fix is defined yet: define the mesh/surface fix first)";
  else
    text += fmt::format(" (mesh fixes: {})", fmt::join(meshes, ", "));
  return text;
}

}  // namespace servodem::fix
