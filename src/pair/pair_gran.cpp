#include "pair/pair_gran.h"

#include <fmt/format.h>
#include <cmath>

#include "contact/contact_law.h"
#include "pair/model_words.h"
#include "pair/restitution_check.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::pair {

PairGranParams parse_pair_gran(script::ArgReader& args) {
  PairGranParams p;
  p.settings = parse_model_words(args);
  parse_model_settings(args, p.settings, &p.legacy_words);
  if (!args.done()) {
    const auto& w = args.peek();
    std::vector<std::string> known = model_setting_names();
    for (const char* m : {"tangential", "cohesion", "rolling_friction", "surface"})
      known.emplace_back(m);
    args.fail(w, fmt::format("unknown pair_style gran setting or wrong keyword order: '{}'{}",
                             w.text, did_you_mean(w.text, known)));
  }
  return p;
}

std::unique_ptr<core::PairStyle> make_pair_gran(script::ArgReader& args) {
  return std::make_unique<PairGran>(parse_pair_gran(args));
}

void PairGran::init(core::Simulation& sim) {
  for (const script::Word& w : params_.legacy_words) sim.console.to_both(legacy_hardness_note(w));
  params_.legacy_words.clear();  // said once
  // Point at the pair_style line that asked for the materials, if nothing more precise.
  at_location(defined_at,
              [&] { materials_ = build_materials(sim, params_.settings, "pair_style gran"); });
  freeze_groupbit_ = 0;
  for (const auto& f : sim.fixes)
    if (f->style == "freeze") {
      freeze_groupbit_ = f->groupbit;
      break;
    }
  // What this dt costs in restitution, once per time step and only once particles exist.
  if (!sim.particles.empty() && sim.dt != restitution_reported_dt_) {
    restitution_reported_dt_ = sim.dt;
    report_restitution(sim, params_.settings, materials_);
  }
}

namespace {

/// Touching contacts found by the distance pass and not yet evaluated, as structure of arrays
/// so that two consecutive entries load as one packed value. A block of them is evaluated two
/// at a time (Pd2 lanes), and each pair's forces are added lane 0 first, so every sum takes
/// the contacts in list order: the same bits as evaluating and adding each contact in turn.
struct TouchingBlock {
  static constexpr std::size_t capacity = 64;  // even; 3 KB, stays in L1
  alignas(16) double dx[capacity], dy[capacity], dz[capacity], rsq[capacity];
  std::uint32_t i[capacity], j[capacity], k[capacity], coeff[capacity];

