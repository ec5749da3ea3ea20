#pragma once
// The scenes of the end-to-end tests in one place: the material and contact block that nearly
// every script repeats, the servo bed and its plate, the insertion face, the servo_plate restart
// scene, generated STL meshes, and readers of thermo columns and data files. The scripts these
// build are byte for byte the ones the tests ran before (their reference digits depend on it):
// change a default here and every test that pins digits changes with it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "e2e_support.h"

namespace scenes {

// ---- materials and contact ------------------------------------------------------------------

/// The per-type properties of a one-type scene, as the script text spells them. The defaults
/// are the servo bed's: E 5 MPa, ν 0.45, e 0.4, μ 0.5.
struct Material {
  std::string young = "5.e6";       ///< Young's modulus [Pa]
  std::string poisson = "0.45";     ///< Poisson's ratio [-]
  std::string restitution = "0.4";  ///< coefficient of restitution [-]
  std::string friction = "0.5";     ///< coefficient of friction [-]
};

/// The four `fix mN all property/global` lines of one atom type.
inline std::string materials(const Material& m = {}) {
  return "fix m1 all property/global youngsModulus peratomtype " + m.young +
         "\nfix m2 all property/global poissonsRatio peratomtype " + m.poisson +
         "\nfix m3 all property/global coefficientRestitution peratomtypepair 1 " + m.restitution +
         "\nfix m4 all property/global coefficientFriction peratomtypepair 1 " + m.friction + "\n";
}

/// `pair_style gran model hertz tangential history` (then `flags`, e.g. " cohesion off") and
/// `pair_coeff * *`.
inline std::string hertz_history_pair(const std::string& flags = "") {
  return "pair_style gran model hertz tangential history" + flags + "\npair_coeff * *\n";
}

/// The contact block of most scenes: materials(m), then the Hertz pair with friction history.
inline std::string contact_block(const Material& m = {}) {
  return materials(m) + hertz_history_pair();
}

/// A primitive wall/gran (Hertz, friction history) named `id` on `plane` (xplane, zplane, …)
/// at `at` [m], written as given.
inline std::string primitive_wall(const std::string& id, const std::string& plane,
                                  const std::string& at) {
  return "fix " + id + " all wall/gran model hertz tangential history primitive type 1 " + plane +
         " " + at + "\n";
}

// ---- the servo bed ----------------------------------------------------------------------------

/// The servo bed after its 48 spheres (4×4×3, created by the caller) exist: d 9 mm, ρ 2500,
/// the default contact block, gravity, a floor and four side walls at ±0.02 m, 2000 steps of
/// settling.
inline std::string servo_bed_settle() {
  return "set group all diameter 0.009 density 2500\n"
         "neighbor 0.002 bin\n"
         "neigh_modify delay 0\n" +
         contact_block() +
         "timestep 2.e-5\n"
         "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n" +
         primitive_wall("zw", "zplane", "0.0") + primitive_wall("xw1", "xplane", "-0.02") +
         primitive_wall("xw2", "xplane", "0.02") + primitive_wall("yw1", "yplane", "-0.02") +
         primitive_wall("yw2", "yplane", "0.02") +
         "fix integr all nve/sphere\n"
         "run 2000\n";
}

/// The wall/gran that makes the servo mesh `servo` a contact wall.
inline const char* const servo_wall =
    "fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo\n";

/// The servo bed's plate: a 38 mm square of two triangles at z = 0.029 m, normal +z.
inline const char* const servo_bed_plate_stl = R"(solid plate
facet normal 0 0 1
outer loop
vertex -0.019 -0.019 0.029
vertex 0.019 -0.019 0.029
vertex 0.019 0.019 0.029
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.019 -0.019 0.029
vertex 0.019 0.019 0.029
vertex -0.019 0.019 0.029
endloop
endfacet
endsolid plate
)";

// ---- insertion -------------------------------------------------------------------------------

/// The insertion face of the insert/stream tests: the square 0..0.05 m at z = 0.08 m, normal +z.
inline const char* const insertion_face_stl = R"(solid face
  facet normal 0 0 1
    outer loop
      vertex 0 0 0.08
      vertex 0.05 0 0.08
      vertex 0.05 0.05 0.08
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 0 0 0.08
      vertex 0.05 0.05 0.08
      vertex 0 0.05 0.08
    endloop
  endfacet
endsolid face
)";

// ---- the servo_plate restart scene ----------------------------------------------------------
// Friction history between particles, five primitive walls, the servo mesh wall. `head` starts
// a run from the data file, `tail` continues from a restart file; `physics` is the part both
// define (LIGGGHTS redefines it after read_restart).

