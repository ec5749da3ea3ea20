#include "core/simulation.h"

#include <unordered_map>

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/lost_particle.h"
#include "util/error.h"
#include "util/stop_request.h"

namespace servodem::core {

std::uint32_t GroupTable::bit(const std::string& name) const {
  if (name.empty()) return 0;  // free bits are named ""
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return 1u << k;
  return 0;
}

std::uint32_t GroupTable::define(const std::string& name) {
  if (const std::uint32_t b = bit(name)) return b;
  for (std::size_t k = 1; k < names_.size(); ++k)
    if (names_[k].empty()) {
      names_[k] = name;
      return 1u << k;
    }
  if (names_.size() >= 32)
    setup_error(fmt::format("too many groups (32 at most) when defining '{}'", name));
  names_.push_back(name);
  return 1u << (names_.size() - 1);
}

void GroupTable::remove(const std::string& name) {
  for (std::size_t k = 1; k < names_.size(); ++k)
    if (names_[k] == name) names_[k].clear();
  while (names_.size() > 1 && names_.back().empty()) names_.pop_back();
}

void Simulation::set_timestep(double new_dt) {
  // Keep time continuous across a change of dt, as LIGGGHTS does. The same dt again (a
  // script after read_restart) keeps the time base, so time prints the same digits.
  if (new_dt != dt) {
    atime = time();
    atimestep = step;
  }
  dt = new_dt;
  dt_set = true;
}

Fix* Simulation::find_fix(const std::string& fix_id) const {
  for (const auto& f : fixes)
    if (f->id == fix_id) return f.get();
  return nullptr;
}

Compute* Simulation::find_compute(const std::string& compute_id) const {
  for (const auto& c : computes)
    if (c->id == compute_id) return c.get();
  return nullptr;
}

const GlobalProperty* Simulation::find_property(const std::string& name) const {
  auto it = properties.find(name);
  return it == properties.end() ? nullptr : &it->second;
}

double Simulation::max_radius() const {
  double r = 0.0;
  for (double ri : particles.radius) r = std::max(r, ri);
  return r;
}

double Simulation::min_radius() const {
  if (particles.empty()) return 0.0;
  double r = particles.radius[0];
  for (double ri : particles.radius) r = std::min(r, ri);
  return r;
}

void Simulation::prepare_stage_lists() {
  initial_integrate_.clear();
  pre_exchange_.clear();
  pre_force_.clear();
  post_force_.clear();
  final_integrate_.clear();
  end_of_step_.clear();
  for (const auto& f : fixes) {
    const unsigned s = f->stages();
    if (s & stage_initial_integrate) initial_integrate_.push_back(f.get());
    if (s & stage_pre_exchange) pre_exchange_.push_back(f.get());
    if (s & stage_pre_force) pre_force_.push_back(f.get());
    if (s & stage_post_force) post_force_.push_back(f.get());
    if (s & stage_final_integrate) final_integrate_.push_back(f.get());
    if (s & stage_end_of_step) end_of_step_.push_back(f.get());
  }
}

void Simulation::update_shrink_wrap() {
  if (!box.any_shrink_wrapped()) return;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool any = false;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], particles.x[i][d]);
      hi[d] = std::max(hi[d], particles.x[i][d]);
    }
    any = true;
  }
  for (const auto& f : fixes) {
    Vec3 flo, fhi;
    if (!f->bounds(flo, fhi)) continue;
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], flo[d]);
      hi[d] = std::max(hi[d], fhi[d]);
    }
    any = true;
  }
  if (!any) return;
  for (int d = 0; d < 3; ++d) {
    // Pad as LIGGGHTS does (1e-4 of the box length) so particles on the bound stay inside.
    const double pad = 1e-4 * std::max(hi[d] - lo[d], box.initial_hi[d] - box.initial_lo[d]);
    if (box.shrink_wrapped(d, 0)) {
      box.lo[d] = lo[d] - pad;
      if (box.boundary[d][0] == BoundaryStyle::shrink_min)
        box.lo[d] = std::min(box.lo[d], box.initial_lo[d]);
    }
    if (box.shrink_wrapped(d, 1)) {
      box.hi[d] = hi[d] + pad;
      if (box.boundary[d][1] == BoundaryStyle::shrink_min)
        box.hi[d] = std::max(box.hi[d], box.initial_hi[d]);
    }
  }
}

