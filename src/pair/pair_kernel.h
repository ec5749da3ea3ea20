#pragma once
// The pair force pass of `pair_style gran`: the distance pass over the half pair list, then the
// touching contacts evaluated a lane register at a time. Included by two translation units:
// pair_kernel_portable.cpp (SSE2, two lanes, any x86-64) and pair_kernel_avx2.cpp (built for
// AVX2, four lanes), which PairGran::compute picks at run time. Both give the same bits: each
// lane is the scalar law's IEEE operations (no FMA contraction: the AVX2 file is built with
// -ffp-contract=off and without -mfma), and the forces are added contact by contact in list
// order whatever the lane width.

#include <cstdint>

#include "contact/materials.h"
#include "contact/model.h"
#include "core/simulation.h"

namespace servodem::pair {

/// What one force pass needs beyond the simulation.
struct PairPass {
  const contact::ModelSettings* settings = nullptr;
  const contact::MaterialTable* materials = nullptr;
  bool update_history = true;  ///< false during set-up (LIGGGHTS' shearupdate)
  /// The group of a fix freeze (0: none), for the effective mass.
  std::uint32_t freeze_bit = 0;
  /// Run the guard (stability, pass-through) on this pass.
  bool guard = false;
  /// The per-particle virial to add to (compute stress/atom), zeroed by the caller, or nullptr.
  core::PairVirial* virial = nullptr;
};

/// The pass with two lanes (SSE2). Returns whether the guard flagged a contact.
bool pair_pass_portable(core::Simulation& sim, const PairPass& pass);
/// The pass with four lanes; only on a processor with AVX2 (pair_kernel_avx2.cpp).
bool pair_pass_avx2(core::Simulation& sim, const PairPass& pass);
/// Whether pair_pass_avx2 was built (an x86-64 compiler that can target AVX2).
bool pair_pass_avx2_built();

}  // namespace servodem::pair

#if defined(SERVODEM_PAIR_KERNEL_BODY)

#include "contact/contact_law.h"

namespace servodem::pair {
namespace {

/// Touching contacts found by the distance pass and not yet evaluated, as structure of arrays
/// so that consecutive entries load as one packed value. A block of them is evaluated a lane
/// register (P: Pd2 or Pd4) at a time, and each contact's forces are added lane 0 first, so
/// every sum takes the contacts in list order: the same bits as evaluating and adding each
/// contact in turn.
template <int Width>
struct TouchingBlock {
  static constexpr std::size_t capacity = 64;  // a multiple of the width; 3 KB, stays in L1
  alignas(32) double dx[capacity], dy[capacity], dz[capacity], rsq[capacity];
  std::uint32_t i[capacity], j[capacity], k[capacity], coeff[capacity];

