#include "fix/particledistribution_discrete.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/lookup.h"
#include "fix/particletemplate_sphere.h"
#include "fix/random_park.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

DistributionParams parse_particledistribution_discrete(FixArgs& a, bool number_based) {
  DistributionParams p;
  p.number_based = number_based;
  script::ArgReader& args = a.args;
  p.seed = args.integer("a seed (a prime > 10000)");
  if (const std::string e = seed_error(p.seed); !e.empty()) args.fail(args.previous(), e);
  const long long n = args.integer("the number of templates");
  if (n < 1)
    args.fail(args.previous(), fmt::format("the number of templates must be >= 1, got {}", n));
  if (args.remaining() != static_cast<std::size_t>(2 * n)) {
    const script::Word& at = args.remaining() > 0 ? args.words().back() : args.previous();
    args.fail(at, fmt::format("# of templates does not match # of arguments: {} template(s) need "
                              "{} words (ID weight pairs), got {}",
                              n, 2 * n, args.remaining()));
  }
  double sum = 0;
  for (long long k = 0; k < n; ++k) {
    const script::Word& id = args.next("a particle template ID");
    core::Fix* f = a.sim.find_fix(id.text);
    auto* t = dynamic_cast<ParticleTemplateSphere*>(f);
    if (!t)
      core::fix_or_error<ParticleTemplateSphere>(
          a.sim, id.text, id.span,
          fmt::format("{} '{}' is not a particletemplate/sphere fix",
                      f ? "fix" : "could not find particle template", id.text));
    for (const auto& e : p.entries)
      if (e.template_id == id.text)
        args.fail(id, fmt::format("particle template '{}' is used twice", id.text));
    const double w = args.number("a weight");
    if (w < 0) args.fail(args.previous(), fmt::format("invalid weight {} (must be >= 0)", w));
    DistributionEntry e;
    e.template_id = id.text;
    e.type = t->type();
    e.radius = t->radius();
    e.density = t->density();
    e.mass = t->mass();
    e.volume = t->volume();
    e.weight = w;
    e.given_index = p.entries.size();
    sum += w;
    p.entries.push_back(e);
  }
  if (sum <= 0) args.fail(args.previous(), "the weights sum to 0");
  if (std::abs(sum - 1.0) > 1e-10)
    a.sim.console.warning(
        "particledistribution/discrete: sum of distribution weights != 1, normalizing "
        "distribution");
  finish_distribution(p);
  return p;
}

void finish_distribution(DistributionParams& p) {
  double sum = 0;
  for (const auto& e : p.entries) sum += e.weight;
  double number_sum = 0;
  for (auto& e : p.entries) {
    e.weight /= sum;
    e.fraction = p.number_based ? e.weight : e.weight / e.mass;
    number_sum += e.fraction;
  }
  for (auto& e : p.entries) e.fraction /= number_sum;
  std::stable_sort(
      p.entries.begin(), p.entries.end(),
      [](const DistributionEntry& a, const DistributionEntry& b) { return a.radius > b.radius; });
}

ParticleDistributionDiscrete::ParticleDistributionDiscrete(std::string fix_id,
                                                           std::uint32_t group_bit,
                                                           DistributionParams p)
    : core::Fix(std::move(fix_id), "particledistribution/discrete", group_bit),
      params_(std::move(p)),
      rng_(params_.seed) {}

double ParticleDistributionDiscrete::max_radius() const {
  double r = 0;
  for (const auto& e : params_.entries) r = std::max(r, e.radius);
  return r;
}

double ParticleDistributionDiscrete::mean_mass() const {
  double m = 0;
  for (const auto& e : params_.entries) m += e.fraction * e.mass;
  return m;
}

double ParticleDistributionDiscrete::mean_volume() const {
  double v = 0;
  for (const auto& e : params_.entries) v += e.fraction * e.volume;
  return v;
}

std::vector<std::int64_t> ParticleDistributionDiscrete::split(std::int64_t n,
                                                              std::vector<std::int64_t>& done) {
  const std::size_t k = params_.entries.size();
  done.resize(k, 0);
  std::vector<std::int64_t> out(k, 0);
  if (n <= 0) return out;
  // In the order the templates were given: the draw walks their fractional parts in it.
  std::vector<std::size_t> given(k);
  for (std::size_t i = 0; i < k; ++i) given[params_.entries[i].given_index] = i;
  std::vector<double> remainder(k);
  std::int64_t truncated = 0;
  for (std::size_t g = 0; g < k; ++g) {
    const std::size_t i = given[g];
    const double share = static_cast<double>(n) * params_.entries[i].fraction;
    out[i] = static_cast<std::int64_t>(share);
    truncated += out[i];
    remainder[g] = share - static_cast<double>(out[i]);
  }
  const std::int64_t gap = n - truncated;
  for (std::int64_t m = 0; m < gap; ++m) {
    const double r = rng_.uniform() * static_cast<double>(gap);
    std::size_t g = 0;
    double sum = remainder[0];
    while (sum < r && g + 1 < k) sum += remainder[++g];
    ++out[given[g]];
  }
  for (std::size_t i = 0; i < k; ++i) done[i] += out[i];
  return out;
}

void ParticleDistributionDiscrete::write_restart(core::StateWriter& out) const { rng_.write(out); }

void ParticleDistributionDiscrete::read_restart(core::StateReader& in, int /*version*/) {
  rng_.read(in);
  if (rng_.state() < 1 || rng_.state() > 2147483646)
    io_error(fmt::format("{}: fix {} holds an impossible generator state {}", in.what(), id,
                         rng_.state()));
}

void ParticleDistributionDiscrete::check_types(const core::Simulation& sim,
                                               const std::string& user) const {
  for (const auto& e : params_.entries)
    if (e.type > sim.ntypes)
      setup_error(
          fmt::format("{}: particle template '{}' has atom_type {} but the box has {} atom type(s)",
                      user, e.template_id, e.type, sim.ntypes),
          defined_at);
}

std::unique_ptr<core::Fix> make_particledistribution_discrete(FixArgs& a) {
  return std::make_unique<ParticleDistributionDiscrete>(
      a.id, a.groupbit, parse_particledistribution_discrete(a, false));
}

std::unique_ptr<core::Fix> make_particledistribution_discrete_numberbased(FixArgs& a) {
  return std::make_unique<ParticleDistributionDiscrete>(
      a.id, a.groupbit, parse_particledistribution_discrete(a, true));
}

}  // namespace servodem::fix
