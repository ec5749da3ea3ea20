#include "fix/wall_gran.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "contact/contact_guard.h"
#include "contact/contact_law.h"
#include "mesh/sphere_triangle.h"
#include "pair/model_words.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

WallGranParams parse_wall_gran(FixArgs& a) {
  WallGranParams p;
  script::ArgReader& args = a.args;
  p.settings = pair::parse_model_words(args);
  bool have_wall = false;
  while (!args.done()) {
    if (pair::parse_model_settings(args, p.settings, &p.legacy_words) > 0) continue;
    const script::Word& w = args.peek();
    if (w.text == "primitive") {
      args.next("primitive");
      if (!args.accept("type")) args.fail_expected("'type'");
      p.type = static_cast<int>(args.integer("a wall material type"));
      if (p.type < 1 || p.type > a.sim.ntypes)
        args.fail(
            args.previous(),
            fmt::format("1 <= type <= max type as defined in create_box ({}) required, got {}",
                        a.sim.ntypes, p.type));
      const std::string kind =
          args.choice("a primitive wall style",
                      {"xplane", "yplane", "zplane", "xcylinder", "ycylinder", "zcylinder"});
      if (kind[1] == 'p') {
        p.primitive = kind[0] == 'x'
                          ? PrimitiveKind::xplane
                          : (kind[0] == 'y' ? PrimitiveKind::yplane : PrimitiveKind::zplane);
        p.position = args.number("the plane position");
      } else {
        p.primitive = kind[0] == 'x'
                          ? PrimitiveKind::xcylinder
                          : (kind[0] == 'y' ? PrimitiveKind::ycylinder : PrimitiveKind::zcylinder);
        p.radius = args.number("the cylinder radius");
        if (!(p.radius > 0)) args.fail(args.previous(), "the cylinder radius must be > 0");
        p.centre[0] = args.number("the cylinder axis position");
        p.centre[1] = args.number("the cylinder axis position");
      }
      have_wall = true;
    } else if (w.text == "mesh") {
      args.next("mesh");
      if (!args.accept("n_meshes")) args.fail_expected("'n_meshes'");
      const long long n = args.integer("the number of meshes");
      if (n < 1) args.fail(args.previous(), "n_meshes must be at least 1");
      if (!args.accept("meshes")) args.fail_expected("'meshes' followed by the mesh fix IDs");
      for (long long k = 0; k < n; ++k) {
        const script::Word& id = args.next("a mesh fix ID");
        p.mesh_ids.push_back(id.text);
        p.mesh_spans.push_back(id.span);
      }
      p.is_mesh = true;
      have_wall = true;
    } else if (w.text == "n_meshes") {
      args.fail(w, "have to use keyword 'mesh' before using 'n_meshes'");
    } else if (w.text == "shear") {
      args.next("shear");
      const std::string dim = args.choice("a shear direction", {"x", "y", "z"});
      p.shear_dim = dim[0] - 'x';
      p.shear_velocity = args.number("a shear velocity");
    } else if (w.text == "store_force" || w.text == "store_force_contact") {
      args.next("store_force");
      args.yes_no();  // accepted: servodem keeps no per-particle wall force arrays
    } else {
      std::vector<std::string> known{"primitive", "mesh", "shear", "store_force",
                                     "store_force_contact"};
      for (const auto& s : pair::model_setting_names()) known.push_back(s);
      args.fail(w, fmt::format("unknown fix wall/gran keyword '{}'{}", w.text,
                               did_you_mean(w.text, known)));
    }
  }
  if (!have_wall)
    args.fail(a.style,
              fmt::format("fix {} wall/gran: need to define style 'mesh' or 'primitive'", a.id));
  if (p.is_mesh && p.shear_dim >= 0)
    args.fail(a.style, "fix wall/gran: 'shear' applies to primitive walls only");
  return p;
}

