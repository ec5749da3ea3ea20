#include "fix/insert_stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fix/mesh_surface.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

InsertStreamParams parse_insert_stream(FixArgs& a) {
  InsertStreamParams p;
  script::ArgReader& args = a.args;
  bool have_seed = false, have_dist = false, have_face = false, have_extrude = false;
  const std::vector<std::string> keywords = {
      "seed",     "distributiontemplate", "nparticles",     "mass",           "particlerate",
      "massrate", "insert_every",         "insertion_face", "extrude_length", "vel",
      "omega",    "overlapcheck",         "all_in",         "maxattempt",     "start",
      "verbose"};
  while (!args.done()) {
    const std::string kw = args.choice("an insert/stream keyword", keywords);
    if (kw == "seed") {
      p.seed = args.integer("a seed (a prime > 10000)");
      if (const std::string e = seed_error(p.seed); !e.empty()) args.fail(args.previous(), e);
      have_seed = true;
    } else if (kw == "distributiontemplate") {
      const script::Word& w = args.next("a particledistribution fix ID");
      if (!dynamic_cast<ParticleDistributionDiscrete*>(a.sim.find_fix(w.text)))
        args.fail(w, fmt::format("could not find particle distribution '{}'", w.text));
      p.distribution_id = w.text;
      p.distribution_span = w.span;
      have_dist = true;
    } else if (kw == "nparticles" || kw == "mass") {
      if (p.total >= 0) args.fail(args.previous(), "give only one of nparticles and mass");
      p.total = kw == "nparticles" ? static_cast<double>(args.integer("a number of particles"))
                                   : args.number("a mass");
      if (p.total < 0) args.fail(args.previous(), fmt::format("{} must be >= 0", kw));
      if ((kw == "mass") != p.by_mass && p.rate >= 0)
        args.fail(args.previous(), "use nparticles with particlerate and mass with massrate");
      p.by_mass = kw == "mass";
    } else if (kw == "particlerate" || kw == "massrate") {
      if (p.rate >= 0) args.fail(args.previous(), "give only one of particlerate and massrate");
      p.rate = args.number(kw == "particlerate" ? "a rate in particles/s" : "a rate in kg/s");
      if (p.rate <= 0) args.fail(args.previous(), fmt::format("{} must be > 0", kw));
      if ((kw == "massrate") != p.by_mass && p.total >= 0)
        args.fail(args.previous(), "use nparticles with particlerate and mass with massrate");
      p.by_mass = kw == "massrate";
    } else if (kw == "insert_every") {
      const long long n = args.integer("a number of steps");
      // LIGGGHTS holds it in an int; a larger period would overflow the step arithmetic.
      if (n < 1 || n > 2147483647)
        args.fail(args.previous(), fmt::format("insert_every must be 1..2147483647, got {}", n));
      p.every = n;
    } else if (kw == "insertion_face") {
      const script::Word& w = args.next("a mesh/surface fix ID");
      auto* face = dynamic_cast<MeshSurface*>(a.sim.find_fix(w.text));
      if (!face) {
        std::vector<std::string> names;
        for (const auto& f : a.sim.fixes)
          if (dynamic_cast<MeshSurface*>(f.get())) names.push_back(f->id);
        args.fail(w, fmt::format("could not find mesh '{}' for insertion_face{}", w.text,
                                 did_you_mean(w.text, names)));
      }
      face->used_as_insertion_face = true;
      p.face_id = w.text;
      p.face_span = w.span;
      have_face = true;
    } else if (kw == "extrude_length") {
      p.extrude_length = args.number("a length");
      if (p.extrude_length <= 0) args.fail(args.previous(), "extrude_length must be > 0");
      have_extrude = true;
    } else if (kw == "vel" || kw == "omega") {
      args.choice(fmt::format("a {} style", kw), {"constant"});
      (kw == "vel" ? p.velocity : p.omega) =
          args.vec3(kw == "vel" ? "a velocity component" : "an angular velocity component");
    } else if (kw == "overlapcheck") {
      p.overlapcheck = args.yes_no();
    } else if (kw == "all_in") {
      p.all_in = args.yes_no();
    } else if (kw == "maxattempt") {
      const long long n = args.integer("a number of attempts");
      if (n < 1) args.fail(args.previous(), fmt::format("maxattempt must be >= 1, got {}", n));
      p.maxattempt = static_cast<int>(std::min(n, 1000000000LL));
    } else if (kw == "start") {
      p.start = args.integer("a time step");
      if (p.start <= a.sim.step)
        args.fail(args.previous(),
                  fmt::format("start ({}) may not be earlier than the next step ({})", p.start,
                              a.sim.step + 1));
    } else {
      p.verbose = args.yes_no();
    }
  }
  const auto missing = [&](bool have, const char* what) {
    if (!have) args.fail(args.command(), fmt::format("insert/stream: missing '{}'", what));
  };
  missing(have_seed, "seed");
  missing(have_dist, "distributiontemplate");
  missing(have_face, "insertion_face");
  missing(have_extrude, "extrude_length");
  missing(p.total >= 0, "nparticles' or 'mass");
  missing(p.rate > 0, "particlerate' or 'massrate");
  return p;
}