  void set(std::size_t b, std::uint32_t pi, std::uint32_t pj, std::uint32_t pk,
           std::uint32_t pcoeff, const Vec3& d, double r2) {
    dx[b] = d.x, dy[b] = d.y, dz[b] = d.z, rsq[b] = r2;
    i[b] = pi, j[b] = pj, k[b] = pk, coeff[b] = pcoeff;
  }
  /// An odd block's last lane gets a copy of the last contact (same history address, so its
  /// history write is the same bits); its forces are not added.
  void pad(std::size_t count) {
    if (count % 2 == 0) return;
    const std::size_t b = count - 1;
    set(count, i[b], j[b], k[b], coeff[b], Vec3{dx[b], dy[b], dz[b]}, rsq[b]);
  }
};

/// Adds lane L's force and torques to the two particles (the force on j is -force_i).
/// Torque: false when the law makes none (the torques would add +0).
template <int L, bool Torque>
SERVODEM_FORCE_INLINE void add_lane(Vec3* __restrict f, Vec3* __restrict torque, std::uint32_t i,
                                    std::uint32_t j, const Vec3x2& force, const Vec3x2& torque_i,
                                    const Vec3x2& torque_j) {
  if constexpr (L == 0) {
    f[i] += force.lane0();
    f[j] -= force.lane0();
    if constexpr (Torque) {
      torque[i] += torque_i.lane0();
      torque[j] += torque_j.lane0();
    }
  } else {
    f[i] += force.lane1();
    f[j] -= force.lane1();
    if constexpr (Torque) {
      torque[i] += torque_i.lane1();
      torque[j] += torque_j.lane1();
    }
  }
}

/// The effective mass of one contact when a fix freeze exists [kg]: the other particle's mass
/// if one of them is frozen (LIGGGHTS tests i, then j).
inline double frozen_meff(const double* mass, const std::uint32_t* mask, std::uint32_t freeze_bit,
                          std::uint32_t i, std::uint32_t j) {
  double meff = mass[i] * mass[j] / (mass[i] + mass[j]);
  if (mask[i] & freeze_bit) meff = mass[j];
  if (mask[j] & freeze_bit) meff = mass[i];
  return meff;
}

/// Adds one contact's share of the per-particle virial (LAMMPS' ev_tally_xyz with newton off):
/// half of d⊗F to each particle, d = x_i - x_j [m], F the force on i [N].
SERVODEM_FORCE_INLINE void tally_virial(core::PairVirial* __restrict w, std::uint32_t i,
                                        std::uint32_t j, const Vec3& d, const Vec3& force) {
  const double v[6] = {0.5 * d.x * force.x, 0.5 * d.y * force.y, 0.5 * d.z * force.z,
                       0.5 * d.x * force.y, 0.5 * d.x * force.z, 0.5 * d.y * force.z};
  for (int c = 0; c < 6; ++c) {
    w[i][c] += v[c];
    w[j][c] += v[c];
  }
}

// Extras: the rare per-contact work, the guard (sampled), a fix freeze's effective mass and the
// per-particle virial of a compute stress/atom, each checked at run time inside; a scene with
// neither runs the instantiation without them and pays nothing per contact (one flag keeps the
// number of instantiations, already one per contact model, from doubling again).
template <class Law, bool Periodic, bool Extras>
bool compute_pairs(core::Simulation& sim, const contact::ModelSettings& settings,
                   const contact::MaterialTable& materials, bool update_history,
                   std::uint32_t freeze_bit) {
  core::Particles& p = sim.particles;
  core::ContactTable& table = sim.pair_contacts;
  constexpr int hs = Law::history_size;
  const std::size_t n = p.size();
  // Restrict-qualified: the force and history stores must not make the compiler reload
  // positions, velocities and coefficients for every contact.
  const Vec3* __restrict x = p.x.data();
  const Vec3* __restrict v = p.v.data();
  const Vec3* __restrict omega = p.omega.data();
  Vec3* __restrict f = p.f.data();
  Vec3* __restrict torque = p.torque.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const int* __restrict type = p.type.data();
  const std::uint32_t* __restrict offsets = table.offsets.data();
  const std::uint32_t* __restrict partners = table.partners.data();
  double* __restrict history = hs > 0 ? table.history.data() : nullptr;
  const int ntypes = materials.ntypes();
  const contact::PairCoeffs* __restrict coeffs = materials.data();
  const double dt = sim.dt;
  const core::Box box = sim.box;
  const contact::ModelSettings local_settings = settings;
  const bool clear_apart = update_history && !sim.neighbor.settings.history_until_rebuild();
  constexpr bool Freeze = Extras;
  core::PairVirial* __restrict virial = nullptr;
  if (Extras && sim.tally_pair_virial) {
    sim.pair_virial.assign(n, core::PairVirial{});
    virial = sim.pair_virial.data();
  }

  TouchingBlock block;
  std::size_t pending = 0;  // touching contacts in the block
  // The guard (in the Extras instantiation, on the steps core::guard_step picks): positive
  // once a contact is beyond velocity Verlet's stability limit (kn·dt² > 4 m*, i.e. ω·dt > 2)
  // or overlaps by more than the smaller radius (the spheres pass through each other). Both
  // last several steps, so sampling sees them; the rare hit is located after the pass.
  Pd2 alarm = -1.0;
  // Evaluates the block's contacts two at a time and adds their forces and torques in the
  // order they were found (the order of the list).
  auto flush = [&](std::size_t count) {
    block.pad(count);
    // Kept in registers over the block (the captured accumulator is touched once per block).
    const Pd2 dt2 = dt * dt;
    Pd2 block_alarm = alarm;
    for (std::size_t b = 0; b < count; b += 2) {
      const std::uint32_t i0 = block.i[b], i1 = block.i[b + 1];
      const std::uint32_t j0 = block.j[b], j1 = block.j[b + 1];
      contact::BasicContactGeometry<Pd2> g;
      const Vec3x2 d{Pd2::load(block.dx + b), Pd2::load(block.dy + b), Pd2::load(block.dz + b)};
      const Pd2 rsq = Pd2::load(block.rsq + b);
      const Pd2 ri = Pd2::gather(radius + i0, radius + i1);
      const Pd2 rj = Pd2::gather(radius + j0, radius + j1);
      const Pd2 mi = Pd2::gather(mass + i0, mass + i1);
      const Pd2 mj = Pd2::gather(mass + j0, mass + j1);
      const Pd2 radsum = ri + rj;
      g.r_eff = (ri * rj) / radsum;
      g.m_eff = (mi * mj) / (mi + mj);
      if (Freeze && freeze_bit)
        g.m_eff = Pd2(frozen_meff(mass, p.mask.data(), freeze_bit, i0, j0),
                      frozen_meff(mass, p.mask.data(), freeze_bit, i1, j1));
      g.mi = mi;
      g.mj = mj;
      const Pd2 dist = lane_sqrt(rsq);
      const Pd2 inv = 1.0 / dist;
      g.n = d * inv;
      g.delta_n = radsum - dist;
      g.ci = ri - 0.5 * g.delta_n;
      g.cj = rj - 0.5 * g.delta_n;
      g.ri = ri;
      g.rj = rj;
      g.dist = dist;
      g.v_rel = Vec3x2::gather(v[i0], v[i1]) - Vec3x2::gather(v[j0], v[j1]);
      g.omega_i = Vec3x2::gather(omega[i0], omega[i1]);
      g.omega_j = Vec3x2::gather(omega[j0], omega[j1]);
      const contact::PairCoeffsX2 pc{coeffs + block.coeff[b], coeffs + block.coeff[b + 1]};
      const contact::HistoryX2 h{
          hs > 0 ? history + static_cast<std::size_t>(block.k[b]) * hs : nullptr,
          hs > 0 ? history + static_cast<std::size_t>(block.k[b + 1]) * hs : nullptr};
      contact::BasicContactResult<Pd2> r;
      Law::evaluate(local_settings, pc, g, dt, h, update_history, r);
      if constexpr (Extras) {
        // At set-up only two centres at one point count: spheres created overlapping have
        // not passed through anything. Later, too deep an overlap counts only while the
        // spheres still close in (v_rel·n < 0): a pair inserted overlapping (overlapcheck no)
        // moves apart or not at all.
        const Pd2 closing = dot(g.v_rel, g.n);
        const Pd2 deep = update_history
                             ? select(closing < Pd2(0.0), g.delta_n - lane_min(ri, rj), Pd2(-1.0))
                             : select(dist > Pd2(0.0), Pd2(-1.0), Pd2(1.0));
        block_alarm = lane_max(lane_max(r.kn * dt2 - 4.0 * g.m_eff, deep), block_alarm);
      }
      // Lane 0 first: list order. Lane 1 of an odd block's last pair is padding.
      add_lane<0, Law::makes_torque>(f, torque, i0, j0, r.force_i, r.torque_i, r.torque_j);
      if (Extras && virial) tally_virial(virial, i0, j0, d.lane0(), r.force_i.lane0());
      if (b + 1 == count) break;
      add_lane<1, Law::makes_torque>(f, torque, i1, j1, r.force_i, r.torque_i, r.torque_j);
      if (Extras && virial) tally_virial(virial, i1, j1, d.lane1(), r.force_i.lane1());
    }
    alarm = block_alarm;
  };

  std::int64_t touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t begin = offsets[i], end = offsets[i + 1];
    if (begin == end) continue;
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const std::uint32_t row = static_cast<std::uint32_t>((type[i] - 1) * ntypes);
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t j = partners[k];
      Vec3 d = xi - x[j];
      if constexpr (Periodic) core::minimum_image(d, box);
      const double rsq = norm2(d);
      const double radsum = ri + radius[j];
      if (rsq >= radsum * radsum) {
        // Apart. With contact_distance_factor above 1 the history goes at once, as LIGGGHTS
        // resets it within that reach; at 1 it stays until the next rebuild, so a pair that
        // touches again before then goes on from it (core::NeighborSettings).
        if constexpr (hs > 0) {
          // Most entries within the skin are not touching and already clear: read, not write.
          double* h = history + static_cast<std::size_t>(k) * hs;
          if (clear_apart && contact::history_live(h, hs)) contact::clear_history(h, hs);
        }
        continue;
      }
      ++touching;
      block.set(pending++, static_cast<std::uint32_t>(i), j, k,
                row + static_cast<std::uint32_t>(type[j] - 1), d, rsq);
      if (pending == TouchingBlock::capacity) {
        flush(pending);
        pending = 0;
      }
    }
  }
  flush(pending);
  sim.touching_pairs = touching;
  return alarm.lane0() > 0.0 || alarm.lane1() > 0.0;
}

}  // namespace

void PairGran::compute(core::Simulation& sim, bool update_history) {
  const bool periodic = sim.box.any_periodic();
  const std::uint32_t fb = freeze_groupbit_;
  const bool virial = sim.tally_pair_virial;
  // The guard runs on the steps core::guard_step picks (see compute_pairs).
  const bool guard = core::guard_step(sim, update_history);
  bool alarm = false;
  contact::with_contact_law<false>(params_.settings, [&]<class Law>() {
    if (fb || virial || guard) {
      if (periodic)
        alarm =
            compute_pairs<Law, true, true>(sim, params_.settings, materials_, update_history, fb);
      else
        alarm =
            compute_pairs<Law, false, true>(sim, params_.settings, materials_, update_history, fb);
    } else if (periodic) {
      alarm = compute_pairs<Law, true, false>(sim, params_.settings, materials_, update_history, 0);
    } else {
      alarm =
          compute_pairs<Law, false, false>(sim, params_.settings, materials_, update_history, 0);
    }
  });
  if (virial) sim.pair_virial_step = sim.step;
  if (alarm) stop_at_bad_contact(sim, update_history);
}

}  // namespace servodem::pair