WallGran::WallGran(FixArgs& a, WallGranParams params)
    : core::Fix(a.id, "wall/gran", a.groupbit), params_(std::move(params)) {
  defined_at = a.defined_at;
  sim_ = &a.sim;
  table_.history_size = params_.settings.history_size();
  previous_.history_size = table_.history_size;
  table_.clear();
  previous_.clear();
  if (params_.is_mesh) {
    for (const auto& f : a.sim.fixes) {
      auto* other = dynamic_cast<WallGran*>(f.get());
      if (other && other->id != id && other->params_.is_mesh)
        setup_error(fmt::format("fix {} wall/gran: more than one wall of type 'mesh' is not "
                                "supported (fix {} already "
                                "is one); put all meshes in one fix",
                                id, other->id),
                    defined_at);
    }
    for (std::size_t k = 0; k < params_.mesh_ids.size(); ++k) {
      core::Fix* f = a.sim.find_fix(params_.mesh_ids[k]);
      if (!f)
        script_error(params_.mesh_spans[k], unknown_mesh_fix_message(a.sim, params_.mesh_ids[k]));
      auto* m = dynamic_cast<MeshSurface*>(f);
      if (!m)
        script_error(params_.mesh_spans[k],
                     fmt::format("fix '{}' is not of type mesh/surface", params_.mesh_ids[k]));
      m->used_by_wall = id;
    }
  }
}

void WallGran::init(core::Simulation& sim) {
  for (const script::Word& w : params_.legacy_words)
    sim.console.to_both(pair::legacy_hardness_note(w));
  params_.legacy_words.clear();  // said once
  at_location(defined_at, [&] {
    materials_ = pair::build_materials(sim, params_.settings, fmt::format("fix {} wall/gran", id));
  });
  meshes_.clear();
  mesh_offsets_.clear();
  int offset = 0;
  for (std::size_t k = 0; k < params_.mesh_ids.size(); ++k) {
    auto* m = dynamic_cast<MeshSurface*>(sim.find_fix(params_.mesh_ids[k]));
    if (!m)
      setup_error(
          fmt::format("fix {} wall/gran: mesh fix '{}' no longer exists", id, params_.mesh_ids[k]),
          defined_at);
    if (m->type() > sim.ntypes)
      setup_error(
          fmt::format("fix {}: mesh type {} is above the number of atom types", m->id, m->type()),
          m->defined_at);
    meshes_.push_back(m);
    mesh_offsets_.push_back(offset);
    offset += m->mesh().size();
  }
  if (table_.history_size != params_.settings.history_size()) {
    table_.history_size = params_.settings.history_size();
    table_.clear();
  }
}

