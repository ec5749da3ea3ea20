#include "fix/insertion.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lookup.h"
#include "fix/particletemplate_sphere.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

// ---- the overlap grid ---------------------------------------------------------------------

void OverlapGrid::reset(const core::Box& box, Vec3 lo, Vec3 hi, double min_cell,
                        std::size_t expected) {
  for (int d = 0; d < 3; ++d) {
    wrap_[d] = box.defined && box.periodic(d);
    if (wrap_[d]) {
      lo[d] = box.lo[d];
      hi[d] = box.hi[d];
    }
  }
  lo_ = lo;
  len_ = hi - lo;
  const double max_cells = 8.0 * static_cast<double>(expected) + 1000.0;
  double cell = std::max(min_cell, 1e-300);
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d)
      total *= std::max(1.0, std::floor(std::max(len_[d], 1e-300) / cell));
    if (total <= max_cells) break;
    cell *= std::cbrt(total / max_cells) * 1.0001;
  }
  for (int d = 0; d < 3; ++d) {
    const double len = std::max(len_[d], 1e-300);
    n_[d] = static_cast<int>(std::max(1.0, std::floor(len / cell)));
    inv_[d] = n_[d] / len;
  }
  head_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], -1);
  next_.clear();
  x_.clear();
  r_.clear();
  next_.reserve(expected);
  x_.reserve(expected);
  r_.reserve(expected);
}

int OverlapGrid::cell_coord(int d, double x) const {
  double t = (x - lo_[d]) * inv_[d];
  if (wrap_[d]) {
    t -= n_[d] * std::floor(t / n_[d]);
    const int c = static_cast<int>(t);
    return c >= n_[d] ? n_[d] - 1 : c;
  }
  return t <= 0.0 ? 0 : (t >= n_[d] ? n_[d] - 1 : static_cast<int>(t));
}

