#include "pair/pair_gran.h"

#include <fmt/format.h>
#include <cmath>

#include "contact/contact_law.h"
#include "pair/model_words.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::pair {

PairGranParams parse_pair_gran(script::ArgReader& args) {
  PairGranParams p;
  p.settings = parse_model_words(args);
  parse_model_settings(args, p.settings);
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

void PairGran::init(core::Simulation& sim) {
  try {
    materials_ = build_materials(sim, params_.settings, "pair_style gran");
  } catch (Error& e) {
    // Point at the pair_style line that asked for the materials, if nothing more precise.
    if (!e.where()) throw Error(e.kind(), e.message(), defined_at, e.notes());
    throw;
  }
}

namespace {

/// Touching contacts found by the distance pass and not yet evaluated, as structure of arrays
/// so that two consecutive entries load as one packed value. A block of them is evaluated two
/// at a time (Pd2 lanes), then its forces are added in list order, so the sums are the same
/// bits as evaluating and adding each contact in turn.
struct TouchingBlock {
  static constexpr std::size_t capacity = 64;  // even; ~10 KB, stays in L1 with the results
  alignas(16) double dx[capacity], dy[capacity], dz[capacity], rsq[capacity];
  std::uint32_t i[capacity], j[capacity], k[capacity], coeff[capacity];
  alignas(16) double fx[capacity], fy[capacity], fz[capacity];
  alignas(16) double tix[capacity], tiy[capacity], tiz[capacity];
  alignas(16) double tjx[capacity], tjy[capacity], tjz[capacity];
  std::size_t count = 0;

  void push(std::uint32_t pi, std::uint32_t pj, std::uint32_t pk, std::uint32_t pcoeff,
            const Vec3& d, double r2) {
    const std::size_t b = count++;
    dx[b] = d.x, dy[b] = d.y, dz[b] = d.z, rsq[b] = r2;
    i[b] = pi, j[b] = pj, k[b] = pk, coeff[b] = pcoeff;
  }
  /// An odd block's last lane gets a copy of the last contact (same history address, so its
  /// history write is the same bits); its results are never added.
  void pad() {
    if (count % 2 == 0) return;
    const std::size_t b = count - 1;
    push(i[b], j[b], k[b], coeff[b], Vec3{dx[b], dy[b], dz[b]}, rsq[b]);
    --count;
  }
};

template <class Law, bool Periodic>
void compute_pairs(core::Simulation& sim, const contact::ModelSettings& settings,
                   const contact::MaterialTable& materials, bool update_history) {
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

  TouchingBlock block;
  // Evaluates the block's contacts two at a time, then adds their forces and torques in the
  // order they were found (the order of the list).
  auto flush = [&] {
    block.pad();
    for (std::size_t b = 0; b < block.count; b += 2) {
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
      r.force_i.x.store(block.fx + b);
      r.force_i.y.store(block.fy + b);
      r.force_i.z.store(block.fz + b);
      r.torque_i.x.store(block.tix + b);
      r.torque_i.y.store(block.tiy + b);
      r.torque_i.z.store(block.tiz + b);
      r.torque_j.x.store(block.tjx + b);
      r.torque_j.y.store(block.tjy + b);
      r.torque_j.z.store(block.tjz + b);
    }
    for (std::size_t b = 0; b < block.count; ++b) {
      const std::uint32_t i = block.i[b], j = block.j[b];
      const Vec3 force{block.fx[b], block.fy[b], block.fz[b]};
      f[i] += force;
      f[j] -= force;
      torque[i] += Vec3{block.tix[b], block.tiy[b], block.tiz[b]};
      torque[j] += Vec3{block.tjx[b], block.tjy[b], block.tjz[b]};
    }
    block.count = 0;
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
        // Apart: a later touch starts with fresh history (LIGGGHTS resets it too).
        if constexpr (hs > 0) {
          // Most entries within the skin are not touching and already clear: read, not write.
          double* h = history + static_cast<std::size_t>(k) * hs;
          if (update_history && contact::history_live(h, hs)) contact::clear_history(h, hs);
        }
        continue;
      }
      ++touching;
      block.push(static_cast<std::uint32_t>(i), j, k, row + static_cast<std::uint32_t>(type[j] - 1),
                 d, rsq);
      if (block.count == TouchingBlock::capacity) flush();
    }
  }
  flush();
  sim.touching_pairs = touching;
}

}  // namespace

void PairGran::compute(core::Simulation& sim, bool update_history) {
  const bool periodic = sim.box.any_periodic();
  contact::with_contact_law<false>(params_.settings, [&]<class Law>() {
    if (periodic)
      compute_pairs<Law, true>(sim, params_.settings, materials_, update_history);
    else
      compute_pairs<Law, false>(sim, params_.settings, materials_, update_history);
  });
}

}  // namespace servodem::pair
