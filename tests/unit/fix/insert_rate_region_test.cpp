// insert/rate/region built from its fix line, registered here in a local fix table (the
// interpreter's table gets the same row): its LIGGGHTS 3.8 syntax and defaults, the feed
// rate into a region, the total, insert_every required, the report line and a restart.
#include <doctest/doctest.h>

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "fix/insert_rate_region.h"
#include "fix/particledistribution_discrete.h"
#include "fix/particletemplate_sphere.h"
#include "script/lexer.h"
#include "util/console.h"
#include "util/error.h"

using namespace servodem;

namespace {

// The rows a script needs, as src/interp/sim_styles.cpp lists them.
const std::map<std::string, fix::FixFactory> table = {
    {"particletemplate/sphere", fix::make_particletemplate_sphere},
    {"particledistribution/discrete", fix::make_particledistribution_discrete},
    {"insert/rate/region", fix::make_insert_rate_region},
};

// The words of one line; they must outlive the reader over them.
struct Line {
  std::vector<script::Word> words;
  script::ArgReader args;
  explicit Line(const std::string& text)
      : words(lex(text)), args(words.at(0), {words.begin() + 1, words.end()}) {}
  static std::vector<script::Word> lex(const std::string& text) {
    auto file = SourceFile::from_text("in.test", text + "\n");
    script::LineReader reader(file);
    script::LogicalLine line;
    REQUIRE(reader.next(line));
    return script::words_of(line, nullptr);
  }
};

// A 0.1 × 0.1 × 0.16 m box, a block region "ins", two templates (r 3 / 5 mm, 30/70 by mass).
struct Scene {
  Console console;
  core::Simulation sim{console};
  std::FILE* screen = std::tmpfile();
  Scene() {
    console.set_screen(screen);
    sim.box.defined = true;
    sim.box.lo = {-0.05, -0.05, -0.01};
    sim.box.hi = {0.05, 0.05, 0.15};
    sim.ntypes = 1;
    sim.dt = 1e-5;
    auto region =
        std::make_unique<core::BlockRegion>(Vec3{-0.04, -0.04, 0.0}, Vec3{0.04, 0.04, 0.1});
    region->id = "ins";
    sim.regions["ins"] = std::move(region);
    add("fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 "
        "radius constant 0.003");
    add("fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 "
        "radius constant 0.005");
    add("fix pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7");
  }
  ~Scene() { std::fclose(screen); }
  core::Fix& add(const std::string& text) {
    Line l(text);
    const script::Word& id = l.args.next("an ID");
    const script::Word& group = l.args.next("a group");
    const script::Word& style = l.args.next("a style");
    fix::FixArgs a{sim, id.text, group.text, 1u, style, l.args, l.words.at(0).span, {}};
    sim.fixes.push_back(table.at(style.text)(a));
    return *sim.fixes.back();
  }
  fix::Insertion& add_feed(const std::string& keywords) {
    auto& f = dynamic_cast<fix::Insertion&>(
        add("fix ins all insert/rate/region seed 32452867 distributiontemplate pdd1 " + keywords));
    f.init(sim);
    return f;
  }
  // Runs steps first..last through the fix's pre_exchange.
  void steps(fix::Insertion& f, std::int64_t first, std::int64_t last) {
    for (sim.step = first; sim.step <= last; ++sim.step) f.pre_exchange(sim);
    sim.step = last;
  }
  std::string screen_text() const {
    std::fflush(screen);
    std::rewind(screen);
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, screen)) out.append(buf, n);
    return out;
  }
};

}  // namespace