void OverlapGrid::add(const Vec3& x, double r) {
  const int c = (cell_coord(2, x.z) * n_[1] + cell_coord(1, x.y)) * n_[0] + cell_coord(0, x.x);
  next_.push_back(head_[static_cast<std::size_t>(c)]);
  head_[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(r_.size());
  x_.push_back(x);
  r_.push_back(r);
}

bool OverlapGrid::overlaps(const Vec3& x, double r) const {
  int lists[3][3], counts[3];
  for (int d = 0; d < 3; ++d) {
    const int c = cell_coord(d, x[d]);
    counts[d] = 0;
    for (int o = -1; o <= 1; ++o) {
      int j = c + o;
      if (j < 0 || j >= n_[d]) {
        if (!wrap_[d]) continue;
        j = (j + n_[d]) % n_[d];
      }
      bool seen = false;
      for (int k = 0; k < counts[d]; ++k) seen = seen || lists[d][k] == j;
      if (!seen) lists[d][counts[d]++] = j;
    }
  }
  const bool any_wrap = wrap_[0] || wrap_[1] || wrap_[2];
  for (int c = 0; c < counts[2]; ++c)
    for (int b = 0; b < counts[1]; ++b)
      for (int a = 0; a < counts[0]; ++a) {
        const int cell = (lists[2][c] * n_[1] + lists[1][b]) * n_[0] + lists[0][a];
        for (std::int32_t k = head_[static_cast<std::size_t>(cell)]; k >= 0;
             k = next_[static_cast<std::size_t>(k)]) {
          Vec3 d = x - x_[static_cast<std::size_t>(k)];
          if (any_wrap)
            for (int e = 0; e < 3; ++e) {
              if (!wrap_[e]) continue;
              if (d[e] > 0.5 * len_[e])
                d[e] -= len_[e];
              else if (d[e] < -0.5 * len_[e])
                d[e] += len_[e];
            }
          const double reach = r + r_[static_cast<std::size_t>(k)];
          if (norm2(d) < reach * reach) return true;
        }
      }
  return false;
}

// ---- shared by the insertion fixes --------------------------------------------------------

Vec3 wrap_into_box(const core::Box& box, Vec3 x) {
  for (int d = 0; d < 3; ++d) {
    if (!box.periodic(d)) continue;
    const double len = box.length(d);
    x[d] -= len * std::floor((x[d] - box.lo[d]) / len);
    if (x[d] >= box.hi[d]) x[d] = box.lo[d];
  }
  return x;
}

std::size_t add_inserted_particle(core::Simulation& sim, const DistributionEntry& e, const Vec3& x,
                                  std::uint32_t groupbit, const Vec3& v, const Vec3& omega) {
  core::Particles& p = sim.particles;
  const std::size_t i = p.add(p.max_id() + 1, e.type, x, e.radius, e.density);
  p.mask[i] = 1u | groupbit;
  p.v[i] = v;
  p.omega[i] = omega;
  return i;
}

// ---- the shared keywords -------------------------------------------------------------------

bool InsertionKeywords::parse(const std::string& kw, InsertionParams& p) {
  script::ArgReader& args = a_.args;
  p.command_span = args.command().span;
  const bool first = first_;
  first_ = false;
  if (first && kw != "seed")
    args.fail(
        args.previous(),
        fmt::format(
            "{}: expecting keyword 'seed' first (LIGGGHTS reads the seed as the first keyword)",
            style_));
  static const std::vector<std::string> shared = {"seed",         "distributiontemplate",
                                                  "vel",          "omega",
                                                  "insert_every", "start",
                                                  "overlapcheck", "all_in",
                                                  "maxattempt",   "verbose",
                                                  "nparticles",   "mass",
                                                  "particlerate", "massrate"};
  const bool is_shared = std::find(shared.begin(), shared.end(), kw) != shared.end();
  if (!is_shared && first_style_kw_.empty()) first_style_kw_ = kw;
  if (is_shared && !first_style_kw_.empty())
    args.fail(args.previous(),
              fmt::format("{}: '{}' must come before '{}': LIGGGHTS 3.8 reads the insertion "
                          "keywords shared by all insert styles only before the style's own ({})",
                          style_, kw, first_style_kw_,
                          kw == "distributiontemplate" ? "have to define a 'distributiontemplate'"
                                                       : "unknown keyword"));
  if (kw == "seed") {
    p.seed = args.integer("a seed (a prime > 10000)");
    seed_word_ = args.previous();
    if (const std::string e = seed_error(p.seed); !e.empty()) args.fail(args.previous(), e);
    seed_ = p.seed;
    have_seed_ = true;
  } else if (kw == "distributiontemplate") {
    const script::Word& w = args.next("a particledistribution fix ID");
    core::fix_or_error<ParticleDistributionDiscrete>(
        a_.sim, w.text, w.span, fmt::format("could not find particle distribution '{}'", w.text));
    p.distribution_id = w.text;
    p.distribution_span = w.span;
    dist_id_ = w.text;
    have_dist_ = true;
  } else if (kw == "vel" || kw == "omega") {
    args.choice(fmt::format("a {} style", kw), {"constant"});
    (kw == "vel" ? p.velocity : p.omega) =
        args.vec3(kw == "vel" ? "a velocity component" : "an angular velocity component");
  } else if (kw == "insert_every") {
    if (every_once_ && args.accept("once")) {
      p.every = 0;
    } else {
      const long long n =
          args.integer(every_once_ ? "'once' or a number of steps" : "a number of steps");
      // LIGGGHTS holds it in an int; a larger period would overflow the step arithmetic.
      if (n < 1 || n > 2147483647)
        args.fail(args.previous(), fmt::format("insert_every must be {}1..2147483647, got {}",
                                               every_once_ ? "'once' or " : "", n));
      p.every = n;
    }
  } else if (kw == "start") {
    p.start = args.integer("a time step");
    if (p.start <= a_.sim.step)
      args.fail(args.previous(),
                fmt::format("start ({}) may not be earlier than the next step ({})", p.start,
                            a_.sim.step + 1));
  } else if (kw == "overlapcheck") {
    p.overlapcheck = args.yes_no();
  } else if (kw == "all_in") {
    p.all_in = args.yes_no();
  } else if (kw == "maxattempt") {
    const long long n = args.integer("a number of attempts");
    if (n < 1) args.fail(args.previous(), fmt::format("maxattempt must be >= 1, got {}", n));
    p.maxattempt = static_cast<int>(std::min(n, 1000000000LL));
  } else if (kw == "verbose") {
    p.verbose = args.yes_no();
  } else {
    return false;
  }
  return true;
}

void InsertionKeywords::require(bool have, const char* what) const {
  if (!have) a_.args.fail(a_.args.command(), fmt::format("{}: missing '{}'", style_, what));
}

void InsertionKeywords::require_shared() const {
  require(have_seed_, "seed");
  require(have_dist_, "distributiontemplate");
  // LIGGGHTS' generators would draw correlated streams from equal seeds.
  const auto* dist = dynamic_cast<const ParticleDistributionDiscrete*>(a_.sim.find_fix(dist_id_));
  if (!dist) return;
  std::vector<std::int64_t> seeds = {dist->seed()};
  for (const DistributionEntry& e : dist->entries())
    if (const auto* t = dynamic_cast<const ParticleTemplateSphere*>(a_.sim.find_fix(e.template_id)))
      seeds.push_back(t->params().seed);
  if (std::find(seeds.begin(), seeds.end(), seed_) == seeds.end()) return;
  std::vector<std::int64_t> valid;
  for (long long q : primes_above(10000, 64))
    if (std::find(seeds.begin(), seeds.end(), q) == seeds.end() && valid.size() < 5)
      valid.push_back(q);
  a_.args.fail(
      seed_word_,
      fmt::format("Random number generation: It is required that all the random seeds of this fix "
                  "{}, the random seed of particle distribution fix (id {}) and all random seeds "
                  "of the particletemplate fixes it uses are different; seed {} is also used by "
                  "{}; different seeds would be {}",
                  style_, dist_id_, seed_,
                  seeds.front() == seed_ ? "the distribution" : "a template",
                  fmt::join(valid, ", ")));
}

// ---- progress and feed rate -----------------------------------------------------------------

void InsertionProgress::write(core::StateWriter& out) const {
  out.put_i64(next_step);
  out.put_bool(finished);
  out.put_i64(inserted);
  out.put_double(mass_inserted);
  out.put_u64(per_template.size());
  for (std::int64_t c : per_template) out.put_i64(c);
}

void InsertionProgress::read(core::StateReader& in) {
  next_step = in.get_i64();
  finished = in.get_bool();
  inserted = in.get_i64();
  mass_inserted = in.get_double();
  per_template.resize(in.get_count(8));
  for (std::int64_t& c : per_template) c = in.get_i64();
  // Steps and counts far beyond any run (2^62) would overflow the step arithmetic: a damaged
  // file, not a state a run can reach.
  constexpr std::int64_t limit = std::int64_t{1} << 62;
  bool ok = next_step >= 0 && next_step <= limit && inserted >= 0 && inserted <= limit &&
            std::isfinite(mass_inserted) && mass_inserted >= 0.0;
  for (const std::int64_t c : per_template) ok = ok && c >= 0 && c <= limit;
  if (!ok)
    io_error(
        fmt::format("{}: an insertion's progress is impossible (next step {}, {} inserted, "
                    "{} kg)",
                    in.what(), next_step, inserted, mass_inserted));
}

bool FeedRate::parse(script::ArgReader& args, const std::string& kw) {
  if (kw == "nparticles" || kw == "mass") {
    if (total >= 0) args.fail(args.previous(), "give only one of nparticles and mass");
    total = kw == "nparticles" ? static_cast<double>(args.integer("a number of particles"))
                               : args.number("a mass");
    if (total < 0) args.fail(args.previous(), fmt::format("{} must be >= 0", kw));
    if (kw == "nparticles" && total > static_cast<double>(kMaxInsertionCount))
      args.fail(args.previous(),
                fmt::format("nparticles must be at most {} (LIGGGHTS counts particles in an int), "
                            "got {:.0f}",
                            kMaxInsertionCount, total));
    if ((kw == "mass") != by_mass && rate >= 0)
      args.fail(args.previous(), "use nparticles with particlerate and mass with massrate");
    by_mass = kw == "mass";
  } else if (kw == "particlerate" || kw == "massrate") {
    if (rate >= 0) args.fail(args.previous(), "give only one of particlerate and massrate");
    rate = args.number(kw == "particlerate" ? "a rate in particles/s" : "a rate in kg/s");
    if (rate <= 0) args.fail(args.previous(), fmt::format("{} must be > 0", kw));
    if ((kw == "massrate") != by_mass && total >= 0)
      args.fail(args.previous(), "use nparticles with particlerate and mass with massrate");
    by_mass = kw == "massrate";
  } else {
    return false;
  }
  return true;
}

void FeedRate::require(const InsertionKeywords& keywords) const {
  keywords.require(total >= 0, "nparticles' or 'mass");
  keywords.require(rate > 0, "particlerate' or 'massrate");
}

std::int64_t FeedRate::due(double dt, std::int64_t every, double mean_mass,
                           InsertionProgress& progress) {
  const double amount = rate * static_cast<double>(every) * dt + carry;
  const double unit = by_mass ? mean_mass : 1.0;
  std::int64_t wanted = static_cast<std::int64_t>(std::floor(amount / unit));
  carry = amount - static_cast<double>(wanted) * unit;
  // The total is a particle count, as in LIGGGHTS: a mass gives floor(mass / mean mass)
  // particles, whatever the masses of those inserted add up to.
  const std::int64_t left = total_count(mean_mass) - progress.inserted;
  if (wanted >= left) {
    wanted = std::max<std::int64_t>(0, left);
    progress.finished = true;
  }
  return wanted;
}

void FeedRate::check_total(double mean_mass, const std::string& me, const SourceSpan& span) const {
  if (by_mass && !(total / mean_mass <= static_cast<double>(kMaxInsertionCount)))
    setup_error(fmt::format("{}: mass {:g} kg is {:.3g} particles, more than the {} an insertion "
                            "fix may insert (LIGGGHTS counts them in an int)",
                            me, total, total / mean_mass, kMaxInsertionCount),
                span);
}

std::int64_t FeedRate::total_count(double mean_mass) const {
  if (!by_mass) return static_cast<std::int64_t>(total);
  const double n = std::floor(total / mean_mass * (1.0 + 1e-12));
  return static_cast<std::int64_t>(std::min(n, static_cast<double>(kMaxInsertionCount)));
}

std::string FeedRate::start_report(const std::string& fix_id, std::int64_t every, double dt,
                                   double mean_mass) const {
  // LIGGGHTS' numbers: the rate in particles/s and kg/s, particles per insertion, the total
  // count and its mass, and the steps from the first insertion to the last.
  const double prate = by_mass ? rate / mean_mass : rate;
  const double per = prate * static_cast<double>(every) * dt;
  const std::int64_t n = total_count(mean_mass);
  const double span =
      static_cast<double>(n) <= per ? 0.0 : std::floor(static_cast<double>(n) / per) * every;
  return fmt::format(
      "INFO: Particle insertion {}: {:f} particles every {} steps - particle rate {:f}  (mass "
      "rate {:e})\n      {} particles (mass {:e}) within {:.0f} steps",
      fix_id, per, every, prate, prate * mean_mass, n, static_cast<double>(n) * mean_mass, span);
}

void FeedRate::write(core::StateWriter& out) const { out.put_double(carry); }

void FeedRate::read(core::StateReader& in, const std::string& fix_id) {
  carry = in.get_double();
  // The carried fraction of one particle (or of its mass) is in [0, 1 particle or 1 mean
  // mass): anything else is a damaged file.
  if (!(carry >= 0.0 && carry < 1e12))
    io_error(
        fmt::format("{}: fix {} holds an impossible insertion carry {}", in.what(), fix_id, carry));
}

// ---- region sampling --------------------------------------------------------------------------

bool parse_region_keyword(FixArgs& a, const std::string& kw, std::string& region_id,
                          SourceSpan& region_span, std::int64_t* ntry_mc) {
  script::ArgReader& args = a.args;
  if (kw == "ntry_mc") {
    const long long n = args.integer("a number of Monte Carlo points");
    // LIGGGHTS 3.8 refuses fewer than 1000; an int there.
    if (n < 1000 || n > 2147483647LL)
      args.fail(
          args.previous(),
          fmt::format("ntry_mc must be from 1000 to 2147483647 (as LIGGGHTS 3.8), got {}", n));
    if (ntry_mc) *ntry_mc = n;
    return true;
  }
  if (kw != "region") return false;
  const script::Word& w = args.next("a region ID");
  core::region_or_error(a.sim, w.text, w.span, fmt::format("could not find region '{}'", w.text));
  region_id = w.text;
  region_span = w.span;
  return true;
}

void RegionSampler::init(const core::Simulation& sim, const std::string& region_id,
                         const SourceSpan& span, const std::string& me) {
  auto it = sim.regions.find(region_id);
  if (it == sim.regions.end())
    setup_error(fmt::format("{}: region '{}' no longer exists", me, region_id), span);
  region_ = it->second.get();
  Vec3 lo, hi;
  if (!region_->bounding_box(lo, hi))
    setup_error(
        fmt::format("{}: region '{}' must be bounded (not side out or infinite)", me, region_id),
        span);
}

bool RegionSampler::prepare(double r, bool all_in) {
  // Points are drawn in the whole bounding box, all_in or not, as LIGGGHTS 3.8 draws them (its
  // sequence of positions depends on it); all_in only rejects more of them.
  bounds(slo_, shi_);
  Vec3 lo = slo_, hi = shi_;
  if (all_in) {
    lo += Vec3{r, r, r};
    hi -= Vec3{r, r, r};
  }
  return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
}

bool RegionSampler::sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) {
  // As LIGGGHTS draws: points of the bounding box until one is in the (shrunk) region; these
  // draws are not attempts. The cap only guards a region that fills almost none of its box.
  for (int draw = 0; draw < 100000; ++draw) {
    x = wrap_into_box(box, rng.point_in(slo_, shi_));
    if (all_in ? region_->contains_sphere(x, r) : region_->inside(x)) {
      // A centre closer than r to the box faces is a failed attempt (LIGGGHTS keeps new
      // particles off the borders of its sub-domain).
      if (!box.defined) return true;
      for (int d = 0; d < 3; ++d)
        if (x[d] - box.lo[d] < r || box.hi[d] - x[d] < r) return false;
      return true;
    }
  }
  return false;
}

