#include "fix/massflow_mesh.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "core/lookup.h"
#include "fix/mesh_surface.h"
#include "mesh/sphere_triangle.h"
#include "util/error.h"

namespace servodem::fix {

MassflowMeshParams parse_massflow_mesh(FixArgs& a) {
  MassflowMeshParams p;
  bool have_side = false;
  while (!a.args.done()) {
    const std::string kw =
        a.args.choice("a massflow/mesh keyword",
                      {"mesh", "vec_side", "count", "point_at_outlet", "inside_out", "file",
                       "append", "writeTime", "screen", "delete_atoms", "sum_property"});
    const script::Word& kw_word = a.args.previous();
    if (kw == "mesh") {
      const script::Word& w = a.args.next("a fix mesh/surface ID");
      core::fix_or_error<MeshSurface>(a.sim, w.text, w.span,
                                      fmt::format("fix mesh ID '{}' does not exist", w.text));
      p.mesh_id = w.text;
      p.mesh_at = w.span;
    } else if (kw == "vec_side") {
      p.side = a.args.vec3("a vec_side component");
      if (norm(p.side) == 0.0) a.args.fail(a.args.previous(), "vec_side > 0 required");
      have_side = true;
    } else if (kw == "count") {
      p.once = a.args.choice("'once' or 'multiple'", {"once", "multiple"}) == "once";
    } else if (kw == "point_at_outlet") {
      p.point_mode = true;
      p.outlet_point = a.args.vec3("a point_at_outlet coordinate");
    } else if (kw == "inside_out") {
      // LIGGGHTS reads the keywords in order: inside_out must follow point_at_outlet.
      if (!p.point_mode)
        a.args.fail(kw_word,
                    "the setting 'inside_out' has no meaning in case you do not use "
                    "'point_at_outlet'");
      p.inside_out = true;
    } else if (kw == "file" || kw == "append") {
      const script::Word& w = a.args.next("a file name");
      p.file = w.text;
      p.file_at = w.span;
      p.append = kw == "append";
    } else if (kw == "writeTime") {
      p.write_time = true;
    } else if (kw == "screen") {
      if (a.args.yes_no())
        a.args.fail(a.args.previous(),
                    "massflow/mesh screen yes is not in servodem: it would print inside the "
                    "thermo table; use 'file'");
    } else if (kw == "delete_atoms") {
      if (a.args.yes_no())
        a.args.fail(a.args.previous(),
                    "LIGGGHTS 3.8 has massflow/mesh delete_atoms yes; "
                    "servodem does not yet");
    } else {
      a.args.fail(kw_word,
                  "LIGGGHTS 3.8 has massflow/mesh sum_property (a fix property/atom); "
                  "servodem does not yet");
    }
  }
  if (p.point_mode && !p.once)
    a.args.fail(a.style, "setting 'point_at_outlet' requires 'count once'");
  if (!have_side && !p.point_mode) a.args.fail(a.style, "expecting keyword 'vec_side'");
  if (p.mesh_id.empty()) a.args.fail(a.style, "expecting keyword 'mesh'");
  return p;
}

MassflowMesh::MassflowMesh(std::string fix_id, std::uint32_t group_bit, MassflowMeshParams params)
    : core::Fix(std::move(fix_id), "massflow/mesh", group_bit), params_(std::move(params)) {}

void MassflowMesh::init(core::Simulation& sim) {
  mesh_ = dynamic_cast<MeshSurface*>(sim.find_fix(params_.mesh_id));
  if (!mesh_)
    setup_error(
        fmt::format("fix {} massflow/mesh: fix mesh ID '{}' no longer exists", id, params_.mesh_id),
        params_.mesh_at);
  const mesh::TriMesh& m = mesh_->mesh();
  if (m.size() == 0)
    setup_error(
        fmt::format("fix {} massflow/mesh: mesh '{}' has no triangles", id, params_.mesh_id),
        params_.mesh_at);
  // The face's side: triangle 0's corner 0 and normal, turned towards vec_side (LIGGGHTS).
  ref_point_ = m.node(0, 0);
  normal_ = m.normal(0);
  if (!params_.point_mode) {
    const double d = dot(normal_, params_.side);
    if (std::abs(d) < 1e-6)
      setup_error(fmt::format("fix {} massflow/mesh: need to change 'vec_side', it is "
                              "currently in or too close to the mesh plane",
                              id),
                  defined_at);
    if (d < 0) normal_ = -1.0 * normal_;
    // A side vector means one plane: every triangle must lie in it.
    for (int t = 0; t < m.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (std::abs(dot(m.normal(t), normal_)) < m.curvature_cos() ||
            std::abs(dot(m.node(t, k) - ref_point_, normal_)) > m.precision())
          setup_error(fmt::format("fix {} massflow/mesh requires a planar face mass flow "
                                  "measurement or using 'point_at_outlet' (triangle {} of "
                                  "'{}' is not in the plane of triangle 1)",
                                  id, t + 1, params_.mesh_id),
                      defined_at);
  }
  if (!params_.file.empty() && !file_) {
    at_location(params_.file_at, [&] {
      file_.emplace(params_.file, params_.append, "massflow/mesh file");
      file_->set_origin(params_.file_at);
      file_->write(params_.write_time ? "# ID time  diameter x y z u v w  (ex ey ez, color)\n"
                                      : "# ID diameter x y z u v w  (ex ey ez, color)\n");
    });
  }
}

void MassflowMesh::count_particle(core::Simulation& sim, std::size_t i) {
  const core::Particles& p = sim.particles;
  mass_ += p.mass[i];
  ++count_;
  if (!file_) return;
  std::string line = fmt::format("{}", p.id[i]);
  char buf[160];
  if (params_.write_time) {
    std::snprintf(buf, sizeof buf, "  %4.4g ", sim.time());
    line += buf;
  }
  std::snprintf(buf, sizeof buf, " %4.4g %4.4g %4.4g %4.4g %4.4g %4.4g %4.4g\n", 2.0 * p.radius[i],
                p.x[i].x, p.x[i].y, p.x[i].z, p.v[i].x, p.v[i].y, p.v[i].z);
  line += buf;
  file_->write(line);
}

bool MassflowMesh::pre_exchange(core::Simulation& sim) {
  // The rate window: LIGGGHTS adds dt every step and closes the window at the first step
  // after an output read the vector.
  window_ += sim.dt;
  if (!window_open_) {
    mass_last_ = mass_;
    count_last_ = static_cast<double>(count_);
    window_open_ = true;
  }
  const core::Particles& p = sim.particles;
  const mesh::TriMesh& m = mesh_->mesh();
  const std::size_t n = p.size();
  // Particles within the neighbour skin of a triangle are the ones LIGGGHTS' mesh neighbour
  // list holds; only they are looked at. Triangles first, as LIGGGHTS loops.
  const double skin = sim.neighbor.settings.skin;
  mesh::TriangleContact c;
  for (int t = 0; t < m.size(); ++t) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(p.mask[i] & groupbit)) continue;
      if (!mesh::closest_point(m, t, p.x[i], p.radius[i], c, skin)) continue;
      auto tracked = side_.find(p.id[i]);
      if (tracked != side_.end() && tracked->second == counted) continue;
      double side;
      if (params_.point_mode) {
        // Only particles touching the face (within a radius of it) have a side here.
        if (!(c.distance < p.radius[i])) continue;
        side = dot(c.delta, p.x[i] - params_.outlet_point);
        if (params_.inside_out) side = -side;
      } else {
        side = dot(p.x[i] - ref_point_, normal_);
      }
      if (tracked == side_.end()) {
        side_.emplace(p.id[i], side <= 0 ? inner : outer);
        continue;
      }
      if (side > 0) {
        if (tracked->second == inner) count_particle(sim, i);
        tracked->second = params_.once ? counted : outer;
      } else {
        tracked->second = inner;
      }
    }
  }
  if (file_) file_->flush();
  return false;
}

