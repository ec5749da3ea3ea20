// The fixes that constrain particles (freeze, setforce, addforce, viscous) and the
// integrators (nve, nve/limit, move), on hand-set forces and motions with known answers.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "fix/adapt.h"
#include "fix/addforce.h"
#include "fix/freeze.h"
#include "fix/move.h"
#include "fix/nve.h"
#include "fix/nve_limit.h"
#include "fix/setforce.h"
#include "fix/viscous.h"

using namespace servodem;

namespace {

// An equal-style variable "fz" (value `equal`) and an atom-style "fa" (particle k gets k+1).
class FakeVariables : public core::VariableAccess, public fix::AtomVariableAccess {
 public:
  double equal = -2.0;
  std::size_t size = 0;
  bool is_equal_style(const std::string& name) const override { return name == "fz"; }
  double evaluate_equal(const std::string&) override { return equal; }
  bool is_atom_style(const std::string& name) const override { return name == "fa"; }
  void evaluate_atom(const std::string&, std::vector<double>& out) override {
    out.resize(size);
    for (std::size_t k = 0; k < size; ++k) out[k] = static_cast<double>(k + 1);
  }
};

// Three particles; group bit 2 holds the first two.
struct Scene {
  Console console;
  core::Simulation sim{console};
  FakeVariables vars;
  Scene() {
    console.set_screen(nullptr);
    sim.variables = &vars;
    sim.box.defined = true;
    sim.box.hi = {1, 1, 1};
    sim.ntypes = 2;
    sim.dt = 1e-3;
    for (int k = 0; k < 3; ++k) {
      sim.particles.add(k + 1, 1 + k % 2, {0.1 + 0.2 * k, 0.5, 0.5}, 0.01, 1000);
      sim.particles.f[static_cast<std::size_t>(k)] = {1.0, 2.0, 3.0 + k};
      sim.particles.torque[static_cast<std::size_t>(k)] = {0.5, 0.5, 0.5};
      sim.particles.v[static_cast<std::size_t>(k)] = {1.0, -1.0, 0.0};
    }
    sim.particles.mask[0] |= 2u;
    sim.particles.mask[1] |= 2u;
    vars.size = sim.particles.size();
  }
};

fix::ForceComponent constant(double value) {
  fix::ForceComponent c;
  c.value = value;
  return c;
}

fix::ForceComponent variable(const std::string& name) {
  fix::ForceComponent c;
  c.variable = name;
  return c;
}

}  // namespace

TEST_CASE("fix freeze zeroes force and torque of its group and reports the force removed") {
  Scene s;
  fix::Freeze freeze("fr", 2u);
  freeze.post_force(s.sim);
  CHECK(freeze.vector(s.sim, 0) == 2.0);
  CHECK(freeze.vector(s.sim, 2) == 7.0);
  CHECK(s.sim.particles.f[0].z == 0.0);
  CHECK(s.sim.particles.torque[1].x == 0.0);
  CHECK(s.sim.particles.f[2].z == 5.0);  // not in the group
  CHECK(s.sim.particles.v[0].x == 1.0);  // velocities are left alone
}

TEST_CASE("fix setforce: NULL keeps a component, variables are read every pass") {
  Scene s;
  fix::SetforceParams p;
  p.force[0].kind = fix::ForceComponent::Kind::none;
  p.force[1] = variable("fa");
  p.force[2] = variable("fz");
  fix::Setforce sf("sf", 2u, p);
  sf.init(s.sim);
  sf.post_force(s.sim);
  CHECK(sf.vector(s.sim, 2) == 7.0);  // the force before the reset
  CHECK(s.sim.particles.f[0].x == 1.0);
  CHECK(s.sim.particles.f[1].y == 2.0);  // atom-style: particle 2's value
  CHECK(s.sim.particles.f[1].z == -2.0);
  s.vars.equal = 4.0;
  sf.post_force(s.sim);
  CHECK(s.sim.particles.f[0].z == 4.0);
  CHECK(sf.vector(s.sim, 2) == -4.0);
}

TEST_CASE("fix addforce: constant force with its energy -x.f, variable force without") {
  Scene s;
  fix::AddforceParams p;
  p.force[0] = constant(1.0);
  p.force[1] = constant(0.0);
  p.force[2] = constant(-2.0);
  fix::Addforce af("af", 2u, p);
  af.init(s.sim);
  af.post_force(s.sim);
  CHECK(af.scalar(s.sim) == doctest::Approx(-(0.1 + 0.3) + 2.0 * (0.5 + 0.5)));
  CHECK(af.vector(s.sim, 2) == 7.0);
  CHECK(s.sim.particles.f[0].x == 2.0);
  CHECK(s.sim.particles.f[1].z == 2.0);
  fix::AddforceParams q;
  q.force[0] = constant(0.0);
  q.force[1] = constant(0.0);
  q.force[2] = variable("fz");
  fix::Addforce av("av", 1u, q);
  av.init(s.sim);
  av.post_force(s.sim);
  CHECK(av.scalar(s.sim) == 0.0);
  CHECK(s.sim.particles.f[2].z == 3.0);
}

