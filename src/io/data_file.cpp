#include "io/data_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::io {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

std::string strip_comment(const std::string& line) {
  const auto hash = line.find('#');
  return hash == std::string::npos ? line : line.substr(0, hash);
}

/// An atom id: an integer 1..kMaxParticleId (ids may have gaps; sparse ids use a hash map).
template <class Bad>
core::ParticleId parse_atom_id(const std::string& word, const Bad& bad) {
  const auto id = parse_integer(word);
  if (!id) bad(fmt::format("expected an integer atom id, got '{}'", word));
  if (*id < 1 || *id > core::kMaxParticleId)
    bad(fmt::format("atom id {} is outside 1..{}", *id, core::kMaxParticleId));
  return static_cast<core::ParticleId>(*id);
}

}  // namespace

void read_data(core::Simulation& sim, const std::string& path) {
  // A device or pipe (/dev/zero) has no end to read to.
  if (struct stat st{}; ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    io_error(fmt::format("data file '{}' is {}, not a regular file", path,
                         S_ISDIR(st.st_mode) ? "a directory" : "a device or pipe"));
  std::ifstream in(path);
  if (!in) io_error(fmt::format("cannot open data file '{}': {}", path, std::strerror(errno)));
  std::string line;
  int lineno = 1;
  std::getline(in, line);  // the first line is a title
  long long natoms = -1;
  int ntypes = 0;
  Vec3 lo, hi;
  bool have_box[3] = {false, false, false};
  const auto bad = [&](const std::string& what) {
    io_error(fmt::format("{}:{}: {}", path, lineno, what));
  };
  std::string section;
  // Header: until the first section keyword.
  while (std::getline(in, line)) {
    ++lineno;
    const auto w = split(strip_comment(line));
    if (w.empty()) continue;
    auto number = [&](std::size_t k) {
      if (k >= w.size()) bad(fmt::format("expected a number in '{}'", line));
      auto v = parse_double(w[k]);
      if (!v) bad(fmt::format("expected a number, got '{}'", w[k]));
      return *v;
    };
    if (w.size() >= 2 && w[1] == "atoms") {
      natoms = static_cast<long long>(number(0));
    } else if (w.size() >= 3 && w[1] == "atom" && w[2] == "types") {
      ntypes = static_cast<int>(number(0));
    } else if (w.size() >= 4 && (w[2] == "xlo" || w[2] == "ylo" || w[2] == "zlo")) {
      const int d = w[2][0] - 'x';
      lo[d] = number(0);
      hi[d] = number(1);
      // An inverted or empty box would lose every particle at the first step.
      if (!(lo[d] < hi[d]) || !std::isfinite(lo[d]) || !std::isfinite(hi[d]))
        bad(fmt::format("the box is empty or inverted in {}: {}lo {} is not below {}hi {}",
                        char('x' + d), char('x' + d), lo[d], char('x' + d), hi[d]));
      have_box[d] = true;
    } else if (w.size() >= 4 && w[3] == "xy") {
      bad("triclinic boxes are not supported");
    } else if (w.size() >= 2 &&
               (w[1] == "bonds" || w[1] == "angles" || w[1] == "dihedrals" || w[1] == "impropers" ||
                w[1] == "extra" || (w.size() >= 3 && w[2] == "types"))) {
      if (number(0) != 0) bad(fmt::format("'{}' is not supported for granular atoms", line));
    } else {
      section = w[0];
      break;
    }
  }
  if (natoms < 0) io_error(fmt::format("{}: no 'atoms' count in the header", path));
  if (ntypes < 1) io_error(fmt::format("{}: no 'atom types' count in the header", path));
  for (int d = 0; d < 3; ++d)
    if (!have_box[d])
      io_error(
          fmt::format("{}: no '{}lo {}hi' line in the header", path, char('x' + d), char('x' + d)));
  sim.box.lo = lo;
  sim.box.hi = hi;
  sim.box.initial_lo = lo;
  sim.box.initial_hi = hi;
  sim.box.defined = true;
  sim.ntypes = ntypes;
  bool have_atoms = false;
  while (!section.empty()) {
    std::string next_section;
    if (section == "Atoms") {
      long long read = 0;
      while (read < natoms && std::getline(in, line)) {
        ++lineno;
        const auto w = split(strip_comment(line));
        if (w.empty()) continue;
        if (w.size() != 7 && w.size() != 10)
          bad(
              fmt::format("an Atoms line of atom style granular has 7 or 10 values (id type "
                          "diameter density x y z "
                          "[ix iy iz]), got {}",
                          w.size()));
        double v[10];
        for (std::size_t k = 0; k < w.size(); ++k) {
          auto x = parse_double(w[k]);
          if (!x) bad(fmt::format("expected a number, got '{}'", w[k]));
          v[k] = *x;
        }
        const core::ParticleId id = parse_atom_id(w[0], bad);
        const auto type_word = parse_integer(w[1]);
        if (!type_word || *type_word < 1 || *type_word > ntypes)
          bad(fmt::format("atom type '{}' is not an integer in 1..{}", w[1], ntypes));
        const int type = static_cast<int>(*type_word);
        if (sim.particles.index_of(id) >= 0) bad(fmt::format("atom id {} appears twice", id));
        const std::size_t i = sim.particles.add(id, type, Vec3{v[4], v[5], v[6]}, 0.5 * v[2], v[3]);
        if (w.size() == 10)
          sim.particles.image[i] = {static_cast<int>(v[7]), static_cast<int>(v[8]),
                                    static_cast<int>(v[9])};
        ++read;
      }
      if (read != natoms)
        bad(fmt::format("the Atoms section ends after {} of {} atoms", read, natoms));
      have_atoms = true;
    } else if (section == "Velocities") {
      long long read = 0;
      while (read < natoms && std::getline(in, line)) {
        ++lineno;
        const auto w = split(strip_comment(line));
        if (w.empty()) continue;
        if (w.size() != 7)
          bad(fmt::format(
              "a Velocities line has 7 values (id vx vy vz omegax omegay omegaz), got {}",
              w.size()));
        double v[7];
        for (std::size_t k = 0; k < 7; ++k) {
          auto x = parse_double(w[k]);
          if (!x) bad(fmt::format("expected a number, got '{}'", w[k]));
          v[k] = *x;
        }
        const core::ParticleId id = parse_atom_id(w[0], bad);
        const auto index = sim.particles.index_of(id);
        if (index < 0) bad(fmt::format("velocity for unknown atom id {}", id));
        sim.particles.v[static_cast<std::size_t>(index)] = {v[1], v[2], v[3]};
        sim.particles.omega[static_cast<std::size_t>(index)] = {v[4], v[5], v[6]};
        ++read;
      }
    } else {
      bad(fmt::format(
          "unknown or unsupported section '{}' (granular data files have Atoms and Velocities)",
          section));
    }
    while (std::getline(in, line)) {
      ++lineno;
      const auto w = split(strip_comment(line));
      if (w.empty()) continue;
      next_section = w[0];
      break;
    }
    section = next_section;
  }
  if (!have_atoms && natoms > 0) io_error(fmt::format("{}: no Atoms section", path));
}

void write_data(const core::Simulation& sim, const std::string& path,
                const std::string& program_version) {
  const core::Particles& p = sim.particles;
  std::string out = fmt::format("LAMMPS data file via write_data, version {}, timestep = {}\n\n",
                                program_version, sim.step);
  out += fmt::format("{} atoms\n{} atom types\n\n", p.size(), sim.ntypes);
  for (int d = 0; d < 3; ++d)
    out += fmt::format("{:.16e} {:.16e} {}lo {}hi\n", sim.box.lo[d], sim.box.hi[d], char('x' + d),
                       char('x' + d));
  out += "\nAtoms\n\n";
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (std::size_t i : order)
    out += fmt::format("{} {} {:.16e} {:.16e} {:.16e} {:.16e} {:.16e} {} {} {}\n", p.id[i],
                       p.type[i], 2.0 * p.radius[i], p.density[i], p.x[i].x, p.x[i].y, p.x[i].z,
                       p.image[i][0], p.image[i][1], p.image[i][2]);
  out += "\nVelocities\n\n";
  for (std::size_t i : order)
    out += fmt::format("{} {:.16e} {:.16e} {:.16e} {:.16e} {:.16e} {:.16e}\n", p.id[i], p.v[i].x,
                       p.v[i].y, p.v[i].z, p.omega[i].x, p.omega[i].y, p.omega[i].z);
  write_file_atomically(path, out, "data file");
}

}  // namespace servodem::io