// ---- LIGGGHTS' region draws ---------------------------------------------------------------

void RegionDraws::init(const core::Simulation& sim, const core::Region& region) {
  if (!estimated_) estimate(sim, region);
  estimated_ = true;
  box_may_change_ = sim.box.any_shrink_wrapped();
  for (const auto& f : sim.fixes) box_may_change_ = box_may_change_ || f->style == "deform";
}

void RegionDraws::after_count(const core::Simulation& sim, const core::Region& region) {
  if (box_may_change_) estimate(sim, region);
}

void RegionDraws::estimate(const core::Simulation& sim, const core::Region& region) {
  // A volume fraction is of this estimate in LIGGGHTS 3.8, not of the exact volume: the count
  // it gives (and the draws after it) are LIGGGHTS'.
  Vec3 lo, hi;
  region.bounding_box(lo, hi);
  std::int64_t inside = 0;
  for (std::int64_t k = 0; k < ntry_mc_; ++k) {
    const Vec3 x = rng_.point_in(lo, hi);
    bool in_box = true;
    for (int d = 0; d < 3 && sim.box.defined; ++d)
      in_box = in_box && x[d] >= sim.box.lo[d] && x[d] < sim.box.hi[d];
    if (in_box && region.inside(x)) ++inside;
  }
  const Vec3 span = hi - lo;
  volume_ =
      static_cast<double>(inside) / static_cast<double>(ntry_mc_) * (span.x * span.y * span.z);
}