void WallGran::build_mesh_candidates(core::Simulation& sim, core::ContactTable& out) {
  const core::Particles& p = sim.particles;
  const double cdf = sim.neighbor.settings.reach_factor();
  // The grid holds every particle but is sized on the small ones; particles much larger than
  // the rest (neighbor.large) are tested against every triangle instead of padding every
  // triangle's cell range by their radius.
  const core::NeighborSearch& ns = sim.neighbor;
  const bool two_level = !ns.large.empty();
  const double rmax = two_level ? ns.split_radius : sim.max_radius();
  const core::CellGrid& grid = ns.grid;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found;  // (particle, global triangle)
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    MeshSurface& ms = *meshes_[m];
    const mesh::TriMesh& tm = ms.mesh();
    // A static mesh needs half the skin (only particles move); a moving one the full skin, plus
    // one more so that "a particle within one skin of the mesh" (the servo's auto mode) is
    // decided from this step's geometry, whatever step the list was built at.
    const double skin =
        ms.moving() ? 2.0 * sim.neighbor.settings.skin : 0.5 * sim.neighbor.settings.skin;
    const double reach_max = rmax * cdf + skin;
    const std::uint32_t mesh_group = ms.groupbit;
    std::int64_t count = 0;
    for (int t = 0; t < tm.size(); ++t) {
      Vec3 lo = tm.node(t, 0), hi = tm.node(t, 0);
      for (int k = 1; k < 3; ++k)
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], tm.node(t, k)[d]);
          hi[d] = std::max(hi[d], tm.node(t, k)[d]);
        }
      const Vec3 pad{reach_max, reach_max, reach_max};
      const mesh::TriangleEdges edges(tm, t);  // formed once for all the particles below
      int clo[3], chi[3];
      grid.cell_range(lo - pad, hi + pad, clo, chi);
      for (int iz = clo[2]; iz <= chi[2]; ++iz)
        for (int iy = clo[1]; iy <= chi[1]; ++iy)
          for (int ix = clo[0]; ix <= chi[0]; ++ix) {
            auto [begin, end] = grid.members(grid.index(ix, iy, iz));
            for (const std::uint32_t* it = begin; it != end; ++it) {
              const std::uint32_t i = *it;
              if (!(p.mask[i] & groupbit) || !(p.mask[i] & mesh_group)) continue;
              if (two_level && p.radius[i] > rmax) continue;
              if (mesh::near_triangle(tm, t, edges, p.x[i], p.radius[i] * cdf + skin)) {
                found.emplace_back(i, static_cast<std::uint32_t>(mesh_offsets_[m] + t));
                ++count;
              }
            }
          }
      for (const std::uint32_t i : ns.large) {
        if (!(p.mask[i] & groupbit) || !(p.mask[i] & mesh_group)) continue;
        if (mesh::near_triangle(tm, t, edges, p.x[i], p.radius[i] * cdf + skin)) {
          found.emplace_back(i, static_cast<std::uint32_t>(mesh_offsets_[m] + t));
          ++count;
        }
      }
    }
    ms.candidate_count = count;
  }
  std::sort(found.begin(), found.end());
  out.dense = false;
  out.owners.clear();
  out.offsets.assign(1, 0);
  out.partners.clear();
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (out.owners.empty() || out.owners.back() != found[k].first) {
      if (!out.owners.empty())
        out.offsets.push_back(static_cast<std::uint32_t>(out.partners.size()));
      out.owners.push_back(found[k].first);
    }
    out.partners.push_back(found[k].second);
  }
  if (!out.owners.empty()) out.offsets.push_back(static_cast<std::uint32_t>(out.partners.size()));
  out.history.assign(out.partners.size() * static_cast<std::size_t>(out.history_size), 0.0);
}

void WallGran::after_rebuild(core::Simulation& sim, const core::IndexRemap& remap) {
  std::swap(previous_, table_);
  table_.history_size = params_.settings.history_size();
  if (params_.is_mesh) {
    if (meshes_.empty()) init(sim);
    build_mesh_candidates(sim, table_);
    for (MeshSurface* m : meshes_)
      if (remap.restarts_skin_check || !m->has_build_reference()) m->record_build();
  } else {
    build_primitive_candidates(sim, table_);
  }
  core::IndexRemap r = remap;
  r.partners_are_particles = false;
  core::transfer_history(previous_, table_, r);
}

void WallGran::stop_at_crossing(const core::Simulation& sim, std::uint32_t i, double dist,
                                double vn, int tri) const {
  const core::Particles& p = sim.particles;
  std::string wall = fmt::format("wall {}", id);
  if (tri >= 0) wall += fmt::format(" (triangle {})", tri);
  runtime_error(fmt::format(
      "particle {} passed through {} at step {}: its centre crossed the wall surface (an "
      "overlap beyond its radius {:.4g} m) at a normal speed of {:.4g} m/s, {:.4g} m per time "
      "step of {:.4g} s (now {:.4g} m from the surface). The contact is too soft for this impact "
      "speed or the time step too large: use a stiffer material (youngsModulus), slower "
      "particles or a smaller time step",
      p.id[i], wall, sim.step, p.radius[i], std::abs(vn), std::abs(vn) * sim.dt, sim.dt, dist));
}

void WallGran::stop_at_unstable(const core::Simulation& sim, std::uint32_t i, double kn,
                                double overlap, double vn, int tri) const {
  const core::Particles& p = sim.particles;
  std::string wall = fmt::format("wall {}", id);
  if (tri >= 0) wall += fmt::format(" (triangle {})", tri);
  runtime_error(fmt::format(
      "the contact of particle {} with {} is unstable at step {}: {}", p.id[i], wall, sim.step,
      contact::unstable_contact_text(kn, p.mass[i], sim.dt, overlap, p.radius[i], vn)));
}

