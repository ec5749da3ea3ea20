#pragma once
// The contact-model words of `pair_style gran …` and `fix wall/gran …` as plain data.
// Parsing the script words is the fix layer's job; this header only names the choices.

namespace servodem::contact {

/// `model hertz|hooke`.
enum class NormalModel { hertz, hooke };
/// `tangential off|no_history|history` (`off`: no tangential force at all).
enum class TangentialModel { off, no_history, history };
/// `rolling_friction off|cdt|epsd2`.
enum class RollingModel { off, cdt, epsd2 };
/// `cohesion off|sjkr`.
enum class CohesionModel { off, sjkr };

/// A list of model values: every value of each model enum, for with_contact_law().
template <auto... Values>
struct ModelList {};
using NormalModels = ModelList<NormalModel::hertz, NormalModel::hooke>;
using TangentialModels =
    ModelList<TangentialModel::off, TangentialModel::no_history, TangentialModel::history>;
using RollingModels = ModelList<RollingModel::off, RollingModel::cdt, RollingModel::epsd2>;
using CohesionModels = ModelList<CohesionModel::off, CohesionModel::sjkr>;

/// Doubles of contact history used by the tangential spring (shear displacement ξ [m]).
constexpr int tangential_history_size(TangentialModel t) {
  return t == TangentialModel::history ? 3 : 0;
}
/// Doubles of contact history used by the epsd2 rolling spring (torque M [N m]).
constexpr int rolling_history_size(RollingModel r) { return r == RollingModel::epsd2 ? 3 : 0; }
/// Offset of the rolling history inside one contact's history block.
constexpr int rolling_history_offset(TangentialModel t) { return tangential_history_size(t); }

/// The model choice and its on/off settings, resolved once per run.
struct ModelSettings {
  NormalModel normal = NormalModel::hertz;
  TangentialModel tangential = TangentialModel::no_history;
  RollingModel rolling = RollingModel::off;
  CohesionModel cohesion = CohesionModel::off;
  bool tangential_damping = true;  ///< `tangential_damping on|off` (default on)
  bool limit_force = false;        ///< `limitForce on`: a negative (attractive) Fn becomes 0
  bool kt_to_kn_user = false;      ///< `ktToKnUser on` (hooke): kt = 2/7 kn instead of kn
  bool torsion_torque = false;     ///< `torsionTorque on` (cdt): keep the part along n
  bool tangential_reduce = false;  ///< `tangential_reduce on` (sjkr): friction sees Fn + F_coh
  bool soft_particles = false;     ///< `soft_particles yes`: allow Young's moduli below 5e6 Pa
  bool hard_particles = false;     ///< `hard_particles yes`: allow Young's moduli above 1e9 Pa

  /// Doubles of history per contact: ξ (3, `tangential history`) then M (3, `epsd2`).
  /// 0 means the scene keeps no history and the kernel accepts a null history pointer.
  constexpr int history_size() const {
    return tangential_history_size(tangential) + rolling_history_size(rolling);
  }
  friend constexpr bool operator==(const ModelSettings&, const ModelSettings&) = default;
};

}  // namespace servodem::contact