InsertStream::InsertStream(std::string fix_id, std::uint32_t group_bit, InsertStreamParams p,
                           std::int64_t step_now)
    : core::Fix(std::move(fix_id), "insert/stream", group_bit),
      params_(std::move(p)),
      rng_(params_.seed),
      progress_{params_.start >= 0 ? params_.start : step_now + 1, false, 0, 0.0, {}} {}

void InsertStream::init(core::Simulation& sim) {
  const std::string me = fmt::format("fix {} insert/stream", id);
  dist_ = dynamic_cast<ParticleDistributionDiscrete*>(sim.find_fix(params_.distribution_id));
  if (!dist_)
    setup_error(
        fmt::format("{}: particle distribution '{}' no longer exists", me, params_.distribution_id),
        params_.distribution_span);
  dist_->check_types(sim, me);
  const auto* face = dynamic_cast<const MeshSurface*>(sim.find_fix(params_.face_id));
  if (!face)
    setup_error(fmt::format("{}: mesh '{}' no longer exists", me, params_.face_id),
                params_.face_span);
  const mesh::TriMesh& m = face->mesh();
  if (m.size() == 0)
    setup_error(fmt::format("{}: insertion face '{}' has no triangles", me, params_.face_id),
                params_.face_span);
  corners_.clear();
  cumulative_area_.clear();
  double area = 0;
  Vec3 n0;
  for (int t = 0; t < m.size(); ++t) {
    const Vec3 a = m.node(t, 0), b = m.node(t, 1), c = m.node(t, 2);
    const Vec3 cr = cross(b - a, c - a);
    const double len = norm(cr);
    if (t == 0) n0 = cr / len;
    if (std::abs(dot(cr / len, n0)) < 1.0 - 1e-6)
      setup_error(fmt::format("{}: insertion face '{}' must be planar (triangle {} is not in the "
                              "plane of the first)",
                              me, params_.face_id, t + 1),
                  params_.face_span);
    corners_.insert(corners_.end(), {a, b, c});
    area += 0.5 * len;
    cumulative_area_.push_back(area);
  }
  const double vn = dot(params_.velocity, n0);
  if (std::abs(vn) <= 1e-12 * std::max(1.0, norm(params_.velocity)))
    setup_error(
        fmt::format("{}: the insertion velocity must have a non-zero component normal to face '{}'",
                    me, params_.face_id),
        params_.face_span);
  normal_ = vn > 0 ? n0 : -n0;
  sweep_ = params_.velocity / std::abs(vn);
  if (every_ == 0) {
    // Fixed at the first init: insert_every, or else, as LIGGGHTS chooses it, the number of
    // steps the stream takes to cross extrude_length.
    every_ = params_.every;
    if (every_ == 0) {
      const double period = (params_.extrude_length + 1e-12) / (sim.dt * std::abs(vn));  // [steps]
      if (!(period < 1e15))
        setup_error(fmt::format("{}: no insert_every given, and crossing extrude_length takes "
                                "{:.3g} steps at this velocity: give insert_every",
                                me, period),
                    params_.face_span);
      every_ = static_cast<std::int64_t>(period);
      if (every_ < 1)
        setup_error(fmt::format("{}: no insert_every given, and the insertion velocity is too high "
                                "or extrude_length too short for a period of one step or more",
                                me),
                    params_.face_span);
    }
  }
  if (!progress_.finished && progress_.next_step <= sim.step)
    progress_.next_step += ((sim.step - progress_.next_step) / every_ + 1) * every_;
}

bool InsertStream::pre_exchange(core::Simulation& sim) {
  if (progress_.finished || sim.step != progress_.next_step) return false;
  progress_.next_step += every_;
  return insert(sim) > 0;
}