template <class Law, bool Report, class Sink>
void WallGran::mesh_contacts(core::Simulation& sim, bool update_history, Sink&& sink) {
  core::Particles& p = sim.particles;
  constexpr int hs = Law::history_size;
  const contact::PairCoeffs* coeffs = materials_.data();
  const int ntypes = materials_.ntypes();
  contact::ContactGeometry g;
  contact::ContactResult res;
  std::int64_t touching = 0;
  using Candidate = MeshCandidate;
  std::vector<Candidate>& row = row_;  // kept between steps: no allocation per step
  const double skin = sim.neighbor.settings.skin;
  for (std::size_t r = 0; r < table_.rows(); ++r) {
    const std::uint32_t i = table_.owners[r];
    const std::uint32_t begin = table_.offsets[r], end = table_.offsets[r + 1];
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const std::uint32_t count = end - begin;
    // Grown only: resize() value-initialises, a call per row that cost ~2 % of a small scene.
    if (row.size() < count) row.resize(count);
    int face_touches = 0;
    for (std::uint32_t k = begin; k < end; ++k) {
      Candidate& cand = row[k - begin];
      const int global = static_cast<int>(table_.partners[k]);
      int m = 0;
      while (m + 1 < static_cast<int>(meshes_.size()) &&
             global >= mesh_offsets_[static_cast<std::size_t>(m) + 1])
        ++m;
      cand.mesh_index = m;
      cand.tri = global - mesh_offsets_[static_cast<std::size_t>(m)];
      MeshSurface& ms = *meshes_[static_cast<std::size_t>(m)];
      const double reach = ms.moving() ? skin : 0.0;
      const bool near = mesh::closest_point(ms.mesh(), cand.tri, xi, ri, cand.c, reach);
      if constexpr (!Report)
        if (near && reach > 0.0) ms.note_in_reach();
      cand.touching = near && cand.c.distance < 0.0;
      cand.keep = cand.touching;
      face_touches += cand.touching && cand.c.feature == mesh::feature_face;
    }
    if (face_touches >= 2) {
      // A sphere on a flat patch touches the coplanar triangles around a shared edge or
      // corner with one face contact: keep one, preferring the one whose history continues.
      for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t a = 0; a < count; ++a) {
          Candidate& ca = row[a];
          if (!ca.keep || ca.c.feature != mesh::feature_face) continue;
          const bool live = hs > 0 && table_.live(begin + a);
          if ((pass == 0) != live) continue;
          for (std::uint32_t b = 0; b < count; ++b) {
            if (b == a) continue;
            Candidate& cb = row[b];
            if (!cb.keep || cb.c.feature != mesh::feature_face || cb.mesh_index != ca.mesh_index)
              continue;
            if (!meshes_[static_cast<std::size_t>(ca.mesh_index)]->mesh().are_coplanar_neighbours(
                    ca.tri, cb.tri))
              continue;
            cb.keep = false;
          }
        }
      }
    }
    if constexpr (hs > 0) {
      if (update_history) {
        for (std::uint32_t k = begin; k < end; ++k) {
          Candidate& cand = row[k - begin];
          if (cand.keep || !table_.live(k)) continue;
          double* hist = table_.history.data() + static_cast<std::size_t>(k) * hs;
          // Sliding off onto a coplanar neighbour carries the shear history along.
          if (!cand.touching) {
            const mesh::TriMesh& tm = meshes_[static_cast<std::size_t>(cand.mesh_index)]->mesh();
            for (std::uint32_t b = begin; b < end; ++b) {
              const Candidate& cb = row[b - begin];
              if (!cb.keep || cb.c.feature != mesh::feature_face ||
                  cb.mesh_index != cand.mesh_index)
                continue;
              if (table_.live(b) || !tm.are_coplanar_neighbours(cand.tri, cb.tri)) continue;
              std::copy_n(hist, hs, table_.history.data() + static_cast<std::size_t>(b) * hs);
              break;
            }
          }
          contact::clear_history(hist, hs);
        }
      }
    }
    for (std::uint32_t k = begin; k < end; ++k) {
      Candidate& cand = row[k - begin];
      if (!cand.keep) continue;
      ++touching;
      MeshSurface& ms = *meshes_[static_cast<std::size_t>(cand.mesh_index)];
      const mesh::TriMesh& tm = ms.mesh();
      double* hist = hs > 0 ? table_.history.data() + static_cast<std::size_t>(k) * hs : nullptr;
      const double dist = ri + cand.c.distance;  // centre to the closest point
      // A centre exactly on the triangle has no direction to the closest point: push it out
      // along the face normal instead of dividing 0 by 0.
      const Vec3 n = dist > 0.0 ? cand.c.delta * (-1.0 / dist) : tm.face(cand.tri).normal;
      g = contact::wall_geometry(n, -cand.c.distance, dist, ri, p.mass[i],
                                 p.v[i] - tm.velocity_at(cand.tri, cand.c.bary), p.omega[i]);
      const contact::PairCoeffs& c = coeffs[(p.type[i] - 1) * ntypes + (ms.type() - 1)];
      sink(ms, cand.mesh_index, cand.tri, i, xi + cand.c.delta, g, c, hist, res);
    }
  }
  if constexpr (!Report) touching_ = touching;
}

