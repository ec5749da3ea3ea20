#pragma once
// Helpers of the DEM e2e checks: reading a write_data file back and sphere overlaps.

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace dem_test {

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

}  // namespace dem_test