void RegionDraws::write(core::StateWriter& out) const {
  rng_.write(out);
  out.put_bool(estimated_);
  out.put_double(volume_);
}

void RegionDraws::read(core::StateReader& in, bool present, const std::string& fix_id) {
  if (!present) {
    estimated_ = false;
    return;
  }
  rng_.read(in);
  if (rng_.state() < 1 || rng_.state() > 2147483646)
    io_error(fmt::format("{}: fix {} holds an impossible generator state {}", in.what(), fix_id,
                         rng_.state()));
  estimated_ = in.get_bool();
  volume_ = in.get_double();
  if (!(volume_ >= 0 && volume_ < 1e300))
    io_error(
        fmt::format("{}: fix {} holds an impossible region volume {}", in.what(), fix_id, volume_));
}

// ---- the insertion base -----------------------------------------------------------------------

Insertion::Insertion(std::string fix_id, std::string style, std::uint32_t group_bit,
                     const InsertionParams& shared, std::int64_t step_now)
    : core::Fix(std::move(fix_id), std::move(style), group_bit),
      shared_(shared),
      rng_(shared_.seed),
      progress_{shared_.start >= 0 ? shared_.start : step_now + 1, false, 0, 0.0, {}},
      last_step_(step_now) {}

std::string Insertion::me() const { return fmt::format("fix {} {}", id, style); }