template <class Law>
void WallGran::mesh_forces(core::Simulation& sim, bool update_history) {
  core::Particles& p = sim.particles;
  const double dt = sim.dt;
  const double stiff_dt2 = core::guard_step(sim, update_history) ? dt * dt : 0.0;
  // At set-up x - dt·v is no earlier position: no crossing test.
  const double cross_dt = update_history ? dt : 0.0;
  mesh_contacts<Law, false>(sim, update_history,
                            [&](MeshSurface& ms, int, int tri, std::uint32_t i, const Vec3& point,
                                const contact::ContactGeometry& g, const contact::PairCoeffs& c,
                                double* hist, contact::ContactResult& res) {
                              Law::evaluate(params_.settings, c, g, dt, hist, update_history, res);
                              // The guard, as in primitive_forces.
                              if (std::max(cross_dt * dot(g.v_rel, g.n) - g.dist,
                                           res.kn * stiff_dt2 - 4.0 * g.m_eff) > 0.0) [[unlikely]] {
                                const double vn = dot(g.v_rel, g.n);
                                if (cross_dt * vn > g.dist)
                                  stop_at_crossing(sim, i, g.dist, vn, tri);
                                stop_at_unstable(sim, i, res.kn, g.delta_n, vn, tri);
                              }
                              p.f[i] += res.force_i;
                              if constexpr (Law::makes_torque) p.torque[i] += res.torque_i;
                              if (ms.stress_enabled() && (p.mask[i] & ms.groupbit))
                                ms.add_contact(tri, res.force_i, point, res.kn, res.gamma_n);
                            });
}

bool WallGran::walls_face(int dim, bool high, const Vec3& x, double mid) const {
  if (!params_.is_mesh) {
    const int kind = static_cast<int>(params_.primitive);
    if (kind >= 3) return kind - 3 != dim;  // a cylinder closes the two other axes
    return kind == dim && (high ? params_.position > mid : params_.position < mid);
  }
  for (const MeshSurface* m : meshes_) {
    Vec3 lo, hi;
    if (!m->bounds(lo, hi) || (high ? hi[dim] <= mid : lo[dim] >= mid)) continue;
    bool covers = true;  // the mesh spans x in the two other coordinates
    for (int d = 0; d < 3; ++d)
      if (d != dim) covers = covers && x[d] >= lo[d] && x[d] <= hi[d];
    if (covers) return true;
  }
  return false;
}

