#include "fix/insert_pack.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/neighbor.h"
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

// ---- insert/pack --------------------------------------------------------------------------

InsertPackParams parse_insert_pack(FixArgs& a) {
  InsertPackParams p;
  script::ArgReader& args = a.args;
  bool have_seed = false, have_dist = false, have_region = false;
  const std::vector<std::string> keywords = {"seed",
                                             "distributiontemplate",
                                             "vel",
                                             "omega",
                                             "insert_every",
                                             "start",
                                             "overlapcheck",
                                             "all_in",
                                             "maxattempt",
                                             "verbose",
                                             "ntry_mc",
                                             "region",
                                             "volumefraction_region",
                                             "particles_in_region",
                                             "mass_in_region"};
  while (!args.done()) {
    const std::string kw = args.choice("an insert/pack keyword", keywords);
    if (kw == "seed") {
      p.seed = args.integer("a seed (a prime > 10000)");
      if (const std::string e = seed_error(p.seed); !e.empty()) args.fail(args.previous(), e);
      have_seed = true;
    } else if (kw == "distributiontemplate") {
      const script::Word& w = args.next("a particledistribution fix ID");
      if (!dynamic_cast<ParticleDistributionDiscrete*>(a.sim.find_fix(w.text))) {
        std::vector<std::string> names;
        for (const auto& f : a.sim.fixes)
          if (dynamic_cast<ParticleDistributionDiscrete*>(f.get())) names.push_back(f->id);
        args.fail(w, fmt::format("could not find particle distribution '{}'{}", w.text,
                                 did_you_mean(w.text, names)));
      }
      p.distribution_id = w.text;
      p.distribution_span = w.span;
      have_dist = true;
    } else if (kw == "vel" || kw == "omega") {
      args.choice(fmt::format("a {} style", kw), {"constant"});
      (kw == "vel" ? p.velocity : p.omega) =
          args.vec3(kw == "vel" ? "a velocity component" : "an angular velocity component");
    } else if (kw == "insert_every") {
      if (args.accept("once")) {
        p.every = 0;
      } else {
        const long long n = args.integer("'once' or a number of steps");
        if (n < 1 || n > 2147483647)  // an int in LIGGGHTS
          args.fail(args.previous(),
                    fmt::format("insert_every must be 'once' or 1..2147483647, got {}", n));
        p.every = n;
      }
    } else if (kw == "start") {
      p.start = args.integer("a time step");
      if (p.start <= a.sim.step)
        args.fail(args.previous(),
                  fmt::format("start ({}) may not be earlier than the next step ({})", p.start,
                              a.sim.step + 1));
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
    } else if (kw == "ntry_mc") {
      // LIGGGHTS estimates region volumes with this many Monte Carlo points; servodem's
      // regions have exact volumes, so the count is checked and has no other effect.
      const long long n = args.integer("a number of Monte Carlo points");
      if (n < 1) args.fail(args.previous(), fmt::format("ntry_mc must be >= 1, got {}", n));
    } else if (kw == "region") {
      const script::Word& w = args.next("a region ID");
      if (!a.sim.regions.count(w.text)) {
        std::vector<std::string> names;
        for (const auto& [k, r] : a.sim.regions) names.push_back(k);
        args.fail(w,
                  fmt::format("could not find region '{}'{}", w.text, did_you_mean(w.text, names)));
      }
      p.region_id = w.text;
      p.region_span = w.span;
      have_region = true;
    } else {
      if (p.has_target)
        args.fail(args.previous(),
                  "insert/pack takes exactly one of volumefraction_region, particles_in_region, "
                  "mass_in_region");
      p.has_target = true;
      if (kw == "particles_in_region") {
        p.target = PackTarget::count;
        p.target_value = static_cast<double>(args.integer("a number of particles"));
      } else {
        p.target = kw == "mass_in_region" ? PackTarget::mass : PackTarget::volume_fraction;
        p.target_value = args.number(kw == "mass_in_region" ? "a mass" : "a volume fraction");
      }
      if (p.target_value < 0) args.fail(args.previous(), fmt::format("{} must be >= 0", kw));
      if (p.target == PackTarget::volume_fraction && p.target_value > 1)
        args.fail(args.previous(),
                  fmt::format("volumefraction_region must be <= 1, got {}", p.target_value));
    }
  }
  if (!have_seed) args.fail(args.command(), "insert/pack: missing 'seed'");
  if (!have_dist) args.fail(args.command(), "insert/pack: missing 'distributiontemplate'");
  if (!have_region) args.fail(args.command(), "insert/pack: missing 'region'");
  if (!p.has_target)
    args.fail(args.command(),
              "insert/pack: missing the target: one of volumefraction_region, particles_in_region, "
              "mass_in_region");
  return p;
}

InsertPack::InsertPack(std::string fix_id, std::uint32_t group_bit, InsertPackParams p,
                       std::int64_t step_now)
    : core::Fix(std::move(fix_id), "insert/pack", group_bit),
      params_(std::move(p)),
      rng_(params_.seed),
      progress_{params_.start >= 0 ? params_.start : step_now + 1, false, 0, 0.0, {}} {}