/// Copies bed.data and plate.stl into `dir`; false if shared/ is absent.
inline bool copy_scene(const e2e::TempDir& dir) {
  const std::string shared = e2e::shared_root();
  if (shared.empty()) return false;
  for (const char* f : {"bed.data", "plate.stl"})
    std::filesystem::copy_file(shared + "/scenes/servo_plate/" + f, dir.path() / f);
  return true;
}

/// The plate starts at z = 0.0335 m, just above the bed (top 0.0329 m): contact after ~200 steps.
inline std::string physics(const std::string& servo_extra = "",
                           const std::string& servo_style = "mesh/surface/stress/servo",
                           const std::string& mesh_file = "plate.stl") {
  return "neighbor 0.001 bin\n"
         "neigh_modify delay 0\n" +
         contact_block() +
         "timestep 2.e-5\n"
         "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n" +
         primitive_wall("xw1", "xplane", "-0.05") + primitive_wall("xw2", "xplane", "0.05") +
         primitive_wall("yw1", "yplane", "-0.05") + primitive_wall("yw2", "yplane", "0.05") +
         primitive_wall("zw1", "zplane", "0.0") +
         "fix integr all nve/sphere\n"
         "fix servo all " +
         servo_style + " file " + mesh_file + " type 1 move 0. 0. -0.0065 " +
         (servo_style == "mesh/surface/stress/servo"
              ? "com 0. 0. 0.0335 ctrlPV force axis 0. 0. 1. target_val -20 vel_max 0.5 kp 0.3 " +
                    servo_extra
              : std::string()) +
         "\n"
         "fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo\n"
         "thermo_style custom step time atoms ke f_servo[1] f_servo[2] f_servo[3] f_servo[7] "
         "f_servo[8] f_servo[9]\n"
         "thermo_modify lost ignore norm no format float %.17g\n"
         "thermo 10\n";
}

inline std::string head(const std::string& physics_text) {
  return "atom_style granular\n"
         "atom_modify map array\n"
         "boundary f f f\n"
         "newton off\n"
         "communicate single vel yes\n"
         "units si\n"
         "read_data bed.data\n" +
         physics_text;
}

inline std::string tail(const std::string& restart_file, const std::string& physics_text) {
  return "atom_style granular\n"
         "read_restart " +
         restart_file + "\n" + physics_text;
}

/// Thermo rows by step (the first row printed for each step).
inline std::map<long long, std::string> rows_by_step(const std::string& log) {
  std::map<long long, std::string> out;
  for (const std::string& line : e2e::thermo_row_lines(log)) {
    std::istringstream in(line);
    long long step = -1;
    if (in >> step) out.emplace(step, line);
  }
  return out;
}

/// The thermo rows by step of a run and of the same run split by a restart file.
struct SplitRun {
  std::map<long long, std::string> full, continued;
  std::string full_log;  ///< the uninterrupted run's log
};

/// Runs in.full (uninterrupted), then in.first (writes the restart file) and in.second (reads it
/// and continues, log.second) in `dir`; each must succeed.
inline SplitRun run_split_at_restart(const e2e::TempDir& dir) {
  const auto full = e2e::run(dir, {"-in", "in.full"});
  REQUIRE_MESSAGE(full.exit_code == 0, full.err);
  const auto first = e2e::run(dir, {"-in", "in.first", "-log", "log.first"});
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  const auto second = e2e::run(dir, {"-in", "in.second", "-log", "log.second"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  return {rows_by_step(full.log), rows_by_step(dir.read("log.second")), full.log};
}

/// Byte contents of a file.
inline std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// CRC-32C, to forge a valid header for a "newer version" file.
inline std::uint32_t crc32c(const std::string& data) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char ch : data) {
    c ^= ch;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return ~c;
}

// ---- meshes: generated STL files ------------------------------------------------------------

struct P {
  double x = 0, y = 0, z = 0;
};
using Tri = std::array<P, 3>;

/// A double with 17 significant digits, so the script reads back the same bits.
inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string stl(const std::vector<Tri>& tris) {
  std::string s = "solid generated\n";
  for (const Tri& t : tris) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const P& p : t) s += "   vertex " + num(p.x) + " " + num(p.y) + " " + num(p.z) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid generated\n";
}

