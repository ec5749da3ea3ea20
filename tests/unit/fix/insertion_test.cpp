// Unit tests of the insertion layer: the Park–Miller generator and seed rule, the discrete
// distribution split, the overlap grid, the feed rate and region sampler of the insertion base,
// and insert/pack built without a script.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "fix/insert_pack.h"
#include "fix/particledistribution_discrete.h"
#include "fix/random_park.h"
#include "util/error.h"

using namespace servodem;

namespace {

fix::DistributionEntry entry(const char* name, double r, double rho, double w) {
  fix::DistributionEntry e;
  e.template_id = name;
  e.radius = r;
  e.density = rho;
  e.volume = 4.0 / 3.0 * M_PI * r * r * r;
  e.mass = e.volume * rho;
  e.weight = w;
  return e;
}

// A box 0.1 × 0.1 × 0.12 m with a distribution fix "pdd" (r 2.2 / 2.8 mm, 40/60 by mass) and
// a block region "ins" as in the shared scene.
struct Scene {
  Console console;
  core::Simulation sim{console};
  explicit Scene(bool periodic = false) {
    console.set_screen(nullptr);
    sim.box.defined = true;
    sim.box.lo = {-0.05, -0.05, 0.0};
    sim.box.hi = {0.05, 0.05, 0.12};
    for (int d = 0; d < 3; ++d)
      sim.box.boundary[d] = {
          periodic && d < 2 ? core::BoundaryStyle::periodic : core::BoundaryStyle::fixed,
          periodic && d < 2 ? core::BoundaryStyle::periodic : core::BoundaryStyle::fixed};
    sim.ntypes = 1;
    fix::DistributionParams dp;
    dp.entries = {entry("pts1", 0.0022, 2500, 0.4), entry("pts2", 0.0028, 2500, 0.6)};
    fix::finish_distribution(dp);
    sim.fixes.push_back(std::make_unique<fix::ParticleDistributionDiscrete>("pdd", 1u, dp));
    auto region =
        std::make_unique<core::BlockRegion>(Vec3{-0.05, -0.05, 0.002}, Vec3{0.05, 0.05, 0.08});
    region->id = "ins";
    sim.regions["ins"] = std::move(region);
  }
  fix::InsertPack& add_pack(std::int64_t n, bool all_in = true) {
    fix::InsertPackParams p;
    p.seed = 32452867;
    p.distribution_id = "pdd";
    p.region_id = "ins";
    p.target = fix::PackTarget::count;
    p.target_value = static_cast<double>(n);
    p.all_in = all_in;
    p.maxattempt = 200;
    p.velocity = {0, 0, -1};
    auto f = std::make_unique<fix::InsertPack>("ins", 1u, p, sim.step);
    fix::InsertPack& ref = *f;
    sim.fixes.push_back(std::move(f));
    ref.init(sim);
    return ref;
  }
};

double worst_overlap(const core::Particles& p, const core::Box& box) {
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.x[i] - p.x[j];
      for (int k = 0; k < 3; ++k)
        if (box.periodic(k)) d[k] -= box.length(k) * std::round(d[k] / box.length(k));
      worst = std::max(worst, p.radius[i] + p.radius[j] - norm(d));
    }
  return worst;
}

}  // namespace

TEST_CASE("Park-Miller minimal standard sequence") {
  fix::RandomPark rng(1);
  CHECK(rng.uniform() == doctest::Approx(16807.0 / 2147483647.0).epsilon(1e-15));
  CHECK(rng.state() == 16807);
  rng.uniform();
  CHECK(rng.state() == 282475249);
  rng.uniform();
  CHECK(rng.state() == 1622650073);
  // Park and Miller's check value: state 1043618065 after 10000 draws from seed 1.
  fix::RandomPark check(1);
  for (int k = 0; k < 10000; ++k) check.uniform();
  CHECK(check.state() == 1043618065);
}

TEST_CASE("seeds must be primes above 10000") {
  CHECK(fix::is_prime(15485863));
  CHECK(!fix::is_prime(15485865));
  CHECK(fix::seed_error(15485863).empty());
  CHECK(fix::seed_error(32452843).empty());
  const std::string e = fix::seed_error(9973);  // prime, too small
  CHECK(e.find("It is required that the random seed value is > 10000 and a prime number") !=
        std::string::npos);
  CHECK(e.find("10007") != std::string::npos);
  CHECK(!fix::seed_error(12345).empty());
  CHECK(fix::seed_error(12345).find("12347") != std::string::npos);
}

