// fix wall/gran, primitive walls (planes and cylinders along an axis): the candidate
// build and the force pass. The mesh walls and the rest of the fix are in wall_gran.cpp.
#include "fix/wall_gran.h"

#include <algorithm>
#include <cmath>

#include "contact/contact_guard.h"
#include "contact/contact_law.h"

namespace servodem::fix {

double WallGran::primitive_distance(const Vec3& x, Vec3& n) const {
  switch (params_.primitive) {
    case PrimitiveKind::xplane:
    case PrimitiveKind::yplane:
    case PrimitiveKind::zplane: {
      const int d = static_cast<int>(params_.primitive);
      const double s = x[d] - params_.position;
      n = Vec3{};
      n[d] = s >= 0 ? 1.0 : -1.0;
      return std::abs(s);
    }
    default: {
      const int axis = static_cast<int>(params_.primitive) - 3;
      // In-plane coordinates as LAMMPS orders them: x → (y, z), y → (x, z), z → (x, y).
      const int d1 = axis == 0 ? 1 : 0;
      const int d2 = axis == 2 ? 1 : 2;
      const double a = x[d1] - params_.centre[0];
      const double b = x[d2] - params_.centre[1];
      const double rho = std::sqrt(a * a + b * b);
      n = Vec3{};
      if (rho == 0.0) return 1e300;  // on the axis: no defined normal, no contact
      const double inside = rho < params_.radius ? -1.0 : 1.0;
      n[d1] = inside * a / rho;
      n[d2] = inside * b / rho;
      return std::abs(rho - params_.radius);
    }
  }
}

void WallGran::build_primitive_candidates(core::Simulation& sim, core::ContactTable& out) const {
  const core::Particles& p = sim.particles;
  const double cdf = sim.neighbor.settings.reach_factor();
  const double skin = sim.neighbor.settings.skin;
  out.dense = false;
  out.owners.clear();
  out.offsets.assign(1, 0);
  out.partners.clear();
  Vec3 n;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.mask[i] & groupbit)) continue;
    if (primitive_distance(p.x[i], n) <= p.radius[i] * cdf + skin) {
      out.owners.push_back(static_cast<std::uint32_t>(i));
      out.partners.push_back(0);
      out.offsets.push_back(static_cast<std::uint32_t>(out.partners.size()));
    }
  }
  out.history.assign(out.partners.size() * static_cast<std::size_t>(out.history_size), 0.0);
}

template <class Law, int Axis>
void WallGran::primitive_forces(core::Simulation& sim, bool update_history) {
  core::Particles& p = sim.particles;
  constexpr int hs = Law::history_size;
  const contact::PairCoeffs* coeffs = materials_.data();
  const int ntypes = materials_.ntypes();
  const int wall_type = params_.type;
  Vec3 wall_velocity;
  if (params_.shear_dim >= 0) wall_velocity[params_.shear_dim] = params_.shear_velocity;
  // Local copies: the force stores below must not make the compiler reload them per row.
  const contact::ModelSettings settings = params_.settings;
  const double dt = sim.dt;
  // Outside the row loop: a fresh copy per row costs stack traffic in this hot loop.
  contact::ContactGeometry g;
  contact::ContactResult res;
  std::int64_t touching = 0;
  std::size_t bad_row = table_.rows();  // the row of a contact the guard stops at
  const double stiff_dt2 = core::guard_step(sim, update_history) ? dt * dt : 0.0;
  // At set-up x - dt·v is no earlier position: no crossing test.
  const double cross_dt = update_history ? dt : 0.0;
  const double position = params_.position;
  for (std::size_t r = 0; r < table_.rows(); ++r) {
    const std::uint32_t i = table_.owners[r];
    const std::size_t k = table_.offsets[r];
    double* hist = hs > 0 ? table_.history.data() + k * hs : nullptr;
    Vec3 n;
    double dist;
    if constexpr (Axis >= 0) {
      // primitive_distance() of a plane, with the axis known here (no switch, no call).
      const double s = p.x[i][Axis] - position;
      n[Axis] = s >= 0 ? 1.0 : -1.0;
      dist = std::abs(s);
    } else {
      dist = primitive_distance(p.x[i], n);
    }
    const double ri = p.radius[i];
    if (dist >= ri) {
      if constexpr (hs > 0) {
        // Mostly already clear: read, not write.
        if (update_history && contact::history_live(hist, hs)) contact::clear_history(hist, hs);
      }
      continue;
    }
    ++touching;
    g = contact::wall_geometry(n, ri - dist, dist, ri, p.mass[i], p.v[i] - wall_velocity,
                               p.omega[i]);
    const contact::PairCoeffs& c = coeffs[(p.type[i] - 1) * ntypes + (wall_type - 1)];
    Law::evaluate(settings, c, g, dt, hist, update_history, res);
    p.f[i] += res.force_i;
    if constexpr (Law::makes_torque) p.torque[i] += res.torque_i;
    // The guard: the centre was on the other side of the surface a step ago (distance -
    // dt·v_n < 0, with x(n) = x(n+1) - dt·v(n+½) in velocity Verlet): it passed through; or,
    // on sampled steps, the contact is beyond velocity Verlet's stability limit (kn·dt² > 4 m).
    if (std::max(cross_dt * dot(g.v_rel, g.n) - g.dist, res.kn * stiff_dt2 - 4.0 * g.m_eff) > 0.0)
        [[unlikely]] {
      bad_row = r;
      break;
    }
  }
  touching_ = touching;
  if (bad_row < table_.rows()) {
    const std::uint32_t i = table_.owners[bad_row];
    Vec3 n;
    const double dist = primitive_distance(p.x[i], n);
    const double vn = dot(p.v[i] - wall_velocity, n);
    if (cross_dt * vn > dist) stop_at_crossing(sim, i, dist, vn, -1);
    stop_at_unstable(sim, i, res.kn, p.radius[i] - dist, vn, -1);
  }
}

void WallGran::compute_primitive(core::Simulation& sim, bool update_history) {
  contact::with_contact_law<true>(params_.settings, [&]<class Law>() {
    switch (params_.primitive) {
      case PrimitiveKind::xplane:
        return primitive_forces<Law, 0>(sim, update_history);
      case PrimitiveKind::yplane:
        return primitive_forces<Law, 1>(sim, update_history);
      case PrimitiveKind::zplane:
        return primitive_forces<Law, 2>(sim, update_history);
      default:
        return primitive_forces<Law, -1>(sim, update_history);  // cylinders
    }
  });
}

}  // namespace servodem::fix
