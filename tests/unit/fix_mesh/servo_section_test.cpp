// The servo's restart section (version 1): one function pair writes and reads ServoSection.
// The bytes must stay those of the version-1 layout, which restart files on disk and the
// fuzz corpora under tests/fuzz/ hold; the layout is spelled out here field by field.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "fix/mesh_surface_stress_servo.h"
#include "util/error.h"

using servodem::Vec3;
using servodem::core::StateReader;
using servodem::core::StateWriter;
using servodem::fix::ServoSection;

namespace {

// Every field a different value, so a swapped pair shows.
ServoSection sample() {
  ServoSection s;
  s.triangles = 2;
  for (int k = 0; k < 6; ++k) s.nodes_orig.push_back(Vec3{0.1 * k, -0.2 * k, 0.04 + k});
  s.servo.centre = {0.001, 0.002, 0.0335};
  s.servo.centre_origin = {0.003, 0.004, 0.04};
  s.servo.velocity = -0.125;
  s.servo.angle = 0.75;
  s.servo.integrating = false;
  s.servo.axis = {0.0, 0.6, 0.8};
  s.controller.integral = -3.5e-3;
  s.controller.pv_prev = 19.5;
  s.controller.has_pv_prev = true;
  s.controller.output = 0.0625;
  s.controller.error = -0.5;
  s.controller.saturated = true;
  s.total_force = {1.0, 2.0, 3.0};
  s.total_torque = {-4.0, -5.0, -6.0};
  s.stiffness_sum = 1.25e4;
  s.damping_sum = 7.5;
  s.contacts = 17;
  s.candidates = 5'000'000'000LL;  // needs the 64 bits
  s.triangle_forces = {{0.5, 0.25, 9.0}, {-0.5, 1.5, 11.0}};
  s.servo.last_pv = 20.25;
  s.servo.reversal_run = 3;
  s.servo.chatter_warned = true;
  return s;
}

// The version-1 layout, in the order the section has always had.
std::vector<std::uint8_t> version1_bytes(const ServoSection& s) {
  StateWriter out;
  out.put_i32(s.triangles);
  out.put_vec3s(s.nodes_orig);
  out.put_vec3(s.servo.centre);
  out.put_vec3(s.servo.centre_origin);
  out.put_double(s.servo.velocity);
  out.put_double(s.servo.angle);
  out.put_bool(s.servo.integrating);
  out.put_vec3(s.servo.axis);
  out.put_double(s.controller.integral);
  out.put_double(s.controller.pv_prev);
  out.put_bool(s.controller.has_pv_prev);
  out.put_double(s.controller.output);
  out.put_double(s.controller.error);
  out.put_bool(s.controller.saturated);
  out.put_vec3(s.total_force);
  out.put_vec3(s.total_torque);
  out.put_double(s.stiffness_sum);
  out.put_double(s.damping_sum);
  out.put_i32(s.contacts);
  out.put_i64(s.candidates);
  out.put_vec3s(s.triangle_forces);
  out.put_double(s.servo.last_pv);
  out.put_i32(s.servo.reversal_run);
  out.put_bool(s.servo.chatter_warned);
  return out.bytes();
}

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

bool same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("servo restart section: the bytes of the version-1 layout") {
  const ServoSection s = sample();
  StateWriter out;
  servodem::fix::write_servo_section(out, s);
  CHECK(out.bytes() == version1_bytes(s));
  // i32, nodes (u64 count + 6 Vec3), 2 Vec3, 2 doubles, bool, Vec3, 2 doubles, bool,
  // 2 doubles, bool, 2 Vec3, 2 doubles, i32, i64, forces (u64 + 2 Vec3), double, i32, bool.
  CHECK(out.bytes().size() == 4 + (8 + 6 * 24) + 48 + 16 + 1 + 24 + 16 + 1 + 16 + 1 + 48 + 16 + 4 +
                                  8 + (8 + 2 * 24) + 8 + 4 + 1);
}

TEST_CASE("servo restart section: read gives back what write wrote, every field") {
  const ServoSection s = sample();
  StateWriter out;
  servodem::fix::write_servo_section(out, s);
  StateReader in(out.bytes().data(), out.bytes().size(), "test");
  const ServoSection r = servodem::fix::read_servo_section(in);
  CHECK(in.remaining() == 0);
  CHECK(r.triangles == s.triangles);
  CHECK(same(r.nodes_orig, s.nodes_orig));
  CHECK(same(r.servo.centre, s.servo.centre));
  CHECK(same(r.servo.centre_origin, s.servo.centre_origin));
  CHECK(r.servo.velocity == s.servo.velocity);
  CHECK(r.servo.angle == s.servo.angle);
  CHECK(r.servo.integrating == s.servo.integrating);
  CHECK(same(r.servo.axis, s.servo.axis));
  CHECK(r.controller.integral == s.controller.integral);
  CHECK(r.controller.pv_prev == s.controller.pv_prev);
  CHECK(r.controller.has_pv_prev == s.controller.has_pv_prev);
  CHECK(r.controller.output == s.controller.output);
  CHECK(r.controller.error == s.controller.error);
  CHECK(r.controller.saturated == s.controller.saturated);
  CHECK(same(r.total_force, s.total_force));
  CHECK(same(r.total_torque, s.total_torque));
  CHECK(r.stiffness_sum == s.stiffness_sum);
  CHECK(r.damping_sum == s.damping_sum);
  CHECK(r.contacts == s.contacts);
  CHECK(r.candidates == s.candidates);
  CHECK(same(r.triangle_forces, s.triangle_forces));
  CHECK(r.servo.last_pv == s.servo.last_pv);
  CHECK(r.servo.reversal_run == s.servo.reversal_run);
  CHECK(r.servo.chatter_warned == s.servo.chatter_warned);
}

TEST_CASE("servo restart section: a short payload is an io error, at every length") {
  StateWriter out;
  servodem::fix::write_servo_section(out, sample());
  const std::vector<std::uint8_t>& bytes = out.bytes();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    StateReader in(bytes.data(), n, "short.rst");
    CHECK_THROWS_AS(servodem::fix::read_servo_section(in), servodem::Error);
  }
}