TEST_CASE("discrete distribution: mass fractions to number fractions, larger first") {
  fix::DistributionParams dp;
  dp.seed = 15485867;
  dp.entries = {entry("small", 0.0022, 2500, 0.4), entry("large", 0.0028, 2500, 0.6)};
  dp.entries[1].given_index = 1;
  fix::finish_distribution(dp);
  REQUIRE(dp.entries[0].template_id == "large");
  const double ratio = dp.entries[1].fraction / dp.entries[0].fraction;  // small per large
  CHECK(ratio == doctest::Approx((0.4 / dp.entries[1].mass) / (0.6 / dp.entries[0].mass)));
  CHECK(dp.entries[0].fraction + dp.entries[1].fraction == doctest::Approx(1.0));

  fix::ParticleDistributionDiscrete dist("pdd", 1u, dp);
  std::vector<std::int64_t> done;
  const auto counts = dist.split(2500, done);
  CHECK(counts[0] + counts[1] == 2500);
  CHECK(std::abs(static_cast<double>(counts[0]) - 2500 * dp.entries[0].fraction) <= 1.0);
  // LIGGGHTS 3.8's rule: the whole parts, and each particle left over to a template drawn by
  // its fractional part; over many small batches the totals follow the fractions.
  std::vector<std::int64_t> run;
  for (int k = 0; k < 3000; ++k) {
    const auto c = dist.split(3, run);
    CHECK(c[0] + c[1] == 3);
    CHECK(c[0] >= static_cast<std::int64_t>(3 * dp.entries[0].fraction));
  }
  CHECK(std::abs(static_cast<double>(run[0]) / 9000.0 - dp.entries[0].fraction) < 0.02);
  // The same seed splits the same way, also after its state went through a restart file.
  fix::ParticleDistributionDiscrete again("pdd", 1u, dp), later("pdd", 1u, dp);
  std::vector<std::int64_t> d1, d2;
  for (int k = 0; k < 10; ++k) again.split(7, d1);
  core::StateWriter w;
  again.write_restart(w);
  core::StateReader r(w.bytes().data(), w.bytes().size(), "test");
  later.read_restart(r, 1);
  for (int k = 0; k < 50; ++k) CHECK(again.split(5, d1) == later.split(5, d2));
}

TEST_CASE("overlap grid finds overlaps, also across a periodic boundary") {
  core::Box box;
  box.defined = true;
  box.lo = {0, 0, 0};
  box.hi = {1, 1, 1};
  box.boundary[1] = box.boundary[2] = {core::BoundaryStyle::fixed, core::BoundaryStyle::fixed};
  fix::OverlapGrid g;
  g.reset(box, {0, 0, 0}, {1, 1, 1}, 0.1, 100);
  g.add({0.5, 0.5, 0.5}, 0.05);
  CHECK(g.overlaps({0.55, 0.5, 0.5}, 0.05));
  CHECK(!g.overlaps({0.61, 0.5, 0.5}, 0.05));
  g.add({0.01, 0.5, 0.5}, 0.05);
  CHECK(g.overlaps({0.99, 0.5, 0.5}, 0.05));  // x is periodic
  g.add({0.5, 0.01, 0.5}, 0.05);
  CHECK(!g.overlaps({0.5, 0.99, 0.5}, 0.05));  // y is not
}

TEST_CASE(
    "insert/pack fills the scene's region with 2500 non-overlapping particles, larger first") {
  Scene s;
  fix::InsertPack& ins = s.add_pack(2500);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(ins.insert(s.sim) == 2500);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MESSAGE("2500 particles inserted in ", seconds, " s");
  const core::Particles& p = s.sim.particles;
  REQUIRE(p.size() == 2500);
  CHECK(worst_overlap(p, s.sim.box) <= 0.0);
  const core::Region& region = *s.sim.regions["ins"];
  int large = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(region.contains_sphere(p.x[i], p.radius[i]));
    CHECK(p.id[i] == static_cast<core::ParticleId>(i + 1));
    CHECK(p.v[i].z == -1.0);
    CHECK(p.mask[i] == 1u);
    if (p.radius[i] == 0.0028) {
      ++large;
      CHECK(i < 1100);  // the large ones come first
    }
  }
  // 60 % of the mass in large particles.
  double m_large = 0, m_total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m_total += p.mass[i];
    if (p.radius[i] == 0.0028) m_large += p.mass[i];
  }
  CHECK(m_large / m_total == doctest::Approx(0.6).epsilon(0.002));
  CHECK(large > 0);
  // particles_in_region counts those already inside: a second call adds nothing.
  CHECK(ins.insert(s.sim) == 0);
}