void WallGran::report_wall_contacts(core::Simulation& sim, const core::WallContactVisitor& visit) {
  if (!params_.is_mesh) return;
  const core::Particles& p = sim.particles;
  const double dt = sim.dt;
  double history[6];
  core::WallContactReport out;
  contact::with_contact_law<true>(params_.settings, [&]<class Law>() {
    // Without updating history (a copy, so the table stays as the step left it).
    mesh_contacts<Law, true>(
        sim, false,
        [&](MeshSurface& ms, int mesh_index, int tri, std::uint32_t i, const Vec3& point,
            const contact::ContactGeometry& g, const contact::PairCoeffs& c, double* hist,
            contact::ContactResult& res) {
          constexpr int lhs = Law::history_size;
          if constexpr (lhs > 0) std::copy_n(hist, lhs, history);
          Law::evaluate(params_.settings, c, g, dt, lhs > 0 ? history : nullptr, false, res);
          out.mesh_index = mesh_index;
          out.tri = tri;
          out.i = i;
          out.contact_point = point;
          out.wall_velocity = p.v[i] - g.v_rel;
          out.force_i = res.force_i;
          out.torque_i = res.torque_i;
          out.history = lhs > 0 ? history : nullptr;
          out.dist = g.dist;
          (void)ms;
          visit(out);
        });
  });
}

void WallGran::compute(core::Simulation& sim, bool update_history) {
  if (!params_.is_mesh) {
    compute_primitive(sim, update_history);  // wall_gran_primitive.cpp
    return;
  }
  contact::with_contact_law<true>(params_.settings,
                                  [&]<class Law>() { mesh_forces<Law>(sim, update_history); });
}

void WallGran::write_restart(core::StateWriter& out) const {
  out.put_bool(params_.is_mesh);
  const int hs = table_.history_size;
  out.put_i32(hs);
  out.put_u64(params_.mesh_ids.size());
  for (const auto& mid : params_.mesh_ids) {
    out.put_string(mid);
    const auto* m = dynamic_cast<const MeshSurface*>(sim_->find_fix(mid));
    out.put_i32(m ? m->mesh().size() : -1);
  }
  // Owners are local indices at the last neighbour build.
  const core::Particles& p = sim_->particles;
  const std::vector<core::ParticleId>& at_build =
      sim_->neighbor.ids_at_build.empty() ? p.id : sim_->neighbor.ids_at_build;
  std::vector<core::ParticleId> ids;
  std::vector<std::uint32_t> partners;
  std::vector<double> history;
  if (hs > 0 && table_.history.size() == table_.entries() * static_cast<std::size_t>(hs)) {
    for (std::size_t r = 0; r < table_.rows(); ++r) {
      const std::uint32_t owner = table_.owner_of_row(r);
      if (owner >= at_build.size() || p.index_of(at_build[owner]) < 0) continue;
      for (std::size_t k = table_.offsets[r]; k < table_.offsets[r + 1]; ++k) {
        if (!table_.live(k)) continue;
        ids.push_back(at_build[owner]);
        partners.push_back(table_.partners[k]);
        const double* h = table_.history.data() + k * static_cast<std::size_t>(hs);
        history.insert(history.end(), h, h + hs);
      }
    }
  }
  out.put_u64(ids.size());
  out.put_raw(ids.data(), ids.size() * sizeof(core::ParticleId));
  out.put_raw(partners.data(), partners.size() * sizeof(std::uint32_t));
  out.put_raw(history.data(), history.size() * sizeof(double));
}

