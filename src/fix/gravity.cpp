#include "fix/gravity.h"

#include <fmt/format.h>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "util/error.h"

namespace servodem::fix {

GravityParams parse_gravity(FixArgs& a) {
  GravityParams p;
  p.magnitude = a.args.number_or_variable("the gravity magnitude");
  const std::string style = a.args.choice("a gravity style", {"vector", "chute", "spherical"});
  if (style == "vector") {
    p.direction = a.args.vec3("a direction component");
  } else if (style == "chute") {
    // Chute flow down an incline of `angle` degrees about y, as LAMMPS defines it.
    const double angle = a.args.number("the chute angle in degrees") * M_PI / 180.0;
    p.direction = {std::sin(angle), 0.0, -std::cos(angle)};
  } else {
    const double phi = a.args.number("the angle phi in degrees") * M_PI / 180.0;
    const double theta = a.args.number("the angle theta in degrees") * M_PI / 180.0;
    p.direction = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                   std::cos(theta)};
  }
  const double len = norm(p.direction);
  if (len == 0.0) a.args.fail(a.args.previous(), "gravity direction vector = 0");
  p.direction /= len;
  a.args.expect_end();
  return p;
}

Gravity::Gravity(std::string fix_id, std::uint32_t group_bit, GravityParams params)
    : core::Fix(std::move(fix_id), "gravity", group_bit), params_(std::move(params)) {
  acceleration_ = params_.magnitude.value * params_.direction;
}

void Gravity::init(core::Simulation& sim) {
  if (params_.magnitude.is_variable() &&
      (!sim.variables || !sim.variables->is_equal_style(params_.magnitude.variable)))
    setup_error(fmt::format("fix {} gravity: variable '{}' is not an equal-style variable", id,
                            params_.magnitude.variable),
                params_.magnitude.span);
}

void Gravity::post_force(core::Simulation& sim) {
  if (params_.magnitude.is_variable())
    acceleration_ = sim.variables->evaluate_equal(params_.magnitude.variable) * params_.direction;
  core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  const Vec3 g = acceleration_;
  Vec3* __restrict f = p.f.data();
  const double* __restrict mass = p.mass.data();
  // f += m·g; with SSE2 x and y in one packed multiply and add (the same IEEE operations per
  // component, so the same bits), z alone.
  const auto add = [f, mass, g](std::size_t i) {
#if defined(__SSE2__)
    const __m128d gxy = _mm_set_pd(g.y, g.x);
    const __m128d fxy = _mm_loadu_pd(&f[i].x);
    _mm_storeu_pd(&f[i].x, _mm_add_pd(fxy, _mm_mul_pd(_mm_set1_pd(mass[i]), gxy)));
    f[i].z += mass[i] * g.z;
#else
    f[i] += mass[i] * g;
#endif
  };
  if (groupbit == 1u) {
    for (std::size_t i = 0; i < n; ++i) add(i);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (p.mask[i] & groupbit) add(i);
  }
}

double Gravity::scalar(core::Simulation& sim) {
  // At the positions of the last force pass: final_integrate moves no particle, so at output
  // this is the energy the force pass would tally.
  const core::Particles& p = sim.particles;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mask[i] & groupbit) e -= p.mass[i] * dot(acceleration_, p.x[i]);
  return e;
}

std::unique_ptr<core::Fix> make_gravity(FixArgs& a) {
  return std::make_unique<Gravity>(a.id, a.groupbit, parse_gravity(a));
}

}  // namespace servodem::fix