TEST_CASE("insert/pack is deterministic and its state survives a restart") {
  Scene a, c;
  fix::InsertPack& ia = a.add_pack(300);
  fix::InsertPack& ic = c.add_pack(300);
  REQUIRE(ia.insert(a.sim) == 300);
  REQUIRE(ic.insert(c.sim) == 300);
  for (std::size_t i = 0; i < 300; ++i) CHECK(c.sim.particles.x[i] == a.sim.particles.x[i]);
  const Vec3 first = a.sim.particles.x[0];

  // A fresh fix that reads a's state draws what a draws next.
  core::StateWriter w;
  ia.write_restart(w);
  Scene b;
  fix::InsertPack& ib = b.add_pack(300);
  core::StateReader r(w.bytes().data(), w.bytes().size(), "test");
  ib.read_restart(r, ib.restart_version());
  CHECK(r.remaining() == 0);
  CHECK(ib.inserted() == 300);
  a.sim.particles = core::Particles{};
  REQUIRE(ia.insert(a.sim) == 300);
  REQUIRE(ib.insert(b.sim) == 300);
  for (std::size_t i = 0; i < 300; ++i) CHECK(b.sim.particles.x[i] == a.sim.particles.x[i]);
  CHECK(!(a.sim.particles.x[0] == first));
}

TEST_CASE("insertion restart state: 3 adds insert/pack's region generator, 2 and 1 still read") {
  Scene a;
  fix::InsertPack& ia = a.add_pack(30);
  a.sim.step = 1;
  REQUIRE(ia.pre_exchange(a.sim));
  core::StateWriter w;
  ia.write_restart(w);
  CHECK(ia.restart_version() == 3);
  // Version 2 is the same bytes without the region generator (8 bytes), its flag (1) and the
  // volume estimate (8); version 1 also lacks the last step seen (8 more).
  for (int version : {2, 1}) {
    const std::size_t cut = version == 2 ? 17 : 25;
    std::vector<std::uint8_t> old(w.bytes().begin(), w.bytes().end() - cut);
    Scene b;
    fix::InsertPack& ib = b.add_pack(30);
    core::StateReader r(old.data(), old.size(), "old");
    ib.read_restart(r, version);
    CHECK(r.remaining() == 0);
    CHECK(ib.inserted() == 30);
    CHECK(ib.next_step() == ia.next_step());
  }
  // A generator state LIGGGHTS' Park-Miller generator cannot reach is a damaged file.
  std::vector<std::uint8_t> bad(w.bytes().begin(), w.bytes().end());
  for (std::size_t k = bad.size() - 17; k < bad.size() - 9; ++k) bad[k] = 0;
  Scene c;
  fix::InsertPack& ic = c.add_pack(30);
  core::StateReader r(bad.data(), bad.size(), "bad");
  CHECK_THROWS_WITH_AS(ic.read_restart(r, 3),
                       doctest::Contains("holds an impossible generator state 0"), Error);
}

TEST_CASE("reset_timestep between runs moves the insertion schedule with the clock") {
  // As LIGGGHTS' FixInsert::reset_timestep: the next insertion keeps its distance from the
  // current step, also through a restart file.
  Scene t;
  fix::InsertPackParams p;
  p.seed = 32452867;
  p.distribution_id = "pdd";
  p.region_id = "ins";
  p.target = fix::PackTarget::count;
  p.target_value = 10;
  p.every = 25;
  fix::InsertPack ins("ins", 1u, p, 0);
  ins.init(t.sim);
  for (t.sim.step = 1; t.sim.step <= 40; ++t.sim.step) ins.pre_exchange(t.sim);
  t.sim.step = 40;
  REQUIRE(ins.next_step() == 51);  // 1, 26, then 51
  core::StateWriter w;
  ins.write_restart(w);
  fix::InsertPack back("ins", 1u, p, 0);
  core::StateReader r(w.bytes().data(), w.bytes().size(), "test");
  back.read_restart(r, back.restart_version());
  t.sim.step = 1000;  // reset_timestep 0, then reset_timestep 1000
  back.init(t.sim);
  CHECK(back.next_step() == 1011);
  ins.init(t.sim);  // the same in the same process
  CHECK(ins.next_step() == 1011);
  back.init(t.sim);  // a second run from the same step: no further shift
  CHECK(back.next_step() == 1011);
}