void Insertion::init(core::Simulation& sim) {
  dist_ = dynamic_cast<ParticleDistributionDiscrete*>(sim.find_fix(shared_.distribution_id));
  if (!dist_)
    setup_error(fmt::format("{}: particle distribution '{}' no longer exists", me(),
                            shared_.distribution_id),
                shared_.distribution_span);
  dist_->check_types(sim, me());
  init_style(sim);
  // reset_timestep since the last step seen moves the schedule with the clock (LIGGGHTS'
  // FixInsert::reset_timestep), so a restarted stream goes on inserting.
  if (last_step_ >= 0 && last_step_ != sim.step) {
    const std::int64_t delta = sim.step - last_step_;
    if (!progress_.finished)
      progress_.next_step = std::max<std::int64_t>(0, progress_.next_step + delta);
    shift_steps(sim, delta);
  }
  last_step_ = sim.step;
  // LIGGGHTS' report of what the fix will insert, once per fix (its setup_flag).
  if (!start_reported_) sim.console.to_both(start_report(sim) + "\n");
  start_reported_ = true;
  // A schedule still behind the current step (a version-1 restart) catches up.
  if (!progress_.finished && progress_.next_step <= sim.step) {
    if (period_ > 0)
      progress_.next_step += ((sim.step - progress_.next_step) / period_ + 1) * period_;
    else
      progress_.next_step = sim.step + 1;
  }
}