namespace {

// Zeroes the history of the entries of `table` (old local indices, mapped by `remap`) whose
// particles do not touch at the current positions, so they do not cross the rebuild.
void clear_separated(ContactTable& table, const IndexRemap& remap, const Particles& p,
                     const Box& box) {
  const std::size_t hs = static_cast<std::size_t>(table.history_size);
  const bool periodic = box.any_periodic();
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::uint32_t old_i = table.owner_of_row(r);
    const std::int64_t i = remap.order_changed ? remap.map(old_i) : old_i;
    for (std::size_t k = table.offsets[r]; k < table.offsets[r + 1]; ++k) {
      const std::uint32_t old_j = table.partners[k];
      const std::int64_t j = remap.order_changed ? remap.map(old_j) : old_j;
      if (i < 0 || j < 0) continue;  // a particle that is gone takes its history along
      Vec3 d = p.x[static_cast<std::size_t>(i)] - p.x[static_cast<std::size_t>(j)];
      if (periodic) minimum_image(d, box);
      const double radsum =
          p.radius[static_cast<std::size_t>(i)] + p.radius[static_cast<std::size_t>(j)];
      if (norm2(d) >= radsum * radsum)
        std::fill_n(table.history.begin() + static_cast<std::ptrdiff_t>(k * hs), hs, 0.0);
    }
  }
}

}  // namespace

void Simulation::rebuild_neighbors(bool drop_separated_history, bool restart_skin_check) {
  update_shrink_wrap();
  // Only the live history crosses the rebuild; the new list is built into the old one's
  // storage, so memory holds one pair list, not two (about 200 bytes per particle in a bed).
  previous_pair_contacts = live_entries(pair_contacts);
  pair_contacts.history_size = pair ? pair->history_size() : 0;
  neighbor.settings.pair_reach_factor = pair ? pair->reach_factor() : 1.0;
  IndexRemap remap;
  remap.order_changed = order_changed_;
  remap.restarts_skin_check = restart_skin_check;
  const std::vector<ParticleId>& old_ids = neighbor.ids_at_build;
  remap.particle = [this, &old_ids](std::uint32_t old_index) -> std::int64_t {
    return old_index < old_ids.size() ? particles.index_of(old_ids[old_index]) : -1;
  };
  // The same map as a table, looked up once per old particle rather than once per entry of
  // each table that carries history across (pairs, walls).
  std::vector<std::int64_t> old_to_new;
  if (order_changed_) {
    old_to_new.resize(old_ids.size());
    for (std::size_t k = 0; k < old_ids.size(); ++k) old_to_new[k] = particles.index_of(old_ids[k]);
    remap.old_to_new = &old_to_new;
  }
  // LIGGGHTS 3.8 (contact_distance_factor 1): a pair that separated keeps its history while
  // the list lasts, and a rebuild inside a run carries only the pairs touching now. A run's
  // first build carries every live entry, so a run continued from a restart file (which
  // holds those entries) is the uninterrupted run.
  if (drop_separated_history && neighbor.settings.history_until_rebuild())
    clear_separated(previous_pair_contacts, remap, particles, box);
  neighbor.build(particles, box, max_radius(), pair_contacts, pair != nullptr);
  remap.partners_are_particles = true;
  transfer_history(previous_pair_contacts, pair_contacts, remap);
  previous_pair_contacts = ContactTable{};
  remap.partners_are_particles = false;
  for (const auto& f : fixes) f->after_rebuild(*this, remap);
  if (restart_skin_check)
    neighbor.record_build(particles, box, step);
  else
    neighbor.ids_at_build = particles.id;  // the list's order, for the next transfer
  order_changed_ = false;
  rebuild_requested_ = false;
  // Counted as LIGGGHTS counts them: rebuilds inside the run, not the set-up or a sort's.
  if (running && restart_skin_check) ++run_neighbor_builds;
}

void Simulation::compute_forces(bool update_history) {
  const std::size_t n = particles.size();
  std::fill(particles.f.begin(), particles.f.begin() + static_cast<std::ptrdiff_t>(n), Vec3{});
  std::fill(particles.torque.begin(), particles.torque.begin() + static_cast<std::ptrdiff_t>(n),
            Vec3{});
  for (Fix* f : pre_force_) f->pre_force(*this);
  auto t0 = std::chrono::steady_clock::now();
  if (pair) pair->compute(*this, update_history);
  auto t1 = std::chrono::steady_clock::now();
  if (update_history) {
    for (Fix* f : post_force_) f->post_force(*this);
  } else {
    for (Fix* f : post_force_) f->setup_force(*this);
  }
  auto t2 = std::chrono::steady_clock::now();
  timing.pair += std::chrono::duration<double>(t1 - t0).count();
  timing.walls += std::chrono::duration<double>(t2 - t1).count();
}

