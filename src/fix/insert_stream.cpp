#include "fix/insert_stream.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "core/lookup.h"
#include "fix/mesh_surface.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::fix {

InsertStreamParams parse_insert_stream(FixArgs& a) {
  InsertStreamParams p;
  script::ArgReader& args = a.args;
  InsertionKeywords shared(a, "insert/stream", false);
  bool have_face = false, have_extrude = false;
  const std::vector<std::string> keywords = {
      "seed",     "distributiontemplate", "nparticles",     "mass",           "particlerate",
      "massrate", "insert_every",         "insertion_face", "extrude_length", "vel",
      "omega",    "overlapcheck",         "all_in",         "maxattempt",     "start",
      "verbose"};
  while (!args.done()) {
    const std::string kw = args.choice("an insert/stream keyword", keywords);
    if (shared.parse(kw, p) || p.feed.parse(args, kw)) continue;
    if (kw == "insertion_face") {
      const script::Word& w = args.next("a mesh/surface fix ID");
      auto& face = core::fix_or_error<MeshSurface>(
          a.sim, w.text, w.span,
          fmt::format("could not find mesh '{}' for insertion_face", w.text));
      face.used_as_insertion_face = true;
      p.face_id = w.text;
      p.face_span = w.span;
      have_face = true;
    } else if (kw == "extrude_length") {
      p.extrude_length = args.number("a length");
      if (p.extrude_length <= 0) args.fail(args.previous(), "extrude_length must be > 0");
      have_extrude = true;
    }
  }
  shared.require_shared();
  shared.require(have_face, "insertion_face");
  shared.require(have_extrude, "extrude_length");
  p.feed.require(shared);
  return p;
}

double FacePrism::init(const MeshSurface& face, const Vec3& velocity, double depth,
                       const std::string& me, const std::string& face_id, const SourceSpan& span) {
  const mesh::TriMesh& m = face.mesh();
  if (m.size() == 0)
    setup_error(fmt::format("{}: insertion face '{}' has no triangles", me, face_id), span);
  corners_.clear();
  cumulative_area_.clear();
  // The rim: edges of one triangle only.
  std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int> edge_count;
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
                              me, face_id, t + 1),
                  span);
    corners_.insert(corners_.end(), {a, b, c});
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      // Named arrays: std::minmax returns references, which must not outlive their operands.
      const std::array<double, 3> u{p.x, p.y, p.z}, w{q.x, q.y, q.z};
      ++edge_count[u < w ? std::pair{u, w} : std::pair{w, u}];
    }
    area += 0.5 * len;
    cumulative_area_.push_back(area);
  }
  const double vn = dot(velocity, n0);
  if (std::abs(vn) <= 1e-12 * std::max(1.0, norm(velocity)))
    setup_error(
        fmt::format("{}: the insertion velocity must have a non-zero component normal to face '{}'",
                    me, face_id),
        span);
  rim_.clear();
  for (const auto& [edge, count] : edge_count)
    if (count == 1)
      for (const auto& e : {edge.first, edge.second}) rim_.push_back(Vec3{e[0], e[1], e[2]});
  back_ = vn > 0 ? -1.0 * n0 : n0;
  depth_ = depth;
  return std::abs(vn);
}

void FacePrism::bounds(Vec3& lo, Vec3& hi) const {
  lo = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  for (const Vec3& c : corners_)
    for (const Vec3& q : {c, c + (depth_ + 2.0 * r_max_) * back_})
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], q[d]);
        hi[d] = std::max(hi[d], q[d]);
      }
}

bool FacePrism::prepare(double r, bool /*all_in*/) {
  // LIGGGHTS' depths: with the overlap check a particle may reach r past the prism's back.
  s_lo_ = r;
  s_hi_ = overlapcheck_ ? depth_ + r : depth_ - r;
  return s_lo_ <= s_hi_;
}

Vec3 FacePrism::face_point(RandomPark& rng) const {
  const double pick = rng.uniform() * cumulative_area_.back();
  const std::size_t tri = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
      std::lower_bound(cumulative_area_.begin(), cumulative_area_.end(), pick) -
          cumulative_area_.begin(),
      static_cast<std::ptrdiff_t>(cumulative_area_.size()) - 1));
  double u = rng.uniform(), v = rng.uniform();
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  const Vec3& a = corners_[3 * tri];
  return a + u * (corners_[3 * tri + 1] - a) + v * (corners_[3 * tri + 2] - a);
}

bool FacePrism::within(const Vec3& q, double r) const {
  for (std::size_t k = 0; k + 1 < rim_.size(); k += 2) {
    const Vec3 e = rim_[k + 1] - rim_[k];
    const double t = std::clamp(dot(q - rim_[k], e) / norm2(e), 0.0, 1.0);
    if (norm2(q - (rim_[k] + t * e)) < r * r) return false;
  }
  return true;
}

bool FacePrism::sample(RandomPark& rng, const core::Box& box, double r, bool all_in, Vec3& x) {
  Vec3 q = face_point(rng);
  // all_in: as LIGGGHTS, points of the face at least r from its rim, redrawn (not attempts).
  for (int draw = 0; all_in && !within(q, r); ++draw) {
    if (draw == 100000) return false;
    q = face_point(rng);
  }
  x = wrap_into_box(box, q + rng.uniform(s_lo_, s_hi_) * back_);
  // As LIGGGHTS: a centre outside the box or closer than r to its faces is a failed attempt.
  if (box.defined)
    for (int d = 0; d < 3; ++d)
      if (x[d] - box.lo[d] < r || box.hi[d] - x[d] < r) return false;
  return true;
}