/// Grid vertex (i, j) of a flat nx × ny grid over [x0, x1] × [y0, y1] at height z [m].
struct Grid {
  int nx = 1, ny = 1;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1, z = 0;
  P vertex(int i, int j) const { return {x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, z}; }
  /// Two triangles per cell, diagonals alternating like a chessboard so that vertices with
  /// four and with eight triangles both occur. Normals point along +z.
  std::vector<Tri> triangles() const {
    std::vector<Tri> out;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const P a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                d = vertex(i, j + 1);
        if ((i + j) % 2 == 0) {
          out.push_back({a, b, c});
          out.push_back({a, c, d});
        } else {
          out.push_back({a, b, d});
          out.push_back({b, c, d});
        }
      }
    return out;
  }
};

/// Material block for `ntypes` types: E 5 MPa, ν 0.45, e 0.4; friction `mu[i][j]` given as
/// the full row-major matrix text.
inline std::string materials(int ntypes, const std::string& mu_matrix) {
  std::string e =
      "fix m3 all property/global coefficientRestitution peratomtypepair " + std::to_string(ntypes);
  std::string y = "fix m1 all property/global youngsModulus peratomtype";
  std::string p = "fix m2 all property/global poissonsRatio peratomtype";
  for (int k = 0; k < ntypes; ++k) {
    y += " 5.e6";
    p += " 0.45";
  }
  for (int k = 0; k < ntypes * ntypes; ++k) e += " 0.4";
  return y + "\n" + p + "\n" + e +
         "\nfix m4 all property/global coefficientFriction peratomtypepair " +
         std::to_string(ntypes) + " " + mu_matrix + "\n";
}

/// The one thermo block of a run that must have succeeded.
inline e2e::ThermoBlock single_block(const e2e::RunResult& r) {
  const auto blocks = e2e::thermo_blocks(r.log);
  return blocks.empty() ? e2e::ThermoBlock{} : blocks.back();
}

/// Column values of one thermo column (empty if the column is missing).
inline std::vector<double> column(const e2e::ThermoBlock& b, const std::string& name) {
  std::vector<double> out;
  const int c = b.column(name);
  if (c < 0) return out;
  for (const auto& row : b.rows) out.push_back(row[static_cast<std::size_t>(c)]);
  return out;
}

/// Largest |a_k − b_k| over two equally long series (infinity if the lengths differ).
inline double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return INFINITY;
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

inline double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

// ---- data files (write_data) ----------------------------------------------------------------

struct Sphere {
  long long id = 0;
  double d = 0, rho = 0;
  double x[3] = {0, 0, 0};
  double v[3] = {0, 0, 0};
  double w[3] = {0, 0, 0};
};

struct DataFile {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  std::vector<Sphere> atoms;
};

/// Parses the header box, Atoms and Velocities of a granular data file.
inline DataFile parse_data(const std::string& text) {
  DataFile f;
  std::istringstream in(text);
  std::string line, section;
  std::map<long long, std::size_t> index;
  while (std::getline(in, line)) {
    if (line.find("xlo xhi") != std::string::npos) std::istringstream(line) >> f.lo[0] >> f.hi[0];
    if (line.find("ylo yhi") != std::string::npos) std::istringstream(line) >> f.lo[1] >> f.hi[1];
    if (line.find("zlo zhi") != std::string::npos) std::istringstream(line) >> f.lo[2] >> f.hi[2];
    if (line.rfind("Atoms", 0) == 0 || line.rfind("Velocities", 0) == 0) {
      section = line.substr(0, line.find(' '));
      continue;
    }
    std::istringstream w(line);
    if (section == "Atoms") {
      Sphere s;
      int type = 0;
      if (w >> s.id >> type >> s.d >> s.rho >> s.x[0] >> s.x[1] >> s.x[2]) {
        index[s.id] = f.atoms.size();
        f.atoms.push_back(s);
      }
    } else if (section == "Velocities") {
      long long id = 0;
      double v[6];
      if (w >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]) {
        Sphere& s = f.atoms[index.at(id)];
        for (int k = 0; k < 3; ++k) {
          s.v[k] = v[k];
          s.w[k] = v[3 + k];
        }
      }
    }
  }
  return f;
}

inline double sphere_mass(const Sphere& s) {
  const double r = 0.5 * s.d;
  return 4.0 / 3.0 * M_PI * r * r * r * s.rho;
}

/// The insertion tests' box (0.1 × 0.1 × 0.16 m, shrink-wrapped), soft beads and the time
/// step: 17 lines, so the lines after it keep their numbers.
inline const char* const insertion_box = R"(atom_style granular
atom_modify map array
boundary m m m
newton off
communicate single vel yes
units si
region reg block -0.05 0.05 -0.05 0.05 -0.01 0.15 units box
create_box 1 reg
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 0.00001
)";

}  // namespace scenes