void Simulation::remove_particles(const std::vector<char>& remove) {
  particles.remove_if_flagged(remove);
  order_changed_ = true;
  rebuild_requested_ = true;
}

void Simulation::renumber_particles(const std::vector<ParticleId>& new_ids) {
  std::unordered_map<ParticleId, ParticleId> to_new;
  to_new.reserve(new_ids.size());
  for (std::size_t i = 0; i < new_ids.size(); ++i) to_new[particles.id[i]] = new_ids[i];
  // A particle removed since the build gets id 0, which no particle has.
  const auto new_id = [&to_new](std::int64_t old) -> std::int64_t {
    const auto it = to_new.find(old);
    return it == to_new.end() ? 0 : it->second;
  };
  for (ParticleId& pid : neighbor.ids_at_build) pid = new_id(pid);
  particles.renumber(new_ids);
  for (const auto& f : fixes) f->ids_renumbered(new_id);
  order_changed_ = true;
  rebuild_requested_ = true;
}

namespace {

/// Stops the run for particle i, which the boundary pass (or the set-up force check) found
/// with a non-finite position, velocity or force. `force_step` is the step the forces were
/// computed at. The message quotes the figures itself: a run that began without particles
/// printed no "Time step:" line.
[[noreturn]] void report_non_finite(const Particles& p, std::size_t i, std::int64_t step,
                                    std::int64_t force_step, double dt) {
  const Vec3& fi = p.f[i];
  // The force first: a non-finite one has already spoilt the velocity in this step's kick.
  if (!std::isfinite(fi.x + fi.y + fi.z))
    runtime_error(fmt::format(
        "particle {} got a non-finite force at step {}: a contact without a defined normal "
        "(e.g. a sphere and a wall at the same centre) or a non-finite input (radius {:.4g} m, "
        "mass {:.4g} kg, time step {:.4g} s)",
        p.id[i], force_step, p.radius[i], p.mass[i], dt));
  runtime_error(fmt::format(
      "particle {} has a non-finite position or velocity at step {} (radius {:.4g} m, mass "
      "{:.4g} kg, time step {:.4g} s): the time step is probably too large for the contact "
      "stiffness (see fix check/timestep/gran), or particles were created overlapping",
      p.id[i], step, p.radius[i], p.mass[i], dt));
}

/// One sum catches NaN and infinity in any of the nine components (|NaN| <= max is false).
inline bool finite_state(const Vec3& x, const Vec3& v, const Vec3& f) {
  const double sum = x.x + x.y + x.z + v.x + v.y + v.z + f.x + f.y + f.z;
  return std::abs(sum) <= std::numeric_limits<double>::max();
}

/// a − a: +0 for a finite a, NaN for ±inf and NaN; a sum of them is 0 exactly when every term
/// is finite (a sum of the values could overflow), in any order, so it can be taken in lanes.
inline double finite_probe(const Vec3& a) { return (a.x - a.x) + (a.y - a.y) + (a.z - a.z); }

/// Over all particles: whether any position, velocity or force component is not finite (the
/// probe sum is not 0) and whether any position is outside [lo, hi] in some coordinate.
void scan_state(const Vec3* x, const Vec3* v, const Vec3* f, std::size_t n, const Vec3& lo,
                const Vec3& hi, bool& any_nonfinite, bool& any_outside) {
  std::size_t i = 0;
  double probe = 0.0;
  bool outside = false;
#if defined(__SSE2__)
  // Two particles a pass: their six coordinates are three packed pairs (x0 y0) (z0 x1) (y1 z1),
  // compared with the bounds in the same pattern. Particle arrays are dense Vec3s.
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  const __m128d lo0 = _mm_set_pd(lo.y, lo.x), lo1 = _mm_set_pd(lo.x, lo.z),
                lo2 = _mm_set_pd(lo.z, lo.y);
  const __m128d hi0 = _mm_set_pd(hi.y, hi.x), hi1 = _mm_set_pd(hi.x, hi.z),
                hi2 = _mm_set_pd(hi.z, hi.y);
  __m128d sum = _mm_setzero_pd(), out = _mm_setzero_pd();
  const auto probe3 = [](const Vec3* a) {
    const double* d = reinterpret_cast<const double*>(a);
    const __m128d a0 = _mm_loadu_pd(d), a1 = _mm_loadu_pd(d + 2), a2 = _mm_loadu_pd(d + 4);
    return _mm_add_pd(_mm_add_pd(_mm_sub_pd(a0, a0), _mm_sub_pd(a1, a1)), _mm_sub_pd(a2, a2));
  };
  for (; i + 2 <= n; i += 2) {
    sum = _mm_add_pd(sum, _mm_add_pd(probe3(x + i), _mm_add_pd(probe3(v + i), probe3(f + i))));
    const double* d = reinterpret_cast<const double*>(x + i);
    const __m128d p0 = _mm_loadu_pd(d), p1 = _mm_loadu_pd(d + 2), p2 = _mm_loadu_pd(d + 4);
    out = _mm_or_pd(out, _mm_or_pd(_mm_cmplt_pd(p0, lo0), _mm_cmpgt_pd(p0, hi0)));
    out = _mm_or_pd(out, _mm_or_pd(_mm_cmplt_pd(p1, lo1), _mm_cmpgt_pd(p1, hi1)));
    out = _mm_or_pd(out, _mm_or_pd(_mm_cmplt_pd(p2, lo2), _mm_cmpgt_pd(p2, hi2)));
  }
  probe = _mm_cvtsd_f64(sum) + _mm_cvtsd_f64(_mm_unpackhi_pd(sum, sum));
  outside = _mm_movemask_pd(out) != 0;
#endif
  for (; i < n; ++i) {
    probe += finite_probe(x[i]) + finite_probe(v[i]) + finite_probe(f[i]);
    outside |= (x[i].x < lo.x) | (x[i].x > hi.x) | (x[i].y < lo.y) | (x[i].y > hi.y) |
               (x[i].z < lo.z) | (x[i].z > hi.z);
  }
  any_nonfinite = !(probe == 0.0);
  any_outside = outside;
}

}  // namespace

