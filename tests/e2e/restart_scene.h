#pragma once
// The servo_plate bed for restart tests: friction history between particles, five primitive
// walls, the servo mesh wall. `head` starts a run from the data file, `tail` continues from a
// restart file; `physics` is the part both define (LIGGGHTS redefines it after read_restart).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"

namespace restart_scene {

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
         "neigh_modify delay 0\n"
         "fix m1 all property/global youngsModulus peratomtype 5.e6\n"
         "fix m2 all property/global poissonsRatio peratomtype 0.45\n"
         "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4\n"
         "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
         "pair_style gran model hertz tangential history\n"
         "pair_coeff * *\n"
         "timestep 2.e-5\n"
         "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n"
         "fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane -0.05\n"
         "fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane 0.05\n"
         "fix yw1 all wall/gran model hertz tangential history primitive type 1 yplane -0.05\n"
         "fix yw2 all wall/gran model hertz tangential history primitive type 1 yplane 0.05\n"
         "fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n"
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

}  // namespace restart_scene