bool Insertion::pre_exchange(core::Simulation& sim) {
  last_step_ = sim.step;
  if (progress_.finished || sim.step != progress_.next_step) return false;
  if (period_ > 0)
    progress_.next_step += period_;
  else
    progress_.finished = true;
  return insert(sim) > 0;
}

void Insertion::check_region_in_box(const core::Simulation& sim,
                                    const InsertionVolume& where) const {
  // LIGGGHTS 3.8 refuses a region reaching outside the box when any side of the box is fixed
  // (particles placed there would be lost at once); checked at each insertion, as the box of
  // shrink-wrapped sides moves.
  const std::string region_id = where.boxed_region_id();
  if (region_id.empty()) return;
  Vec3 lo, hi;
  where.bounds(lo, hi);
  const core::Box& box = sim.box;
  const char* axes = "xyz";
  for (int d = 0; d < 3; ++d) {
    if (lo[d] >= box.lo[d] && hi[d] <= box.hi[d]) continue;
    bool any_fixed = false;
    for (const auto& sides : box.boundary)
      for (const auto side : sides) any_fixed = any_fixed || side == core::BoundaryStyle::fixed;
    if (!any_fixed) return;
    setup_error(fmt::format("{}: insertion region '{}' extends outside the simulation box in {} "
                            "({:g} to {:g} m, the box {:g} to {:g} m) and the box has a fixed "
                            "boundary, which LIGGGHTS 3.8 refuses too: keep the region inside "
                            "the box, or make the boundaries non-fixed (m, s or p)",
                            me(), region_id, axes[d], lo[d], hi[d], box.lo[d], box.hi[d]),
                shared_.command_span);
  }
}

std::int64_t Insertion::attempt_budget(std::int64_t wanted) const {
  return wanted > std::numeric_limits<std::int64_t>::max() / shared_.maxattempt
             ? std::numeric_limits<std::int64_t>::max()
             : wanted * shared_.maxattempt;
}