  void set(std::size_t b, std::uint32_t pi, std::uint32_t pj, std::uint32_t pk,
           std::uint32_t pcoeff, const Vec3& d, double r2) {
    dx[b] = d.x, dy[b] = d.y, dz[b] = d.z, rsq[b] = r2;
    i[b] = pi, j[b] = pj, k[b] = pk, coeff[b] = pcoeff;
  }
  /// The lanes after the last contact get copies of it (same history address, so their
  /// history writes are the same bits); their forces are not added.
  void pad(std::size_t count) {
    if (count == 0) return;
    const std::size_t b = count - 1;
    for (std::size_t c = count; c % Width != 0; ++c)
      set(c, i[b], j[b], k[b], coeff[b], Vec3{dx[b], dy[b], dz[b]}, rsq[b]);
  }
};

/// The coefficients and history of a lane register's contacts.
template <class P>
struct LaneTypes;
template <>
struct LaneTypes<Pd2> {
  using Coeffs = contact::PairCoeffsX2;
  using History = contact::HistoryX2;
  static Coeffs coeffs(const contact::PairCoeffs* c, const std::uint32_t* index) {
    return {c + index[0], c + index[1]};
  }
  static History history(double* h, const std::uint32_t* index, int size) {
    return {h + static_cast<std::size_t>(index[0]) * size,
            h + static_cast<std::size_t>(index[1]) * size};
  }
};
#if defined(__AVX2__)
template <>
struct LaneTypes<Pd4> {
  using Coeffs = contact::PairCoeffsX4;
  using History = contact::HistoryX4;
  static Coeffs coeffs(const contact::PairCoeffs* c, const std::uint32_t* index) {
    return {{c + index[0], c + index[1], c + index[2], c + index[3]}};
  }
  static History history(double* h, const std::uint32_t* index, int size) {
    return {{h + static_cast<std::size_t>(index[0]) * size,
             h + static_cast<std::size_t>(index[1]) * size,
             h + static_cast<std::size_t>(index[2]) * size,
             h + static_cast<std::size_t>(index[3]) * size}};
  }
};
#endif

/// The particles' value at each lane's index.
template <class P>
SERVODEM_FORCE_INLINE P gather_at(const double* __restrict values, const std::uint32_t* index) {
  return P::from([&](int l) { return values[index[l]]; });
}
template <class P>
SERVODEM_FORCE_INLINE Vec3Lanes<P> gather_at(const Vec3* __restrict values,
                                             const std::uint32_t* index) {
  return {P::from([&](int l) { return values[index[l]].x; }),
          P::from([&](int l) { return values[index[l]].y; }),
          P::from([&](int l) { return values[index[l]].z; })};
}

/// A lane register's 3-vectors, one Vec3 per lane, for adding them contact by contact.
template <int Width>
struct LaneVectors {
  alignas(32) double x[Width], y[Width], z[Width];
  template <class P>
  explicit LaneVectors(const Vec3Lanes<P>& v) {
    v.x.store(x);
    v.y.store(y);
    v.z.store(z);
  }
  Vec3 operator[](int l) const { return {x[l], y[l], z[l]}; }
};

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
template <class Law, class P, bool Periodic, bool Extras>
bool compute_pairs(core::Simulation& sim, const PairPass& pass) {
  constexpr int W = P::width;
  using Lanes = LaneTypes<P>;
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
  const int ntypes = pass.materials->ntypes();
  const contact::PairCoeffs* __restrict coeffs = pass.materials->data();
  const double dt = sim.dt;
  const core::Box box = sim.box;
  const contact::ModelSettings local_settings = *pass.settings;
  const bool update_history = pass.update_history;
  const bool clear_apart = update_history && !sim.neighbor.settings.history_until_rebuild();
  const std::uint32_t freeze_bit = Extras ? pass.freeze_bit : 0;
  core::PairVirial* __restrict virial = Extras ? pass.virial : nullptr;

  TouchingBlock<W> block;
  std::size_t pending = 0;  // touching contacts in the block
  // The guard (in the Extras instantiation, on the steps core::guard_step picks): positive
  // once a contact is beyond velocity Verlet's stability limit (kn·dt² > 4 m*, i.e. ω·dt > 2)
  // or overlaps by more than the smaller radius (the spheres pass through each other). Both
  // last several steps, so sampling sees them; the rare hit is located after the pass.
  P alarm = -1.0;
  // Evaluates the block's contacts a register at a time and adds their forces and torques in
  // the order they were found (the order of the list).
  auto flush = [&](std::size_t count) {
    block.pad(count);
    // Kept in registers over the block (the captured accumulator is touched once per block).
    const P dt2 = dt * dt;
    P block_alarm = alarm;
    for (std::size_t b = 0; b < count; b += W) {
      const std::uint32_t* bi = block.i + b;
      const std::uint32_t* bj = block.j + b;
      contact::BasicContactGeometry<P> g;
      const Vec3Lanes<P> d{P::load(block.dx + b), P::load(block.dy + b), P::load(block.dz + b)};
      const P rsq = P::load(block.rsq + b);
      const P ri = gather_at<P>(radius, bi);
      const P rj = gather_at<P>(radius, bj);
      contact::set_pair_geometry(g, d, rsq, ri, rj, gather_at<P>(mass, bi), gather_at<P>(mass, bj));
      if (Extras && freeze_bit)
        g.m_eff = P::from([&](int l) {
          return contact::frozen_meff(mass, p.mask.data(), freeze_bit, bi[l], bj[l]);
        });
      g.v_rel = gather_at<P>(v, bi) - gather_at<P>(v, bj);
      g.omega_i = gather_at<P>(omega, bi);
      g.omega_j = gather_at<P>(omega, bj);
      const auto pc = Lanes::coeffs(coeffs, block.coeff + b);
      const auto h = hs > 0 ? Lanes::history(history, block.k + b, hs) : typename Lanes::History{};
      contact::BasicContactResult<P> r;
      Law::evaluate(local_settings, pc, g, dt, h, update_history, r);
      if constexpr (Extras) {
        // At set-up only two centres at one point count: spheres created overlapping have
        // not passed through anything. Later, too deep an overlap counts only while the
        // spheres still close in (v_rel·n < 0): a pair inserted overlapping (overlapcheck no)
        // moves apart or not at all.
        const P closing = dot(g.v_rel, g.n);
        const P deep = update_history
                           ? select(closing < P(0.0), g.delta_n - lane_min(ri, rj), P(-1.0))
                           : select(g.dist > P(0.0), P(-1.0), P(1.0));
        block_alarm = lane_max(lane_max(r.kn * dt2 - 4.0 * g.m_eff, deep), block_alarm);
      }
      // Lane 0 first: list order. The lanes past the block's last contact are padding.
      const int lanes = static_cast<int>(count - b < W ? count - b : W);
      const LaneVectors<W> force(r.force_i);
      if constexpr (Law::makes_torque) {
        // Torque: false when the law makes none (the torques would add +0).
        const LaneVectors<W> torque_i(r.torque_i), torque_j(r.torque_j);
        for (int l = 0; l < lanes; ++l) {
          f[bi[l]] += force[l];
          f[bj[l]] -= force[l];
          torque[bi[l]] += torque_i[l];
          torque[bj[l]] += torque_j[l];
        }
      } else {
        for (int l = 0; l < lanes; ++l) {
          f[bi[l]] += force[l];
          f[bj[l]] -= force[l];
        }
      }
      if (Extras && virial)
        for (int l = 0; l < lanes; ++l) tally_virial(virial, bi[l], bj[l], d.lane(l), force[l]);
    }
    alarm = block_alarm;
  };

  std::int64_t touching = 0;
  // The distance pass, once with the clearing of apart pairs' history and once without, so
  // that the common case has no branch on whether an entry touches.
  auto distance_pass = [&]<bool ClearApart>() {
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
        // About half the entries within the skin touch, so a branch on it would mispredict
        // half the time: the entry is written to the block's next slot either way and kept by
        // advancing the count only if it touches (NaN counts as touching: the guard sees it).
        const bool touches = !(rsq >= radsum * radsum);
        block.set(pending, static_cast<std::uint32_t>(i), j, k,
                  row + static_cast<std::uint32_t>(type[j] - 1), d, rsq);
        pending += touches;
        if constexpr (ClearApart && hs > 0) {
          // With contact_distance_factor above 1 an apart pair's history goes at once, as
          // LIGGGHTS resets it within that reach; at 1 it stays until the next rebuild, so a
          // pair that touches again before then goes on from it (core::NeighborSettings).
          // Most apart entries are already clear: read, not write.
          double* h = history + static_cast<std::size_t>(k) * hs;
          if (!touches && contact::history_live(h, hs)) contact::clear_history(h, hs);
        }
        if (pending == TouchingBlock<W>::capacity) {
          touching += static_cast<std::int64_t>(pending);
          flush(pending);
          pending = 0;
        }
      }
    }
  };
  if (clear_apart)
    distance_pass.template operator()<true>();
  else
    distance_pass.template operator()<false>();
  touching += static_cast<std::int64_t>(pending);
  flush(pending);
  sim.touching_pairs = touching;
  return any(alarm > P(0.0));
}

/// The pass for the law `settings` selects, with lane type P.
template <class P>
bool run_pair_pass(core::Simulation& sim, const PairPass& pass) {
  const bool periodic = sim.box.any_periodic();
  const bool extras = pass.freeze_bit || pass.virial || pass.guard;
  bool alarm = false;
  contact::with_contact_law<false>(*pass.settings, [&]<class Law>() {
    if (extras)
      alarm = periodic ? compute_pairs<Law, P, true, true>(sim, pass)
                       : compute_pairs<Law, P, false, true>(sim, pass);
    else
      alarm = periodic ? compute_pairs<Law, P, true, false>(sim, pass)
                       : compute_pairs<Law, P, false, false>(sim, pass);
  });
  return alarm;
}

}  // namespace
}  // namespace servodem::pair

#endif  // SERVODEM_PAIR_KERNEL_BODY