void InsertPack::init(core::Simulation& sim) {
  dist_ = dynamic_cast<ParticleDistributionDiscrete*>(sim.find_fix(params_.distribution_id));
  if (!dist_)
    setup_error(fmt::format("fix {} insert/pack: particle distribution '{}' no longer exists", id,
                            params_.distribution_id),
                params_.distribution_span);
  dist_->check_types(sim, fmt::format("fix {} insert/pack", id));
  auto it = sim.regions.find(params_.region_id);
  if (it == sim.regions.end())
    setup_error(
        fmt::format("fix {} insert/pack: region '{}' no longer exists", id, params_.region_id),
        params_.region_span);
  region_ = it->second.get();
  Vec3 lo, hi;
  if (!region_->bounding_box(lo, hi))
    setup_error(
        fmt::format("fix {} insert/pack: region '{}' must be bounded (not side out or infinite)",
                    id, params_.region_id),
        params_.region_span);
  // A schedule left behind by reset_timestep catches up with the current step.
  if (!progress_.finished && progress_.next_step <= sim.step) {
    if (params_.every > 0)
      progress_.next_step += ((sim.step - progress_.next_step) / params_.every + 1) * params_.every;
    else
      progress_.next_step = sim.step + 1;
  }
}

bool InsertPack::pre_exchange(core::Simulation& sim) {
  if (progress_.finished || sim.step != progress_.next_step) return false;
  if (params_.every > 0)
    progress_.next_step += params_.every;
  else
    progress_.finished = true;
  return insert(sim) > 0;
}

std::int64_t InsertPack::insert(core::Simulation& sim) {
  const core::Region& region = *region_;
  core::Particles& p = sim.particles;
  Vec3 lo, hi;
  region.bounding_box(lo, hi);

  // What is in the region already (centre inside, as LIGGGHTS counts).
  std::int64_t count_in = 0;
  double mass_in = 0, volume_in = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!region.inside(p.x[i])) continue;
    ++count_in;
    mass_in += p.mass[i];
    volume_in += p.mass[i] / p.density[i];
  }
  std::int64_t wanted = 0;
  switch (params_.target) {
    case PackTarget::count:
      wanted = static_cast<std::int64_t>(params_.target_value) - count_in;
      break;
    case PackTarget::volume_fraction:
      wanted =
          std::llround((params_.target_value * region.volume() - volume_in) / dist_->mean_volume());
      break;
    case PackTarget::mass:
      wanted = std::llround((params_.target_value - mass_in) / dist_->mean_mass());
      break;
  }
  if (wanted <= 0) return 0;
  const std::vector<std::int64_t> counts = dist_->split(wanted, progress_.per_template);

  const double r_new = dist_->max_radius();
  // A local grid: its memory goes when the insertion is done.
  OverlapGrid grid;
  if (params_.overlapcheck) {
    double r_old = 0;
    for (double r : p.radius) r_old = std::max(r_old, r);
    const double margin = r_new + r_old;
    const Vec3 glo = lo - Vec3{margin, margin, margin}, ghi = hi + Vec3{margin, margin, margin};
    grid.reset(sim.box, glo, ghi, r_new + std::max(r_old, r_new),
               p.size() + static_cast<std::size_t>(wanted));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      bool near = true;
      for (int d = 0; d < 3 && near; ++d)
        near =
            sim.box.periodic(d) || (x[d] >= glo[d] - p.radius[i] && x[d] <= ghi[d] + p.radius[i]);
      if (near) grid.add(x, p.radius[i]);
    }
  }

  std::int64_t added = 0;
  double mass_added = 0;
  const auto& entries = dist_->entries();
  for (std::size_t t = 0; t < entries.size(); ++t) {
    const DistributionEntry& e = entries[t];
    Vec3 slo = lo, shi = hi;
    if (params_.all_in) {
      slo += Vec3{e.radius, e.radius, e.radius};
      shi -= Vec3{e.radius, e.radius, e.radius};
    }
    const bool room = slo.x <= shi.x && slo.y <= shi.y && slo.z <= shi.z;
    for (std::int64_t k = 0; k < counts[t] && room; ++k) {
      for (int attempt = 0; attempt < params_.maxattempt; ++attempt) {
        Vec3 x = wrap_into_box(sim.box, rng_.point_in(slo, shi));
        if (params_.all_in ? !region.contains_sphere(x, e.radius) : !region.inside(x)) continue;
        if (params_.overlapcheck && grid.overlaps(x, e.radius)) continue;
        if (params_.overlapcheck) grid.add(x, e.radius);
        add_inserted_particle(sim, e, x, groupbit, params_.velocity, params_.omega);
        ++added;
        mass_added += e.mass;
        break;
      }
    }
  }
  progress_.inserted += added;
  progress_.mass_inserted += mass_added;
  if (added < wanted) {
    const std::string msg = fmt::format(
        "Particle insertion: Less insertions than requested (fix {} insert/pack at step {}: {} of "
        "{} "
        "particles inserted, {:.6g} of {:.6g} kg; try a larger region, a smaller target or more "
        "maxattempt)",
        id, sim.step, added, wanted, mass_added, [&] {
          double m = 0;
          for (std::size_t t = 0; t < entries.size(); ++t)
            m += static_cast<double>(counts[t]) * entries[t].mass;
          return m;
        }());
    sim.warn(msg);
  }
  if (params_.verbose)
    sim.console.to_both(
        fmt::format("fix {} insert/pack: inserted {} particles ({:.6g} kg) at step {}\n", id, added,
                    mass_added, sim.step));
  return added;
}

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

void InsertPack::write_restart(core::StateWriter& out) const {
  rng_.write(out);
  progress_.write(out);
}

void InsertPack::read_restart(core::StateReader& in, int /*version*/) {
  rng_.read(in);
  progress_.read(in);
}

std::unique_ptr<core::Fix> make_insert_pack(FixArgs& a) {
  return std::make_unique<InsertPack>(a.id, a.groupbit, parse_insert_pack(a), a.sim.step);
}

}  // namespace servodem::fix
