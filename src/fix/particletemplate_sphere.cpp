#include "fix/particletemplate_sphere.h"

#include <fmt/format.h>

#include <numbers>

#include "fix/random_park.h"

namespace servodem::fix {

ParticleTemplateParams parse_particletemplate_sphere(FixArgs& a) {
  ParticleTemplateParams p;
  script::ArgReader& args = a.args;
  p.seed = args.integer("a seed (a prime > 10000)");
  if (const std::string e = seed_error(p.seed); !e.empty()) args.fail(args.previous(), e);
  bool have_density = false, have_radius = false;
  const std::vector<std::string> keywords = {"atom_type", "density", "radius", "volume_limit",
                                             "relative"};
  while (!args.done()) {
    const std::string kw = args.choice("a particletemplate/sphere keyword", keywords);
    if (kw == "atom_type") {
      const long long t = args.integer("an atom type");
      if (t < 1) args.fail(args.previous(), fmt::format("atom_type must be >= 1, got {}", t));
      p.type = static_cast<int>(t);
    } else if (kw == "density" || kw == "radius") {
      const std::string dist = args.choice(fmt::format("a {} distribution", kw), {"constant"});
      (void)dist;
      const double v = args.number(kw == "density" ? "a density" : "a radius");
      if (v <= 0) args.fail(args.previous(), fmt::format("{} must be > 0, got {}", kw, v));
      if (kw == "density") {
        p.density = v;
        have_density = true;
      } else {
        p.radius = v;
        have_radius = true;
      }
    } else if (kw == "volume_limit") {
      p.volume_limit = args.number("a volume limit");
      if (p.volume_limit < 0)
        args.fail(args.previous(),
                  fmt::format("volume_limit must be >= 0, got {}", p.volume_limit));
    } else {
      p.relative = args.yes_no();
    }
  }
  if (!have_density) args.fail(args.command(), "particletemplate/sphere: have to define 'density'");
  if (!have_radius) args.fail(args.command(), "particletemplate/sphere: have to define 'radius'");
  const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
  if (volume < p.volume_limit)
    args.fail(args.command(),
              fmt::format("particletemplate/sphere: volume {:.6g} m^3 of radius {} is below "
                          "volume_limit {:.6g} m^3",
                          volume, p.radius, p.volume_limit));
  return p;
}

ParticleTemplateSphere::ParticleTemplateSphere(std::string fix_id, std::uint32_t group_bit,
                                               ParticleTemplateParams p)
    : core::Fix(std::move(fix_id), "particletemplate/sphere", group_bit), params_(p) {}

double ParticleTemplateSphere::volume() const {
  const double r = params_.radius;
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

std::unique_ptr<core::Fix> make_particletemplate_sphere(FixArgs& a) {
  return std::make_unique<ParticleTemplateSphere>(a.id, a.groupbit,
                                                  parse_particletemplate_sphere(a));
}

}  // namespace servodem::fix
