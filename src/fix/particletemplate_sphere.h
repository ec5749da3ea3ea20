#pragma once
// `fix ID group particletemplate/sphere SEED atom_type T density constant RHO radius constant R
// [volume_limit V] [relative yes|no]`: one kind of sphere for the insertion fixes.

#include <cstdint>

#include "fix/fix_args.h"

namespace servodem::fix {

struct ParticleTemplateParams {
  std::int64_t seed = 0;        ///< prime > 10000 (only checked: constant values draw nothing)
  int type = 1;                 ///< atom type of the inserted particles
  double density = 0;           ///< [kg/m^3]
  double radius = 0;            ///< [m]
  double volume_limit = 1e-12;  ///< particles below this volume are refused [m^3]
  bool relative = false;        ///< `relative` (accepted for compatibility; no effect on constants)
};

ParticleTemplateParams parse_particletemplate_sphere(FixArgs& a);

class ParticleTemplateSphere : public core::Fix {
 public:
  ParticleTemplateSphere(std::string fix_id, std::uint32_t group_bit, ParticleTemplateParams p);
  const ParticleTemplateParams& params() const { return params_; }
  int type() const { return params_.type; }
  double radius() const { return params_.radius; }            ///< [m]
  double density() const { return params_.density; }          ///< [kg/m^3]
  double volume() const;                                      ///< [m^3]
  double mass() const { return volume() * params_.density; }  ///< [kg]

 private:
  ParticleTemplateParams params_;
};

std::unique_ptr<core::Fix> make_particletemplate_sphere(FixArgs& a);

}  // namespace servodem::fix
