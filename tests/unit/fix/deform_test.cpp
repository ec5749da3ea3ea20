// fix deform's ramps as pure functions (plan_deform, deform_targets): the box at the start,
// halfway and the end of a run for each style against its closed form, the volume-keeping
// links, and the fix's restart section read back into a fix that resumes the ramp.
#include <doctest/doctest.h>

#include <cmath>

#include "core/simulation.h"
#include "fix/deform.h"
#include "util/console.h"

using namespace servodem;

namespace {

// A 2 x 4 x 5 m box from the origin, a ramp over steps 100..1100 with dt 1e-3 s (1 s).
fix::DeformRamp unit_ramp() {
  fix::DeformRamp r;
  r.lo_start = {0, 0, 0};
  r.hi_start = {2, 4, 5};
  r.vol_start = 40;
  r.begin = 100;
  r.end = 1100;
  r.dt = 1e-3;
  return r;
}

fix::DeformParams one(int dim, fix::DeformStyle style, double a, double b = 0) {
  fix::DeformParams p;
  p.dims[static_cast<std::size_t>(dim)].style = style;
  p.dims[static_cast<std::size_t>(dim)].a = a;
  p.dims[static_cast<std::size_t>(dim)].b = b;
  return p;
}

// The box at `step` of a plan from the unit ramp (the current box is the start box).
void box_at(const fix::DeformParams& p, std::int64_t step, Vec3& lo, Vec3& hi) {
  fix::DeformRamp r = unit_ramp();
  fix::plan_deform(p, r);
  lo = r.lo_start;
  hi = r.hi_start;
  fix::deform_targets(p, r, step, {0, 0, 0}, lo, hi);
}

}  // namespace

TEST_CASE("deform ramps: final, delta, scale, vel, erate move linearly from start to stop") {
  using S = fix::DeformStyle;
  Vec3 lo, hi;
  box_at(one(0, S::final, -1, 3), 600, lo, hi);  // halfway from 0..2 to -1..3
  CHECK(lo.x == doctest::Approx(-0.5));
  CHECK(hi.x == doctest::Approx(2.5));
  CHECK(hi.y == 4);  // untouched sides keep the current box
  box_at(one(1, S::delta, -1, 2), 1100, lo, hi);
  CHECK(lo.y == doctest::Approx(-1));
  CHECK(hi.y == doctest::Approx(6));
  box_at(one(2, S::scale, 0.5), 1100, lo, hi);  // about the middle 2.5
  CHECK(lo.z == doctest::Approx(1.25));
  CHECK(hi.z == doctest::Approx(3.75));
  box_at(one(0, S::vel, 0.4), 350, lo, hi);  // 0.25 s at 0.4 m/s: +0.1 m
  CHECK(hi.x - lo.x == doctest::Approx(2.1));
  CHECK(lo.x + hi.x == doctest::Approx(2.0));
  box_at(one(0, S::erate, -0.2), 600, lo, hi);  // L0 (1 + R t) at t = 0.5 s
  CHECK(hi.x - lo.x == doctest::Approx(2 * (1 - 0.1)));
  box_at(one(0, S::erate, -0.2), 100, lo, hi);  // the first step of the ramp: the start box
  CHECK(lo.x == 0);
  CHECK(hi.x == 2);
}

TEST_CASE("deform ramps: trate is exponential, wiggle sinusoidal, both about the middle") {
  using S = fix::DeformStyle;
  Vec3 lo, hi;
  box_at(one(1, S::trate, std::log(2.0)), 600, lo, hi);  // doubling per second, 0.5 s
  CHECK(hi.y - lo.y == doctest::Approx(4 * std::sqrt(2.0)));
  CHECK(lo.y + hi.y == doctest::Approx(4.0));
  box_at(one(2, S::wiggle, 0.3, 2.0), 600, lo, hi);  // A sin(2 pi t / Tp) at a quarter period
  CHECK(hi.z - lo.z == doctest::Approx(5.3));
}

TEST_CASE("deform ramps: volume follows one side, two sides, or shares with another volume") {
  using S = fix::DeformStyle;
  fix::DeformParams p;
  p.dims[0].style = S::scale;
  p.dims[0].a = 2.0;
  p.dims[1].style = S::volume;  // z unset: y alone keeps x·y
  p.dims[1].volume_kind = fix::DeformDim::VolumeKind::one_from_one;
  p.dims[1].fixed = 2;
  p.dims[1].dynamic1 = 0;
  Vec3 lo, hi;
  box_at(p, 1100, lo, hi);
  CHECK((hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z) == doctest::Approx(40));
  CHECK(hi.y - lo.y == doctest::Approx(2.0));
  p.dims[2].style = S::volume;  // y and z share, keeping their ratio 4 : 5
  p.dims[1].volume_kind = p.dims[2].volume_kind = fix::DeformDim::VolumeKind::two_from_one;
  p.dims[1].fixed = 2;
  p.dims[2].fixed = 1;
  p.dims[2].dynamic1 = 0;
  box_at(p, 1100, lo, hi);
  CHECK((hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z) == doctest::Approx(40));
  CHECK((hi.y - lo.y) / (hi.z - lo.z) == doctest::Approx(0.8));
  CHECK(hi.y - lo.y == doctest::Approx(4 / std::sqrt(2.0)));
}

TEST_CASE("deform: an erate that shrinks a side below zero is a setup error") {
  fix::DeformRamp r = unit_ramp();
  CHECK_THROWS(fix::plan_deform(one(0, fix::DeformStyle::erate, -1.5), r));
}

TEST_CASE("deform: the restart section brings an unfinished ramp back into a redefined fix") {
  Console console;
  core::Simulation sim(console);
  sim.box.defined = true;
  sim.box.lo = {0, 0, 0};
  sim.box.hi = {2, 4, 5};
  sim.dt = 1e-3;
  sim.run_first_step = sim.ramp_begin = 100;
  sim.ramp_end = 1100;
  sim.step = 100;
  fix::Deform written("d", 1, one(0, fix::DeformStyle::erate, -0.2), sim.box);
  written.init(sim);
  core::StateWriter out;
  written.write_restart(out);
  // The continued process: the box has shrunk, its run starts at step 600.
  sim.box.hi.x = 1.8;
  sim.step = sim.run_first_step = sim.ramp_begin = 600;
  sim.ramp_end = 1100;
  fix::Deform resumed("d", 1, one(0, fix::DeformStyle::erate, -0.2), sim.box);
  core::StateReader in(out.bytes().data(), out.bytes().size(), "test");
  resumed.read_restart(in, 1);
  resumed.init(sim);
  CHECK(resumed.ramp().begin == 100);
  CHECK(resumed.ramp().hi_start.x == 2);
  CHECK(resumed.ramp().hi_stop.x == doctest::Approx(written.ramp().hi_stop.x));
  // A ramp that had ended: the next run plans its own from the current box.
  sim.step = sim.run_first_step = sim.ramp_begin = 1100;
  sim.ramp_end = 2100;
  fix::Deform fresh("d", 1, one(0, fix::DeformStyle::erate, -0.2), sim.box);
  core::StateReader again(out.bytes().data(), out.bytes().size(), "test");
  fresh.read_restart(again, 1);
  fresh.init(sim);
  CHECK(fresh.ramp().begin == 1100);
  CHECK(fresh.ramp().hi_start.x == 1.8);
  core::StateReader newer(out.bytes().data(), out.bytes().size(), "test");
  CHECK_THROWS(fresh.read_restart(newer, 2));
}