double MassflowMesh::vector(core::Simulation&, int i) {
  if (window_open_) {
    window_shown_ = window_;
    window_ = 0;
    window_open_ = false;
  }
  switch (i) {
    case 0:
      return mass_;
    case 1:
      return static_cast<double>(count_);
    case 2:
      return window_shown_ == 0 ? 0.0 : (mass_ - mass_last_) / window_shown_;
    case 3:
      return window_shown_ == 0 ? 0.0 : (static_cast<double>(count_) - count_last_) / window_shown_;
    default:
      return 0.0;  // deleted mass and count: delete_atoms is not in servodem yet
  }
}

void MassflowMesh::write_restart(core::StateWriter& out) const {
  out.put_double(mass_);
  out.put_i64(count_);
  out.put_double(mass_last_);
  out.put_double(count_last_);
  out.put_double(window_);
  out.put_double(window_shown_);
  out.put_bool(window_open_);
  // In id order, so the same state writes the same bytes.
  std::vector<std::pair<core::ParticleId, Side>> sides(side_.begin(), side_.end());
  std::sort(sides.begin(), sides.end());
  out.put_u64(sides.size());
  for (const auto& s : sides) {
    out.put_i64(s.first);
    out.put_u8(static_cast<std::uint8_t>(s.second));
  }
}

void MassflowMesh::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: {} section version {} is newer than this servodem reads (1)",
                         in.what(), style, version));
  mass_ = in.get_double();
  count_ = in.get_i64();
  mass_last_ = in.get_double();
  count_last_ = in.get_double();
  window_ = in.get_double();
  window_shown_ = in.get_double();
  window_open_ = in.get_bool();
  const std::uint64_t n = in.get_u64();
  side_.clear();
  for (std::uint64_t k = 0; k < n; ++k) {
    const core::ParticleId pid = in.get_i64();
    const std::uint8_t s = in.get_u8();
    if (s > counted)
      io_error(fmt::format("{}: fix {} massflow/mesh: bad particle side {}", in.what(), id, s));
    side_.emplace(pid, static_cast<Side>(s));
  }
}

std::size_t MassflowMesh::memory_bytes() const {
  return side_.size() * (sizeof(core::ParticleId) + sizeof(Side) + 2 * sizeof(void*));
}

std::unique_ptr<core::Fix> make_massflow_mesh(FixArgs& a) {
  return std::make_unique<MassflowMesh>(a.id, a.groupbit, parse_massflow_mesh(a));
}

}  // namespace servodem::fix