TEST_CASE("insert/pack in a box periodic in x and y keeps particles apart across the boundary") {
  Scene s(true);
  fix::InsertPack& ins = s.add_pack(2000, false);
  CHECK(ins.insert(s.sim) == 2000);
  CHECK(worst_overlap(s.sim.particles, s.sim.box) <= 0.0);
  for (const Vec3& x : s.sim.particles.x) {
    CHECK(x.x >= -0.05);
    CHECK(x.x < 0.05);
  }
}

TEST_CASE("insert/pack schedule: once at the next step, or every N steps from the start step") {
  Scene s;
  s.sim.step = 100;
  fix::InsertPack& once = s.add_pack(50);
  CHECK(once.next_step() == 101);
  s.sim.step = 101;
  CHECK(once.pre_exchange(s.sim));
  CHECK(s.sim.particles.size() == 50);
  s.sim.step = 102;
  CHECK(!once.pre_exchange(s.sim));

  Scene t;
  fix::InsertPackParams p;
  p.seed = 32452867;
  p.distribution_id = "pdd";
  p.region_id = "ins";
  p.target = fix::PackTarget::count;
  p.target_value = 10;
  p.every = 25;
  p.start = 5;
  fix::InsertPack every("ins", 1u, p, 0);
  every.init(t.sim);
  int insertions = 0;
  for (t.sim.step = 1; t.sim.step <= 100; ++t.sim.step) {
    const bool added = every.pre_exchange(t.sim);
    if (added) ++insertions;
    if (added) CHECK((t.sim.step - 5) % 25 == 0);
    // Remove what is there so each insertion has something to do.
    if (added) t.sim.particles = core::Particles{};
  }
  CHECK(insertions == 4);  // steps 5, 30, 55, 80
  CHECK(every.inserted() == 40);
}

TEST_CASE(
    "FeedRate owes rate x period x dt per insertion, carries the fraction, stops at the total") {
  fix::FeedRate feed;
  feed.total = 500;
  feed.rate = 7777;  // particles/s
  fix::InsertionProgress progress;
  std::int64_t sum = 0;
  int insertions = 0;
  while (!progress.finished && insertions < 100) {
    const std::int64_t n = feed.due(1e-5, 70, 1.0, progress);  // 5.4439 particles owed each time
    CHECK(n >= 0);
    CHECK(feed.carry >= 0.0);
    CHECK(feed.carry < 1.0);
    progress.inserted += n;
    sum += n;
    ++insertions;
  }
  CHECK(progress.finished);
  CHECK(sum == 500);
  CHECK(insertions == 92);  // ceil(500 / 5.4439)
}

TEST_CASE("FeedRate: a mass total is floor(mass / mean mass) particles, as LIGGGHTS counts") {
  fix::FeedRate feed;
  feed.by_mass = true;
  feed.total = 1.0;  // kg: 3 particles of mean mass 0.3 kg, however heavy those placed are
  feed.rate = 0.45;  // kg/s: 1.5 particles per second
  CHECK(feed.total_count(0.3) == 3);
  fix::InsertionProgress progress;
  const std::int64_t first = feed.due(1.0, 1, 0.3, progress);  // 1.5 owed: 1, 0.5 carried
  CHECK(first == 1);
  progress.inserted += first;
  progress.mass_inserted += 0.1;  // light ones: the count, not the mass, ends the feed
  const std::int64_t second = feed.due(1.0, 2, 0.3, progress);  // 0.5 + 3 owed, 2 left
  CHECK(second == 2);
  CHECK(progress.finished);
  CHECK_THROWS_WITH(
      [] {
        fix::FeedRate huge;
        huge.by_mass = true;
        huge.total = 1e30;
        huge.check_total(1e-6, "fix ins insert/stream", {});
      }(),
      doctest::Contains("fix ins insert/stream: mass 1e+30 kg is 1e+36 particles, more than the "
                        "2147483647"));
}

TEST_CASE("RegionSampler draws inside the region, and refuses spheres too large for all_in") {
  Scene s;
  fix::RegionSampler sampler;
  sampler.init(s.sim, "ins", {}, "fix t insert/pack");
  fix::RandomPark rng(32452867);
  REQUIRE(sampler.prepare(0.002, true));
  for (int k = 0; k < 1000; ++k) {
    Vec3 x;
    REQUIRE(sampler.sample(rng, s.sim.box, 0.002, true, x));  // a block: every draw fits
    CHECK(sampler.region().contains_sphere(x, 0.002));
  }
  CHECK(!sampler.prepare(0.05, true));  // the block is 0.078 m high
  CHECK(sampler.prepare(0.05, false));
}