bool Simulation::boundary_pass() {
  const std::size_t n = particles.size();
  // Bounds a particle may not cross: fixed sides only (others are ±inf, never crossed).
  Vec3 lo_fixed, hi_fixed;
  for (int d = 0; d < 3; ++d) {
    lo_fixed[d] = box.boundary[d][0] == BoundaryStyle::fixed ? box.lo[d] : -HUGE_VAL;
    hi_fixed[d] = box.boundary[d][1] == BoundaryStyle::fixed ? box.hi[d] : HUGE_VAL;
  }
  const bool periodic = box.any_periodic();
  const bool track_x_build = neighbor.x_at_build.size() == n;
  const Vec3* x = particles.x.data();
  const Vec3* v = particles.v.data();
  // A non-finite value stops the run before it reaches any output. Instability itself is
  // caught earlier, per contact, in the force passes (a contact beyond velocity Verlet's
  // stability limit, or one passing through); missed contacts cannot happen while the
  // half-skin check runs every step (the rebuild comes before this step's forces).
  const Vec3* f = particles.f.data();
  const auto healthy = [&](std::size_t i) {
    return finite_probe(x[i]) + finite_probe(v[i]) + finite_probe(f[i]) == 0.0;
  };
  const auto outside = [&](std::size_t i) {
    return (x[i].x < lo_fixed.x) | (x[i].x > hi_fixed.x) | (x[i].y < lo_fixed.y) |
           (x[i].y > hi_fixed.y) | (x[i].z < lo_fixed.z) | (x[i].z > hi_fixed.z);
  };
  // Branch-free over all particles; the rare hit is located in a second pass.
  bool any_nonfinite = false, any_outside = false;
  scan_state(x, v, f, n, lo_fixed, hi_fixed, any_nonfinite, any_outside);
  if (any_nonfinite)
    for (std::size_t i = 0; i < n; ++i)
      if (!healthy(i)) report_non_finite(particles, i, step, step - 1, dt);
  std::size_t first_lost = n;
  if (any_outside)
    for (std::size_t i = 0; i < n && first_lost == n; ++i)
      if (outside(i)) first_lost = i;
  if (periodic) {
    for (std::size_t i = 0; i < n; ++i) {
      Vec3& xi = particles.x[i];
      for (int d = 0; d < 3; ++d) {
        if (!box.periodic(d)) continue;
        const double len = box.length(d);
        // Wrap every step, not only at rebuilds, so the digits do not depend on rebuild timing.
        if (xi[d] < box.lo[d]) {
          xi[d] += len;
          particles.image[i][d] -= 1;
          if (track_x_build) neighbor.x_at_build[i][d] += len;
        } else if (xi[d] >= box.hi[d]) {
          xi[d] -= len;
          particles.image[i][d] += 1;
          if (track_x_build) neighbor.x_at_build[i][d] -= len;
        }
      }
    }
  }
  if (first_lost == n) return false;
  std::vector<char> lost(n, 0);
  std::int64_t count = 0;
  for (std::size_t i = first_lost; i < n; ++i) {
    const Vec3& xi = particles.x[i];
    const bool outside = (xi.x < lo_fixed.x) | (xi.x > hi_fixed.x) | (xi.y < lo_fixed.y) |
                         (xi.y > hi_fixed.y) | (xi.z < lo_fixed.z) | (xi.z > hi_fixed.z);
    lost[i] = outside ? 1 : 0;
    count += outside ? 1 : 0;
  }
  lost_particles += count;
  // The first loss of a run is described (which particle, which face, the likely cause),
  // whatever the policy: a silent loss is what costs users time.
  if (lost_policy == LostPolicy::error)
    runtime_error(fmt::format("{} (thermo_modify lost error; {} particle(s) lost at this step)",
                              describe_lost_particle(*this, first_lost), count));
  if (!loss_described_this_run) {
    loss_described_this_run = true;
    console.deferred_warning(fmt::format(
        "{}. {} particle(s) lost at this step; lost particles are removed and counted in the "
        "run summary ({}); 'thermo_modify lost error' stops at the first loss",
        describe_lost_particle(*this, first_lost), count,
        lost_policy == LostPolicy::warn
            ? "thermo_modify lost warn: later losses in this run get one line each"
            : "thermo_modify lost ignore, LIGGGHTS 3.8's default: this warning comes "
              "once per run"));
  } else if (lost_policy == LostPolicy::warn) {
    console.deferred_warning(
        fmt::format("lost {} particle(s) at step {} through a fixed boundary", count, step));
  }
  remove_particles(lost);
  return true;
}