std::int64_t Insertion::insert(core::Simulation& sim) {
  const std::int64_t wanted = due(sim);
  if (wanted <= 0) return 0;
  if (wanted > kMaxInsertionCount)
    setup_error(fmt::format("{}: {} particles due at step {}, more than the {} one insertion may "
                            "place (LIGGGHTS counts them in an int): lower the target or the rate",
                            me(), wanted, sim.step, kMaxInsertionCount),
                shared_.command_span);
  const std::vector<std::int64_t> counts = dist_->split(wanted, progress_.per_template);
  core::Particles& p = sim.particles;
  InsertionVolume& where = volume();
  check_region_in_box(sim, where);

  // A local grid of the particles near the sampled volume: its memory goes when the
  // insertion is done.
  OverlapGrid grid;
  if (shared_.overlapcheck) {
    const double r_new = dist_->max_radius();
    double r_old = 0;
    for (double r : p.radius) r_old = std::max(r_old, r);
    const double margin = r_new + r_old;
    Vec3 lo, hi;
    where.bounds(lo, hi);
    lo -= Vec3{margin, margin, margin};
    hi += Vec3{margin, margin, margin};
    const auto near = [&](std::size_t i) {
      bool in = true;
      for (int d = 0; d < 3 && in; ++d)
        in = sim.box.periodic(d) ||
             (p.x[i][d] >= lo[d] - p.radius[i] && p.x[i][d] <= hi[d] + p.radius[i]);
      return in;
    };
    std::size_t nearby = 0;
    for (std::size_t i = 0; i < p.size(); ++i) nearby += near(i);
    // Sized for what is wanted, up to a million more: a larger wish rarely all fits.
    grid.reset(sim.box, lo, hi, r_new + std::max(r_old, r_new),
               nearby + static_cast<std::size_t>(std::min<std::int64_t>(wanted, 1 << 20)));
    for (std::size_t i = 0; i < p.size(); ++i)
      if (near(i)) grid.add(p.x[i], p.radius[i]);
  }

  // The attempts are a budget for the whole insertion (maxattempt per particle wanted), spent
  // largest particles first, as LIGGGHTS spends them: a particle that finds room early leaves
  // attempts to those placed into the denser packing later.
  std::int64_t added = 0;
  double mass_added = 0;
  const auto& entries = dist_->entries();
  const std::int64_t budget = attempt_budget(wanted);
  std::int64_t tries = 0;
  bool exhausted = false;
  for (std::size_t t = 0; t < entries.size() && !exhausted; ++t) {
    const DistributionEntry& e = entries[t];
    if (counts[t] == 0) continue;
    const bool room = where.prepare(e.radius, shared_.all_in);
    for (std::int64_t k = 0; k < counts[t] && room && !exhausted; ++k) {
      bool placed = false;
      while (!placed && !(exhausted = tries >= budget)) {
        ++tries;
        Vec3 x;
        if (!where.sample(position_rng(), sim.box, e.radius, shared_.all_in, x)) continue;
        // LIGGGHTS 3.8 draws the last attempt's point but never tests it.
        if (tries == budget) continue;
        if (shared_.overlapcheck && grid.overlaps(x, e.radius)) continue;
        if (shared_.overlapcheck) grid.add(x, e.radius);
        on_placed(sim, add_inserted_particle(sim, e, x, groupbit, shared_.velocity, shared_.omega));
        ++added;
        mass_added += e.mass;
        placed = true;
      }
    }
  }
  progress_.inserted += added;
  progress_.mass_inserted += mass_added;
  if (shared_.verbose)
    sim.console.to_both(
        fmt::format("INFO: Particle insertion {}: inserted {} particle templates (mass {:e}) at "
                    "step {}\n - a total of {} particle templates (mass {:e}) inserted so far.\n",
                    id, added, mass_added, sim.step, progress_.inserted, progress_.mass_inserted));
  if (added < wanted) {
    double mass_wanted = 0;
    for (std::size_t t = 0; t < entries.size(); ++t)
      mass_wanted += static_cast<double>(counts[t]) * entries[t].mass;
    sim.warn(fmt::format(
        "Particle insertion: Less insertions than requested ({} at step {}: {} of {} particles "
        "inserted{})",
        me(), sim.step, added, wanted, shortfall_advice(mass_added, mass_wanted)));
  }
  return added;
}

void Insertion::write_restart(core::StateWriter& out) const {
  rng_.write(out);
  progress_.write(out);
  out.put_i64(last_step_);
  write_style_state(out);
}

void Insertion::read_restart(core::StateReader& in, int version) {
  rng_.read(in);
  progress_.read(in);
  last_step_ = -1;
  if (version >= 2) {
    last_step_ = in.get_i64();
    if (last_step_ < -1 || last_step_ > (std::int64_t{1} << 62))
      io_error(
          fmt::format("{}: fix {} holds an impossible last step {}", in.what(), id, last_step_));
  }
  read_style_state(in, version);
}

}  // namespace servodem::fix