TEST_CASE("insert/rate/region feeds rate x insert_every x dt particles per insertion") {
  Scene s;
  // 10000/s · 1000 steps · 1e-5 s = 100 particles every 1000 steps, 250 in total.
  fix::Insertion& f = s.add_feed(
      "nparticles 250 particlerate 10000 insert_every 1000 vel constant 0 0 -0.5 region ins");
  s.steps(f, 1, 1);
  CHECK(s.sim.particles.size() == 100);
  for (std::size_t i = 0; i < s.sim.particles.size(); ++i) {
    CHECK(s.sim.regions.at("ins")->inside(s.sim.particles.x[i]));
    CHECK(s.sim.particles.v[i].z == -0.5);
  }
  s.steps(f, 2, 1001);
  CHECK(s.sim.particles.size() == 200);
  s.steps(f, 1002, 5001);
  CHECK(s.sim.particles.size() == 250);  // the total stops the feed
  CHECK(f.inserted() == 250);
  const std::string out = s.screen_text();
  // LIGGGHTS' run-start report, printed by init.
  CHECK(out.rfind("INFO: Particle insertion ins: 100.000000 particles every 1000 steps - particle "
                  "rate 10000.000000  (mass rate ",
                  0) == 0);
  CHECK(out.find(")\n      250 particles (mass ") != std::string::npos);
  CHECK(out.find(") within 2000 steps\n") != std::string::npos);
  CHECK(out.find("INFO: Particle insertion ins: inserted 100 particle templates (mass ") !=
        std::string::npos);
  CHECK(out.find(") at step 1001\n - a total of 200 particle templates (mass ") !=
        std::string::npos);
  CHECK(out.find("at step 2001\n - a total of 250 particle templates") != std::string::npos);
}

TEST_CASE("insert/rate/region: overlapcheck and all_in keep spheres apart and inside") {
  Scene s;
  fix::Insertion& f = s.add_feed(
      "mass 0.2 massrate 20 insert_every 1000 overlapcheck yes all_in yes region ins ntry_mc "
      "10000");
  s.steps(f, 1, 1);
  const core::Particles& p = s.sim.particles;
  REQUIRE(p.size() > 100);
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(s.sim.regions.at("ins")->contains_sphere(p.x[i], p.radius[i]));
    for (std::size_t j = i + 1; j < p.size(); ++j)
      CHECK(norm(p.x[i] - p.x[j]) >= p.radius[i] + p.radius[j]);
  }
}

TEST_CASE("insert/rate/region: LIGGGHTS' syntax rules") {
  Scene s;
  const auto fails = [&](const std::string& keywords, const std::string& what) {
    CHECK_THROWS_WITH(s.add("fix ins all insert/rate/region seed 32452867 distributiontemplate "
                            "pdd1 " +
                            keywords),
                      doctest::Contains(what.c_str()));
  };
  fails("nparticles 10 particlerate 100 region ins", "insert/rate/region: missing 'insert_every'");
  fails("nparticles 10 particlerate 100 insert_every once region ins", "a number of steps");
  fails("particlerate 100 insert_every 10 region ins", "missing 'nparticles' or 'mass'");
  fails("nparticles 10 insert_every 10 region ins", "missing 'particlerate' or 'massrate'");
  fails("nparticles 10 particlerate 100 insert_every 10", "missing 'region'");
  fails("nparticles 10 particlerate 100 insert_every 10 region ins vel constant 0 0 1",
        "'vel' must come before 'region'");
  fails("nparticles 10 particlerate 100 insert_every 10 region ins volumefraction_region 0.3",
        "insert/rate/region feeds at a rate and takes no volumefraction_region");
  fails("nparticles 10 particlerate 100 insert_every 10 region nope", "could not find region");
}

TEST_CASE("insert/rate/region: its state survives a restart") {
  Scene a, b;
  const std::string kw = "nparticles 500 particlerate 7777 insert_every 700 region ins";
  fix::Insertion& fa = a.add_feed(kw);
  a.steps(fa, 1, 1500);
  core::StateWriter w, wd;
  fa.write_restart(w);
  a.sim.find_fix("pdd1")->write_restart(wd);
  fix::Insertion& fb = b.add_feed(kw);
  core::StateReader r(w.bytes().data(), w.bytes().size(), "test");
  fb.read_restart(r, fb.restart_version());
  CHECK(r.remaining() == 0);
  // The distribution's generator goes with it (a restart file holds both).
  core::StateReader rd(wd.bytes().data(), wd.bytes().size(), "test");
  b.sim.find_fix("pdd1")->read_restart(rd, 1);
  CHECK(rd.remaining() == 0);
  b.sim.particles = a.sim.particles;
  b.sim.step = 1500;
  fb.init(b.sim);
  a.steps(fa, 1501, 3000);
  b.steps(fb, 1501, 3000);
  REQUIRE(a.sim.particles.size() == b.sim.particles.size());
  CHECK(a.sim.particles.size() > 100);
  for (std::size_t i = 0; i < a.sim.particles.size(); ++i)
    CHECK(a.sim.particles.x[i] == b.sim.particles.x[i]);
}
