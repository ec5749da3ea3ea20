#include "compute/particle_fields.h"

namespace servodem::compute {

namespace {
using Accessor = double (*)(const core::Simulation&, std::size_t);
struct Field {
  const char* name;
  Accessor get;
};
const core::Particles& P(const core::Simulation& s) { return s.particles; }
const Field fields[] = {
    {"id",
     [](const core::Simulation& s, std::size_t i) { return static_cast<double>(P(s).id[i]); }},
    {"type",
     [](const core::Simulation& s, std::size_t i) { return static_cast<double>(P(s).type[i]); }},
    {"mass", [](const core::Simulation& s, std::size_t i) { return P(s).mass[i]; }},
    {"x", [](const core::Simulation& s, std::size_t i) { return P(s).x[i].x; }},
    {"y", [](const core::Simulation& s, std::size_t i) { return P(s).x[i].y; }},
    {"z", [](const core::Simulation& s, std::size_t i) { return P(s).x[i].z; }},
    {"xu", [](const core::Simulation& s,
              std::size_t i) { return P(s).x[i].x + P(s).image[i][0] * s.box.length(0); }},
    {"yu", [](const core::Simulation& s,
              std::size_t i) { return P(s).x[i].y + P(s).image[i][1] * s.box.length(1); }},
    {"zu", [](const core::Simulation& s,
              std::size_t i) { return P(s).x[i].z + P(s).image[i][2] * s.box.length(2); }},
    {"ix", [](const core::Simulation& s,
              std::size_t i) { return static_cast<double>(P(s).image[i][0]); }},
    {"iy", [](const core::Simulation& s,
              std::size_t i) { return static_cast<double>(P(s).image[i][1]); }},
    {"iz", [](const core::Simulation& s,
              std::size_t i) { return static_cast<double>(P(s).image[i][2]); }},
    {"vx", [](const core::Simulation& s, std::size_t i) { return P(s).v[i].x; }},
    {"vy", [](const core::Simulation& s, std::size_t i) { return P(s).v[i].y; }},
    {"vz", [](const core::Simulation& s, std::size_t i) { return P(s).v[i].z; }},
    {"fx", [](const core::Simulation& s, std::size_t i) { return P(s).f[i].x; }},
    {"fy", [](const core::Simulation& s, std::size_t i) { return P(s).f[i].y; }},
    {"fz", [](const core::Simulation& s, std::size_t i) { return P(s).f[i].z; }},
    {"omegax", [](const core::Simulation& s, std::size_t i) { return P(s).omega[i].x; }},
    {"omegay", [](const core::Simulation& s, std::size_t i) { return P(s).omega[i].y; }},
    {"omegaz", [](const core::Simulation& s, std::size_t i) { return P(s).omega[i].z; }},
    {"tqx", [](const core::Simulation& s, std::size_t i) { return P(s).torque[i].x; }},
    {"tqy", [](const core::Simulation& s, std::size_t i) { return P(s).torque[i].y; }},
    {"tqz", [](const core::Simulation& s, std::size_t i) { return P(s).torque[i].z; }},
    {"radius", [](const core::Simulation& s, std::size_t i) { return P(s).radius[i]; }},
    {"diameter", [](const core::Simulation& s, std::size_t i) { return 2.0 * P(s).radius[i]; }},
    {"density", [](const core::Simulation& s, std::size_t i) { return P(s).density[i]; }},
};
}  // namespace

const std::vector<std::string>& particle_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : fields) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::function<double(const core::Simulation&, std::size_t)> particle_field_accessor(
    const std::string& field) {
  for (const auto& f : fields)
    if (field == f.name) return f.get;
  return nullptr;
}

bool particle_field(const core::Simulation& sim, const std::string& field, std::size_t i,
                    double& out) {
  for (const auto& f : fields)
    if (field == f.name) {
      out = f.get(sim, i);
      return true;
    }
  return false;
}

bool is_integer_field(const std::string& name) {
  return name == "id" || name == "type" || name == "ix" || name == "iy" || name == "iz";
}

PeratomSource field_source(const std::string& field) {
  auto get = particle_field_accessor(field);
  return [get](core::Simulation& sim, std::vector<double>& out) {
    out.resize(sim.particles.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = get(sim, i);
  };
}

}  // namespace servodem::compute
