#pragma once
// What the run-time guard says about a contact it stops at: beyond the stability limit of
// velocity Verlet, or passing through. The force passes flag such contacts branch-free; these
// texts are built only in the rare branch that stops the run.

#include <fmt/format.h>
#include <cmath>
#include <string>

namespace servodem::contact {

/// Largest time step for which velocity Verlet integrates a spring of stiffness kn [N/m] on a
/// reduced mass m_eff [kg] without growing: 2/ω = 2·sqrt(m*/kn) [s].
inline double verlet_stable_dt(double kn, double m_eff) { return 2.0 * std::sqrt(m_eff / kn); }

/// "its stiffness … exceeds …; lower the time step …": the figures of an unstable contact.
/// kn [N/m], m_eff [kg], dt [s], overlap [m], radius [m] (the smaller one), vn [m/s].
inline std::string unstable_contact_text(double kn, double m_eff, double dt, double overlap,
                                         double radius, double vn) {
  const double limit = verlet_stable_dt(kn, m_eff);
  return fmt::format(
      "its normal stiffness kn = {:.4g} N/m on the reduced mass m* = {:.4g} kg (overlap {:.4g} m "
      "= {:.3g} % of the radius {:.4g} m, normal speed {:.4g} m/s) oscillates with period "
      "{:.4g} s, and the time step {:.4g} s is beyond velocity Verlet's stability limit "
      "2·sqrt(m*/kn) = {:.4g} s, so the contact gains energy every step. Lower the time step "
      "(to about {:.3g} s, a tenth of that period, for an accurate contact), or use a softer "
      "material or slower particles",
      kn, m_eff, overlap, 100.0 * overlap / radius, radius, vn,
      2.0 * 3.14159265358979323846 * std::sqrt(m_eff / kn), dt, limit,
      0.2 * 3.14159265358979323846 * std::sqrt(m_eff / kn));
}

}  // namespace servodem::contact