TEST_CASE("fix viscous: -gamma v with a per-type scale") {
  Scene s;
  fix::ViscousParams p;
  p.gamma = {0.0, 0.5, 1.5};
  fix::Viscous vi("vi", 1u, p);
  vi.post_force(s.sim);
  CHECK(s.sim.particles.f[0].x == 0.5);   // type 1
  CHECK(s.sim.particles.f[1].x == -0.5);  // type 2
  CHECK(s.sim.particles.f[1].y == 3.5);
}

TEST_CASE("fix nve integrates translation only; nve/limit caps the step and counts") {
  Scene s;
  const Vec3 omega{0, 7, 0};
  s.sim.particles.omega[0] = omega;
  fix::Nve nve("nv", 1u);
  const Vec3 x0 = s.sim.particles.x[0];
  const double m = s.sim.particles.mass[0];
  nve.initial_integrate(s.sim);
  CHECK(s.sim.particles.v[0].x == doctest::Approx(1.0 + 0.5e-3 / m));
  CHECK(s.sim.particles.x[0].x == doctest::Approx(x0.x + 1e-3 * s.sim.particles.v[0].x));
  CHECK(s.sim.particles.omega[0].y == 7.0);

  Scene t;
  fix::NveLimitParams lp;
  lp.xmax = 1e-4;  // 0.1 m/s at dt 1 ms
  fix::NveLimit lim("lim", 1u, lp);
  lim.init(t.sim);
  lim.initial_integrate(t.sim);
  CHECK(lim.scalar(t.sim) == 3.0);
  CHECK(norm(t.sim.particles.v[1]) == doctest::Approx(0.1));
  lim.final_integrate(t.sim);
  CHECK(lim.scalar(t.sim) == 6.0);
}

TEST_CASE("fix move: linear, wiggle and rotate follow their formulas from the origins") {
  Scene s;
  s.sim.step = 10;  // defined at step 10
  fix::MoveParams lp;
  lp.velocity = {0.5, 0, 0};
  lp.prescribed = {true, false, true};
  fix::Move linear("mv", 2u, lp, s.sim);
  linear.init(s.sim);
  const Vec3 x0 = s.sim.particles.x[0];
  const double m = s.sim.particles.mass[0];
  s.sim.step = 14;
  linear.initial_integrate(s.sim);
  CHECK(s.sim.particles.x[0].x == x0.x + 0.5 * (4 * 1e-3));
  CHECK(s.sim.particles.x[0].z == x0.z);                                      // vz = 0 prescribed
  CHECK(s.sim.particles.v[0].y == doctest::Approx(-1.0 + 0.5e-3 * 2.0 / m));  // NULL: Verlet
  CHECK(s.sim.particles.x[2].x == 0.5);                                       // not in the group

  Scene t;
  fix::MoveParams rp;
  rp.style = fix::MoveParams::Style::rotate;
  rp.point = {0.5, 0.5, 0};
  rp.axis = {0, 0, 1};
  rp.period = 0.004;  // a quarter turn in 1 ms
  fix::Move rotate("rot", 1u, rp, t.sim);
  rotate.init(t.sim);
  t.sim.step = 1;
  rotate.initial_integrate(t.sim);
  // Particle 1 at (0.1, 0.5): 0.4 m from the axis, turned to (0.5, 0.1).
  CHECK(t.sim.particles.x[0].x == doctest::Approx(0.5));
  CHECK(t.sim.particles.x[0].y == doctest::Approx(0.1));
  CHECK(t.sim.particles.v[0].x == doctest::Approx(2 * M_PI / 0.004 * 0.4));
  CHECK(t.sim.particles.omega[0].z == doctest::Approx(2 * M_PI / 0.004));
  // A particle added now gets the origin a quarter turn back: where it is, at this time.
  t.sim.particles.add(4, 1, {0.5, 0.9, 0.5}, 0.01, 1000);
  t.sim.particles.rebuild_map();
  rotate.after_rebuild(t.sim, core::IndexRemap{});
  CHECK(rotate.origin(3).x == doctest::Approx(0.9));
  CHECK(rotate.origin(3).y == doctest::Approx(0.5));
}
