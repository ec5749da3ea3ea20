#pragma once
// What the run's time step costs in restitution, per type pair: a head-on two-body impact
// integrated at set-up with the scene's own contact law and the run loop's velocity-Verlet
// steps (half kick, drift, force with the half-step velocity, half kick), averaged over where
// in a step the contact begins. Milliseconds: a few hundred steps per impact.

#include <string>
#include <vector>

#include "contact/materials.h"
#include "contact/model.h"
#include "core/simulation.h"

namespace servodem::pair {

/// One body of the impact: radius [m], mass [kg].
struct ImpactBody {
  double radius = 0, mass = 0;
};

/// The effective restitution of a head-on impact at relative speed v_rel [m/s] and time step
/// dt [s], as the run integrates it.
struct ImpactOutcome {
  double e_eff = 0;              ///< separation over approach speed, mean over onset phases [-]
  double steps_per_contact = 0;  ///< mean steps in contact [-]
  bool passed_through = false;   ///< the overlap went beyond the smaller radius
  bool separated = true;         ///< false: still in contact after the step budget
};

/// Integrates the impact of `a` on `b` with the law `settings` selects and the coefficients
/// `coeffs`, for `phases` onset phases (the contact beginning at (k + ½)/phases of a step).
ImpactOutcome predict_impact(const contact::ModelSettings& settings,
                             const contact::PairCoeffs& coeffs, ImpactBody a, ImpactBody b,
                             double v_rel, double dt, int phases = 4);

/// The time step [s] at which predict_impact's restitution is within `tolerance` [-] of the
/// input e (about 1 %: error ∝ dt, refined a few times), at most `dt`.
double timestep_for_restitution(const contact::ModelSettings& settings,
                                const contact::PairCoeffs& coeffs, ImpactBody a, ImpactBody b,
                                double v_rel, double dt, double tolerance);

/// The run-start report: for each pair of particle types present, the predicted restitution
/// at sim.dt; a line "Restitution at this time step: …" and a warning for each pair more than
/// 2 % off coefficientRestitution, with the time step that gives 1 %. Nothing for models
/// without a restitution input (the /stiffness models) or with cohesion.
void report_restitution(core::Simulation& sim, const contact::ModelSettings& settings,
                        const contact::MaterialTable& materials);

}  // namespace servodem::pair