void Simulation::sort_particles() {
  neighbor.bin(particles, box, max_radius());
  const std::vector<std::uint32_t> order = neighbor.grid.spatial_order();
  bool identity = true;
  for (std::size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == k;
  if (identity) return;
  particles.permute(order);
  // Positions at the last build move with their particles, so the skin check stays exact.
  if (neighbor.x_at_build.size() == order.size()) {
    std::vector<Vec3> moved(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) moved[k] = neighbor.x_at_build[order[k]];
    neighbor.x_at_build.swap(moved);
  }
  order_changed_ = true;
}

void Simulation::setup_run(const RunOptions& options) {
  if (!box.defined)
    setup_error("run: no simulation box; define one with create_box or read_data first");
  if (pair) pair->init(*this);
  for (const auto& f : fixes) f->init(*this);
  for (const auto& c : computes) c->init(*this);
  prepare_stage_lists();
  tally_pair_virial = false;
  for (const auto& c : computes) tally_pair_virial = tally_pair_virial || c->needs_pair_virial();
  // A stress/atom defined since the last force pass: the setup pass tallies its virial.
  if (tally_pair_virial && pair && pair_virial_step != step) forces_current = false;
  const int hs = pair ? pair->history_size() : 0;
  if (pair_contacts.history_size != hs) {
    pair_contacts.clear();
    previous_pair_contacts.clear();
    pair_contacts.history_size = hs;
    rebuild_requested_ = true;
  }
  for (const auto& f : fixes) {
    auto it = pending_build_references.find(f->id);
    if (it == pending_build_references.end()) continue;
    f->set_build_reference(std::move(it->second));
    pending_build_references.erase(it);
  }
  if (options.pre || !first_run_done) {
    // The run goes on from the last build's reference when it still describes these
    // particles: a run after a run (or after read_restart) rebuilds on the steps one long
    // run would. LIGGGHTS starts every run with a full build; see the man page.
    const bool reference_valid =
        neighbor.x_at_build.size() == particles.size() && neighbor.ids_at_build == particles.id;
    rebuild_neighbors(false, !reference_valid);
    if (!forces_current) {
      compute_forces(false);
      forces_current = true;
      // The set-up forces reach the step-0 output: stop on a non-finite one first.
      for (std::size_t i = 0; i < particles.size(); ++i)
        if (!finite_state(particles.x[i], particles.v[i], particles.f[i]))
          report_non_finite(particles, i, step, step, dt);
    }
    for (const auto& f : fixes) f->setup(*this);
  }
  first_run_done = true;
}

void Simulation::one_step() {
  using clock = std::chrono::steady_clock;
  ++step;
  // A mesh that has moved more than half the skin forces a rebuild whatever delay and every
  // say: its contacts would otherwise be missed. As in LIGGGHTS, the test sees the mesh as
  // the last step left it, so the rebuild comes one step after the move that crossed.
  bool rebuild = false;
  for (std::size_t k = 0; k < fixes.size() && !rebuild; ++k)
    rebuild = fixes[k]->needs_rebuild(*this);
  auto t0 = clock::now();
  for (Fix* f : initial_integrate_) f->initial_integrate(*this);
  auto t1 = clock::now();

  rebuild = boundary_pass() || rebuild;
  for (Fix* f : pre_exchange_) rebuild = f->pre_exchange(*this) || rebuild;
  rebuild = rebuild || rebuild_requested_;
  if (!rebuild) {
    const NeighborSettings& ns = neighbor.settings;
    const bool allowed =
        (step - neighbor.last_build_step) >= ns.delay && step % std::max(ns.every, 1) == 0;
    if (allowed) rebuild = !ns.check || neighbor.moved_beyond_half_skin(particles, box);
    // A check that finds a move beyond half the skin on the first step `delay`/`every` let it
    // look may have come late (LAMMPS' "dangerous build"): contacts may have been missed in
    // the steps before. The default delay 0 every 1 looks every step and is never late.
    const std::int64_t first_allowed = std::max(ns.delay, std::max(ns.every, 1));
    if (rebuild && ns.check && first_allowed > 1 &&
        step - neighbor.last_build_step == first_allowed)
      ++run_dangerous_builds;
  }
  const bool sort_due =
      neighbor.settings.sort_every > 0 && step % neighbor.settings.sort_every == 0;
  if (rebuild) {
    if (sort_due) sort_particles();
    rebuild_neighbors(true);
  } else if (sort_due) {
    // The sort's own rebuild is invisible to the physics: separated pairs keep their
    // history and the skin check keeps counting from the last real build, so the rebuilds
    // that matter fall on the steps LIGGGHTS takes them (it sorts only when it rebuilds).
    sort_particles();
    rebuild_neighbors(false, false);
  }
  auto t2 = clock::now();
  compute_forces(true);
  auto t3 = clock::now();
  for (Fix* f : final_integrate_) f->final_integrate(*this);
  for (Fix* f : end_of_step_) f->end_of_step(*this);
  forces_current = true;
  auto t4 = clock::now();
  for (StepObserver* o : observers) o->after_step(*this);
  auto t5 = clock::now();
  timing.integrate += std::chrono::duration<double>((t1 - t0) + (t4 - t3)).count();
  timing.neighbor += std::chrono::duration<double>(t2 - t1).count();
  timing.output += std::chrono::duration<double>(t5 - t4).count();
}

void Simulation::run(const RunOptions& options) {
  timing = Timing{};
  run_neighbor_builds = 0;
  loss_described_this_run = false;
  run_dangerous_builds = 0;
  run_first_step = step;
  run_last_step = step + options.steps;
  ramp_begin = options.start_step >= 0 ? options.start_step : run_first_step;
  ramp_end = options.stop_step >= 0 ? options.stop_step : run_last_step;
  setup_run(options);
  running = true;
  run_started = std::chrono::steady_clock::now();
  for (StepObserver* o : observers) o->run_setup(*this);
  try {
    // SIGINT, SIGTERM or -timeout: stop after a complete step (util/stop_request.h).
    while (step < run_last_step && !stop_requested()) one_step();
    for (const auto& f : fixes) f->run_end(*this);
    if (run_dangerous_builds > 0) {
      const NeighborSettings& ns = neighbor.settings;
      warn(fmt::format(
          "{} of {} neighbour list builds in this run came on the first step that neigh_modify "
          "delay {} every {} let the half-skin check look: particles had perhaps moved more "
          "than half the skin {:g} m before, so contacts may have been missed. Use "
          "neigh_modify delay 0 every 1 check yes, or a larger skin",
          run_dangerous_builds, run_neighbor_builds, ns.delay, ns.every, ns.skin));
    }
  } catch (...) {
    running = false;
    throw;
  }
  running = false;
  timing.total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started).count();
  timing.other = std::max(0.0, timing.total - timing.pair - timing.neighbor - timing.walls -
                                   timing.integrate - timing.output);
  for (StepObserver* o : observers) o->run_end(*this);
}

}  // namespace servodem::core