void WallGran::read_restart(core::StateReader& in, int version) {
  if (version != 1)
    io_error(fmt::format("{}: wall/gran section version {} is newer than this servodem reads (1)",
                         in.what(), version));
  const std::string name = fmt::format("fix {} wall/gran", id);
  const bool was_mesh = in.get_bool();
  if (was_mesh != params_.is_mesh)
    setup_error(
        fmt::format("{}: the restart file holds the state of a {} wall under this ID, but it is "
                    "now defined as a "
                    "{} wall; redefine it as before or use another fix ID",
                    name, was_mesh ? "mesh" : "primitive", params_.is_mesh ? "mesh" : "primitive"),
        defined_at);
  const int hs = in.get_i32();
  if (hs != params_.settings.history_size())
    setup_error(fmt::format("{}: the restart file holds {} history value(s) per contact, the "
                            "redefined contact model "
                            "keeps {}; redefine the wall with the same model words",
                            name, hs, params_.settings.history_size()),
                defined_at);
  const std::uint64_t nmesh = in.get_count(12);
  if (nmesh != params_.mesh_ids.size())
    setup_error(fmt::format("{}: the restart file holds a wall with {} mesh(es), now it has {}",
                            name, nmesh, params_.mesh_ids.size()),
                defined_at);
  for (std::size_t k = 0; k < nmesh; ++k) {
    const std::string mid = in.get_string();
    const int ntri = in.get_i32();
    if (mid != params_.mesh_ids[k])
      setup_error(fmt::format("{}: mesh {} was '{}' in the restart file, now it is '{}'", name,
                              k + 1, mid, params_.mesh_ids[k]),
                  defined_at);
    const auto* m = dynamic_cast<const MeshSurface*>(sim_->find_fix(mid));
    if (m && m->mesh().size() != ntri)
      setup_error(fmt::format("{}: mesh '{}' had {} triangle(s) when the restart file was written, "
                              "now fix {} has {} "
                              "(another mesh file?); the stored contact history cannot be matched",
                              name, mid, ntri, mid, m->mesh().size()),
                  m->defined_at);
  }
  const std::size_t entry_bytes = sizeof(core::ParticleId) + sizeof(std::uint32_t) +
                                  sizeof(double) * static_cast<std::size_t>(hs);
  const std::uint64_t count = in.get_count(entry_bytes);
  if (in.remaining() != count * entry_bytes)
    io_error(fmt::format("{}: {} bytes for {} wall contacts", in.what(), in.remaining(), count));
  std::vector<core::ParticleId> ids(count);
  std::vector<std::uint32_t> partners(count);
  std::vector<double> history(count * static_cast<std::size_t>(hs));
  in.get_raw(ids.data(), ids.size() * sizeof(core::ParticleId));
  in.get_raw(partners.data(), partners.size() * sizeof(std::uint32_t));
  in.get_raw(history.data(), history.size() * sizeof(double));
  int triangles = 0;
  for (const auto& mid : params_.mesh_ids)
    if (const auto* m = dynamic_cast<const MeshSurface*>(sim_->find_fix(mid)))
      triangles += m->mesh().size();
  // The table in the current local order; the first neighbour build transfers it.
  std::vector<std::pair<std::uint64_t, std::size_t>> order;  // (owner << 32 | partner, entry)
  order.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::int64_t i = sim_->particles.index_of(ids[k]);
    if (i < 0)
      io_error(fmt::format("{}: a wall contact of particle id {}, which the file does not hold",
                           in.what(), ids[k]));
    if (params_.is_mesh ? partners[k] >= static_cast<std::uint32_t>(triangles) : partners[k] != 0)
      io_error(
          fmt::format("{}: a wall contact with triangle {} out of range", in.what(), partners[k]));
    order.emplace_back((static_cast<std::uint64_t>(i) << 32) | partners[k], k);
  }
  std::sort(order.begin(), order.end());
  table_.clear();
  table_.dense = false;
  table_.history_size = hs;
  for (std::size_t e = 0; e < order.size(); ++e) {
    const auto owner = static_cast<std::uint32_t>(order[e].first >> 32);
    if (e > 0 && order[e].first == order[e - 1].first)
      io_error(fmt::format("{}: the wall contact of particle id {} appears twice", in.what(),
                           ids[order[e].second]));
    if (table_.owners.empty() || table_.owners.back() != owner) {
      if (!table_.owners.empty())
        table_.offsets.push_back(static_cast<std::uint32_t>(table_.partners.size()));
      table_.owners.push_back(owner);
    }
    table_.partners.push_back(static_cast<std::uint32_t>(order[e].first & 0xffffffffu));
    const double* h = history.data() + order[e].second * static_cast<std::size_t>(hs);
    table_.history.insert(table_.history.end(), h, h + hs);
  }
  if (!table_.owners.empty())
    table_.offsets.push_back(static_cast<std::uint32_t>(table_.partners.size()));
}

std::unique_ptr<core::Fix> make_wall_gran(FixArgs& a) {
  auto params = parse_wall_gran(a);
  return std::make_unique<WallGran>(a, std::move(params));
}

}  // namespace servodem::fix
