#include "compute/pair_gran_local.h"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "util/error.h"

namespace servodem::compute {

int GranLocalParams::columns() const {
  return 6 * pos + 6 * vel + 3 * id + 3 * force + 3 * force_normal + 3 * force_tangential +
         3 * torque + (history ? history_size : 0) + contact_area + delta;
}

GranLocalOffsets GranLocalParams::offsets() const {
  GranLocalOffsets o;
  int at = 0;
  const auto place = [&](bool on, int& offset, int width) {
    if (!on) return;
    offset = at;
    at += width;
  };
  place(pos, o.pos, 6);
  place(vel, o.vel, 6);
  place(id, o.id, 3);
  place(force, o.force, 3);
  place(force_normal, o.force_normal, 3);
  place(force_tangential, o.force_tangential, 3);
  place(torque, o.torque, 3);
  place(history && history_size > 0, o.history, history_size);
  place(contact_area, o.contact_area, 1);
  place(delta, o.delta, 1);
  return o;
}

namespace {

/// The mesh wall fix a wall/gran/local compute reports: the last one defined (LIGGGHTS).
core::Fix* last_mesh_wall(const core::Simulation& sim) {
  core::Fix* found = nullptr;
  for (const auto& f : sim.fixes)
    if (f->is_mesh_wall()) found = f.get();
  return found;
}

/// Appends a vector; + 0.0 turns -0 into 0, which LIGGGHTS prints for a zero component.
void put3(std::vector<double>& rows, const Vec3& v) {
  rows.push_back(v.x + 0.0);
  rows.push_back(v.y + 0.0);
  rows.push_back(v.z + 0.0);
}

/// The parts of `force` along and across the unit vector `n`.
void split(const Vec3& force, const Vec3& n, Vec3& normal, Vec3& tangential) {
  normal = n * dot(force, n);
  tangential = force - normal;
}

}  // namespace

GranLocalParams parse_gran_local(ComputeArgs& a, bool wall) {
  GranLocalParams p;
  p.wall = wall;
  const char* style = wall ? "wall/gran/local" : "pair/gran/local";
  if (!a.args.done())
    p.pos = p.vel = p.id = p.force = p.torque = p.history = p.contact_area = false;
  static const std::vector<std::string> keywords = {
      "pos",    "vel",     "id",          "force", "force_normal", "force_tangential",
      "torque", "history", "contactArea", "delta", "heatFlux"};
  while (!a.args.done()) {
    const std::string k = a.args.choice(fmt::format("a compute {} keyword", style), keywords);
    if (k == "pos") p.pos = true;
    if (k == "vel") p.vel = true;
    if (k == "id") p.id = true;
    if (k == "force") p.force = true;
    if (k == "force_normal") p.force_normal = true;
    if (k == "force_tangential") p.force_tangential = true;
    if (k == "torque") p.torque = true;
    if (k == "history") p.history = true;
    if (k == "contactArea") p.contact_area = true;
    if (k == "delta") p.delta = true;
    if (k == "heatFlux")
      a.args.fail(a.args.previous(),
                  fmt::format("compute {} heatFlux needs fix heat/gran/conduction, which "
                              "servodem does not have",
                              style));
  }
  // LIGGGHTS 3.8 refuses these computes once the step is past 0 (its contact lists register
  // them at set-up): a script defining one later would stop there, so it stops here too.
  if (a.sim.step > 0)
    a.args.fail(a.style,
                fmt::format("compute {} must be defined before the first run (at step 0; this "
                            "is step {}), as LIGGGHTS 3.8 requires: move the line up",
                            style, a.sim.step));
  if (wall) {
    const core::Fix* f = last_mesh_wall(a.sim);
    if (!f)
      a.args.fail(a.style,
                  "compute wall/gran/local requires a fix wall/gran on one or more meshes, "
                  "defined before the compute");
    for (const auto& c : a.sim.computes)
      if (c->style == "wall/gran/local")
        a.args.fail(a.style, fmt::format("fix {} wall/gran allows only one compute "
                                         "wall/gran/local ('{}' is one)",
                                         f->id, c->id));
    p.wall_fix = f->id;
    p.history_size = f->wall_history_size();
  } else {
    if (!a.sim.pair)
      a.args.fail(a.style,
                  "compute pair/gran/local: no pair style is defined (define "
                  "pair_style gran before the compute)");
    for (const auto& c : a.sim.computes)
      if (c->style == "pair/gran/local")
        a.args.fail(a.style, fmt::format("pair gran allows only one compute pair/gran/local "
                                         "('{}' is one)",
                                         c->id));
    p.history_size = a.sim.pair->history_size();
  }
  if (p.history && p.history_size == 0)
    a.args.fail(a.style,
                fmt::format("compute {} cannot write history values: the {} keeps none (its "
                            "model has no tangential history or rolling spring); list the "
                            "keywords without 'history'",
                            style, wall ? "wall" : "pair style"));
  return p;
}

void ComputeGranLocal::init(core::Simulation& sim) {
  if (params_.wall) {
    const core::Fix* f = last_mesh_wall(sim);
    if (!f)
      setup_error("compute wall/gran/local: no fix wall/gran on meshes is defined any more",
                  defined_at);
    if (f->wall_history_size() != params_.history_size)
      setup_error(fmt::format("compute wall/gran/local: fix {} keeps {} history value(s) per "
                              "contact, {} when the compute was defined",
                              f->id, f->wall_history_size(), params_.history_size),
                  defined_at);
    params_.wall_fix = f->id;
  } else {
    if (!sim.pair) setup_error("compute pair/gran/local: no pair style is defined", defined_at);
    if (sim.pair->history_size() != params_.history_size)
      setup_error(fmt::format("compute pair/gran/local: the pair style keeps {} history "
                              "value(s) per contact, {} when the compute was defined",
                              sim.pair->history_size(), params_.history_size),
                  defined_at);
  }
}

const std::vector<double>& ComputeGranLocal::local_rows(core::Simulation& sim) {
  // Two outputs of one step share one evaluation; between runs a command may have changed
  // the state without a step, so evaluate again.
  if (sim.running && rows_step_ == sim.step && rows_particles_ == sim.particles.size())
    return rows_;
  rows_.clear();
  if (params_.wall) {
    core::Fix* f = sim.find_fix(params_.wall_fix);
    if (!f || !f->is_mesh_wall())
      setup_error(fmt::format("compute wall/gran/local: fix {} no longer exists", params_.wall_fix),
                  defined_at);
    f->report_wall_contacts(sim, [&](const core::WallContactReport& c) { add_wall(sim, c); });
  } else {
    if (!sim.pair || !sim.pair->report_contacts(
                         sim, [&](const core::PairContactReport& c) { add_pair(sim, c); }))
      setup_error("compute pair/gran/local: the pair style cannot report its contacts", defined_at);
  }
  rows_step_ = sim.step;
  rows_particles_ = sim.particles.size();
  return rows_;
}

void ComputeGranLocal::add_pair(const core::Simulation& sim, const core::PairContactReport& c) {
  const core::Particles& p = sim.particles;
  if (!(p.mask[c.i] & groupbit) || !(p.mask[c.j] & groupbit)) return;
  const GranLocalParams& q = params_;
  if (q.pos) put3(rows_, p.x[c.i]), put3(rows_, p.x[c.j]);
  if (q.vel) put3(rows_, p.v[c.i]), put3(rows_, p.v[c.j]);
  if (q.id) {
    rows_.push_back(static_cast<double>(p.id[c.i]));
    rows_.push_back(static_cast<double>(p.id[c.j]));
    rows_.push_back(c.periodic ? 1.0 : 0.0);
  }
  if (q.force) put3(rows_, c.force_i);
  // i to j (the image of j across a periodic boundary), as LIGGGHTS' ghost positions give it.
  Vec3 d = p.x[c.j] - p.x[c.i];
  if (c.periodic) core::minimum_image(d, sim.box);
  const double r = std::sqrt(norm2(d));
  if (q.force_normal || q.force_tangential) {
    Vec3 fn, ft;
    split(c.force_i, d * (1.0 / r), fn, ft);
    if (q.force_normal) put3(rows_, fn);
    if (q.force_tangential) put3(rows_, ft);
  }
  if (q.torque) put3(rows_, c.torque_i);
  if (q.history)
    for (int k = 0; k < q.history_size; ++k) rows_.push_back(c.history ? c.history[k] : 0.0);
  const double ri = p.radius[c.i], rj = p.radius[c.j];
  if (q.contact_area) {
    // The area of the circle where the two spheres' surfaces cross [m^2].
    const double rsq = r * r;
    rows_.push_back(-std::numbers::pi / 4.0 *
                    ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / rsq);
  }
  if (q.delta) rows_.push_back(ri + rj - r);
}

void ComputeGranLocal::add_wall(const core::Simulation& sim, const core::WallContactReport& c) {
  const core::Particles& p = sim.particles;
  if (!(p.mask[c.i] & groupbit)) return;
  const GranLocalParams& q = params_;
  if (q.pos) put3(rows_, c.contact_point), put3(rows_, p.x[c.i]);
  if (q.vel) put3(rows_, c.wall_velocity), put3(rows_, p.v[c.i]);
  if (q.id) {
    rows_.push_back(static_cast<double>(c.mesh_index));
    rows_.push_back(static_cast<double>(c.tri));
    rows_.push_back(static_cast<double>(p.id[c.i]));
  }
  if (q.force) put3(rows_, c.force_i);
  if (q.force_normal || q.force_tangential) {
    const Vec3 d = c.contact_point - p.x[c.i];
    Vec3 fn, ft;
    split(c.force_i, d * (1.0 / std::sqrt(norm2(d))), fn, ft);
    if (q.force_normal) put3(rows_, fn);
    if (q.force_tangential) put3(rows_, ft);
  }
  if (q.torque) put3(rows_, c.torque_i);
  if (q.history)
    for (int k = 0; k < q.history_size; ++k) rows_.push_back(c.history ? c.history[k] : 0.0);
  const double r = p.radius[c.i];
  if (q.contact_area) rows_.push_back((r * r - c.dist * c.dist) * std::numbers::pi);
  if (q.delta) rows_.push_back(r - c.dist);
}

std::unique_ptr<core::Compute> make_pair_gran_local(ComputeArgs& a) {
  return std::make_unique<ComputeGranLocal>(a.id, a.groupbit, parse_gran_local(a, false));
}

}  // namespace servodem::compute