void InsertStream::init_style(core::Simulation& sim) {
  const std::string me = this->me();
  const auto* face = dynamic_cast<const MeshSurface*>(sim.find_fix(params_.face_id));
  if (!face)
    setup_error(fmt::format("{}: mesh '{}' no longer exists", me, params_.face_id),
                params_.face_span);
  feed_.check_total(dist_->mean_mass(), me, params_.command_span);
  prism_.set_overlapcheck(params_.overlapcheck);
  prism_.set_max_radius(dist_->max_radius());
  const double vn = prism_.init(*face, params_.velocity, params_.extrude_length, me,
                                params_.face_id, params_.face_span);  // [m/s]
  v_normal_ = vn * prism_.forward();
  if (period_ == 0) {
    // Fixed at the first init: insert_every, or else, as LIGGGHTS chooses it, the number of
    // steps the stream takes to cross extrude_length.
    period_ = params_.every;
    if (period_ == 0) {
      const double period = (params_.extrude_length + 1e-12) / (sim.dt * vn);  // [steps]
      if (!(period < 1e15))
        setup_error(fmt::format("{}: no insert_every given, and crossing extrude_length takes "
                                "{:.3g} steps at this velocity: give insert_every",
                                me, period),
                    params_.face_span);
      period_ = static_cast<std::int64_t>(period);
      if (period_ < 1)
        setup_error(fmt::format("{}: no insert_every given, and the insertion velocity is too high "
                                "or extrude_length too short for a period of one step or more",
                                me),
                    params_.face_span);
    }
  }
}

void InsertStream::on_placed(core::Simulation& sim, std::size_t i) {
  core::Particles& p = sim.particles;
  p.v[i] = v_normal_;
  p.omega[i] = Vec3{};
  // Steps to the face at v_n, as LIGGGHTS counts them (a particle at the face is released at
  // the end of its insertion step).
  const double steps = (prism_.depth_of(p.x[i]) + 1e-12) / (norm(v_normal_) * sim.dt);
  flights_.push_back({p.id[i], p.x[i], sim.step,
                      sim.step + static_cast<std::int64_t>(std::max(0.0, std::min(steps, 1e15)))});
}

void InsertStream::ids_renumbered(const std::function<std::int64_t(std::int64_t)>& new_id) {
  std::size_t kept = 0;
  for (StreamFlight& fl : flights_) {
    fl.id = new_id(fl.id);
    if (fl.id != 0) flights_[kept++] = fl;
  }
  flights_.resize(kept);
}

void InsertStream::end_of_step(core::Simulation& sim) {
  if (flights_.empty()) return;
  core::Particles& p = sim.particles;
  std::size_t kept = 0;
  // Without a periodic axis the wrap is the identity: skip its call per particle in flight.
  const bool wrap = sim.box.any_periodic();
  for (const StreamFlight& fl : flights_) {
    const std::int64_t i = p.index_of(fl.id);
    if (i < 0 || sim.step > fl.release) continue;  // lost, or released already
    const auto k = static_cast<std::size_t>(i);
    const Vec3 x = fl.x0 + (static_cast<double>(sim.step - fl.start) * sim.dt) * v_normal_;
    p.x[k] = wrap ? wrap_into_box(sim.box, x) : x;
    p.f[k] = Vec3{};
    p.torque[k] = Vec3{};
    if (sim.step == fl.release) {
      p.v[k] = params_.velocity;
      p.omega[k] = params_.omega;
      continue;
    }
    p.v[k] = v_normal_;
    p.omega[k] = Vec3{};
    flights_[kept++] = fl;
  }
  flights_.resize(kept);
}

void InsertStream::shift_steps(core::Simulation&, std::int64_t delta) {
  // The flights go on where they are, their steps moved with the clock. (LIGGGHTS 3.8 restarts
  // them from the current position with a carrying velocity read past the end of its release
  // array, which holds them still until their release step: not reproduced.)
  for (StreamFlight& fl : flights_) {
    fl.start += delta;
    fl.release += delta;
  }
}

void InsertStream::write_style_state(core::StateWriter& out) const {
  feed_.write(out);
  out.put_u64(flights_.size());
  for (const StreamFlight& fl : flights_) {
    out.put_i64(fl.id);
    for (int d = 0; d < 3; ++d) out.put_double(fl.x0[d]);
    out.put_i64(fl.start);
    out.put_i64(fl.release);
  }
}

void InsertStream::read_style_state(core::StateReader& in, int version) {
  feed_.read(in, id);
  flights_.clear();
  if (version < 2) return;  // version 1 held no particles in flight
  flights_.resize(in.get_count(48));
  constexpr std::int64_t limit = std::int64_t{1} << 62;
  for (StreamFlight& fl : flights_) {
    fl.id = in.get_i64();
    for (int d = 0; d < 3; ++d) fl.x0[d] = in.get_double();
    fl.start = in.get_i64();
    fl.release = in.get_i64();
    if (fl.id < 1 || fl.id > core::kMaxParticleId || !std::isfinite(norm2(fl.x0)) ||
        std::abs(fl.start) > limit || std::abs(fl.release) > limit || fl.release < fl.start)
      io_error(fmt::format("{}: fix {} holds an impossible particle in flight (id {})", in.what(),
                           id, fl.id));
  }
}

std::string InsertStream::shortfall_advice(double, double) const {
  return fmt::format(
      "; the stream is too dense for extrude_length {} m: lengthen it or lower the rate",
      params_.extrude_length);
}

std::unique_ptr<core::Fix> make_insert_stream(FixArgs& a) {
  return std::make_unique<InsertStream>(a.id, a.groupbit, parse_insert_stream(a), a.sim.step);
}

}  // namespace servodem::fix
