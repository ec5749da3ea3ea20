#pragma once
// The contact-model words of `pair_style gran …` and `fix wall/gran …` as plain data.
// Parsing the script words is the fix layer's job; this header only names the choices.

namespace servodem::contact {

/// `model hertz|hooke|hooke/stiffness|hertz/stiffness` (the /stiffness models take kn, kt,
/// gamman, gammat from the script instead of deriving them from the materials).
enum class NormalModel { hertz, hooke, hooke_stiffness, hertz_stiffness };
/// `tangential off|no_history|history` (`off`: no tangential force at all).
enum class TangentialModel { off, no_history, history };
/// `rolling_friction off|cdt|epsd2|epsd|epsd3`.
enum class RollingModel { off, cdt, epsd2, epsd, epsd3 };
/// `cohesion off|sjkr|sjkr2`.
enum class CohesionModel { off, sjkr, sjkr2 };

/// A list of model values: the kernels of each model enum, for with_contact_law().
template <auto... Values>
struct ModelList {};
/// hertz/stiffness shares the hooke/stiffness kernel (one run-constant branch on the Hertz
/// factor there), as epsd3 shares the epsd kernel (its kr prefactor is a coefficient): each
/// kernel multiplies the instantiations of every other model, and so the compile time.
using NormalModels =
    ModelList<NormalModel::hertz, NormalModel::hooke, NormalModel::hooke_stiffness>;
using TangentialModels =
    ModelList<TangentialModel::off, TangentialModel::no_history, TangentialModel::history>;
using RollingModels =
    ModelList<RollingModel::off, RollingModel::cdt, RollingModel::epsd2, RollingModel::epsd>;
using CohesionModels = ModelList<CohesionModel::off, CohesionModel::sjkr, CohesionModel::sjkr2>;

/// The kernel that evaluates normal model n.
constexpr NormalModel normal_kernel(NormalModel n) {
  return n == NormalModel::hertz_stiffness ? NormalModel::hooke_stiffness : n;
}
/// The kernel that evaluates rolling model r.
constexpr RollingModel rolling_kernel(RollingModel r) {
  return r == RollingModel::epsd3 ? RollingModel::epsd : r;
}
/// Whether the normal model reads kn, kt, gamman, gammat from `fix property/global`.
constexpr bool is_stiffness_model(NormalModel n) {
  return n == NormalModel::hooke_stiffness || n == NormalModel::hertz_stiffness;
}

/// Doubles of contact history used by the tangential spring (shear displacement ξ [m]).
constexpr int tangential_history_size(TangentialModel t) {
  return t == TangentialModel::history ? 3 : 0;
}
/// Doubles of contact history used by the epsd/epsd2/epsd3 rolling spring (torque M [N m]).
constexpr int rolling_history_size(RollingModel r) {
  return r == RollingModel::epsd2 || r == RollingModel::epsd || r == RollingModel::epsd3 ? 3 : 0;
}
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
  bool torsion_torque = false;     ///< `torsionTorque on` (cdt, epsd, epsd3): keep the part along n
  bool absolute_damping = false;   ///< `absolute_damping on` (hooke/stiffness): γ not times m*
  bool tangential_reduce = false;  ///< `tangential_reduce on` (sjkr): friction sees Fn + F_coh
  bool soft_particles = false;     ///< `soft_particles yes`: allow Young's moduli below 5e6 Pa
  bool hard_particles = false;     ///< `hard_particles yes`: allow Young's moduli above 1e9 Pa

  /// Doubles of history per contact: ξ (3, `tangential history`) then M (3, epsd/2/3).
  /// 0 means the scene keeps no history and the kernel accepts a null history pointer.
  constexpr int history_size() const {
    return tangential_history_size(tangential) + rolling_history_size(rolling);
  }
  friend constexpr bool operator==(const ModelSettings&, const ModelSettings&) = default;
};

}  // namespace servodem::contact