std::int64_t InsertStream::insert(core::Simulation& sim) {
  const double amount = params_.rate * static_cast<double>(every_) * sim.dt + carry_;
  const double unit = params_.by_mass ? dist_->mean_mass() : 1.0;
  std::int64_t wanted = static_cast<std::int64_t>(std::floor(amount / unit));
  carry_ = amount - static_cast<double>(wanted) * unit;
  const double done =
      params_.by_mass ? progress_.mass_inserted : static_cast<double>(progress_.inserted);
  const std::int64_t left =
      static_cast<std::int64_t>(std::ceil((params_.total - done) / unit - 1e-9));
  if (wanted >= left) {
    wanted = std::max<std::int64_t>(0, left);
    progress_.finished = true;
  }
  if (wanted <= 0) return 0;
  const std::vector<std::int64_t> counts = dist_->split(wanted, progress_.per_template);
  const double depth = params_.extrude_length;
  core::Particles& p = sim.particles;
  const double r_new = dist_->max_radius();
  // A local grid: its memory goes when the insertion is done.
  OverlapGrid grid;
  if (params_.overlapcheck) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Vec3& c : corners_)
      for (const Vec3& q : {c, c - depth * sweep_})
        for (int d = 0; d < 3; ++d) {
          lo[d] = std::min(lo[d], q[d]);
          hi[d] = std::max(hi[d], q[d]);
        }
    double r_old = 0;
    for (double r : p.radius) r_old = std::max(r_old, r);
    const double margin = r_new + r_old;
    lo -= Vec3{margin, margin, margin};
    hi += Vec3{margin, margin, margin};
    grid.reset(sim.box, lo, hi, r_new + std::max(r_new, r_old),
               static_cast<std::size_t>(wanted) + 64);
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool near = true;
      for (int d = 0; d < 3 && near; ++d)
        near = sim.box.periodic(d) ||
               (p.x[i][d] >= lo[d] - p.radius[i] && p.x[i][d] <= hi[d] + p.radius[i]);
      if (near) grid.add(p.x[i], p.radius[i]);
    }
  }
  const double total_area = cumulative_area_.back();
  std::int64_t added = 0;
  double mass_added = 0;
  const auto& entries = dist_->entries();
  for (std::size_t t = 0; t < entries.size(); ++t) {
    const DistributionEntry& e = entries[t];
    const double s_lo = params_.all_in ? e.radius : 0.0,
                 s_hi = params_.all_in ? depth - e.radius : depth;
    for (std::int64_t k = 0; k < counts[t] && s_lo <= s_hi; ++k) {
      for (int attempt = 0; attempt < params_.maxattempt; ++attempt) {
        const double pick = rng_.uniform() * total_area;
        const std::size_t tri = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
            std::lower_bound(cumulative_area_.begin(), cumulative_area_.end(), pick) -
                cumulative_area_.begin(),
            static_cast<std::ptrdiff_t>(cumulative_area_.size()) - 1));
        double u = rng_.uniform(), v = rng_.uniform();
        if (u + v > 1.0) {
          u = 1.0 - u;
          v = 1.0 - v;
        }
        const Vec3& a = corners_[3 * tri];
        const Vec3 q = a + u * (corners_[3 * tri + 1] - a) + v * (corners_[3 * tri + 2] - a);
        const Vec3 x = wrap_into_box(sim.box, q - rng_.uniform(s_lo, s_hi) * sweep_);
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
        "Particle insertion: Less insertions than requested (fix {} insert/stream at step {}: {} "
        "of {} particles "
        "inserted; the stream is too dense for extrude_length {} m: lengthen it or lower the rate)",
        id, sim.step, added, wanted, depth);
    sim.warn(msg);
  }
  if (params_.verbose)
    sim.console.to_both(
        fmt::format("fix {} insert/stream: inserted {} particles ({:.6g} kg) at step {}\n", id,
                    added, mass_added, sim.step));
  return added;
}

void InsertStream::write_restart(core::StateWriter& out) const {
  rng_.write(out);
  progress_.write(out);
  out.put_double(carry_);
}

void InsertStream::read_restart(core::StateReader& in, int /*version*/) {
  rng_.read(in);
  progress_.read(in);
  carry_ = in.get_double();
  // The carried fraction of one particle (or of its mass) is in [0, 1 particle or 1 mean
  // mass): anything else is a damaged file.
  if (!(carry_ >= 0.0 && carry_ < 1e12))
    io_error(
        fmt::format("{}: fix {} holds an impossible insertion carry {}", in.what(), id, carry_));
}

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a) {
  return std::make_unique<InsertStream>(a.id, a.groupbit, parse_insert_stream(a), a.sim.step);
}

}  // namespace servodem::fix
